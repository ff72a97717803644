# Benchmarks: programs that print figures, never timed tests.
add_executable(physics_benchmark physics_benchmark.cc)
target_link_libraries(physics_benchmark PRIVATE wmr::sim wmrsim_warnings)
target_compile_definitions(physics_benchmark PRIVATE WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Off-screen rendering speed and its cost on a 60 s run (render/README.md).
add_executable(render_benchmark render_benchmark.cc)
target_link_libraries(render_benchmark PRIVATE wmr::render wmrsim_warnings)
target_compile_definitions(render_benchmark PRIVATE WMRSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The serial limit of --frames --video (render_benchmark --serial-limit) writes its PNGs
# with FFmpeg's encoder, as `ffmpeg -compression_level 1` does.
pkg_check_modules(BENCH_FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavutil)
target_link_libraries(render_benchmark PRIVATE PkgConfig::BENCH_FFMPEG)

# The MuJoCo baseline of tools/dev/bench (Debian libmujoco-dev), a benchmark-only dependency:
# without it the build goes on and tools/dev/bench skips the MuJoCo figures.
# (Found by file: Debian 12's mujocoConfig.cmake names include folders it does not ship.)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_executable(mujoco_steps mujoco_steps.cc)
  target_include_directories(mujoco_steps SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mujoco_steps PRIVATE ${MUJOCO_LIBRARY} wmrsim_warnings)

  # The accuracy section's MuJoCo side: a scenario run through wmrsim's loop on the
  # robot's MJCF twin (tests/validation/mujoco), stepped by MuJoCo.
  add_executable(mujoco_accuracy mujoco_accuracy.cc mujoco_plant.cc)
  target_link_libraries(mujoco_accuracy PRIVATE wmr::execution wmr_mujoco_twin wmrsim_warnings)
else()
  message(STATUS "wmrsim: no MuJoCo (libmujoco-dev): tools/dev/bench skips its MuJoCo figures")
endif()
