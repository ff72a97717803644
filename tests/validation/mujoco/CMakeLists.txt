# MuJoCo's second opinion on wmrsim's wheel-ground physics (tools/dev/validate): a program
# that replays a per-step wmrsim log on an MJCF twin of the robot. Debian libmujoco-dev is
# a validation-only dependency: without it the build goes on without this target.
# (Found by file: Debian 12's mujocoConfig.cmake names include folders it does not ship.)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  add_executable(mujoco_replay mujoco_replay.cc)
  target_compile_features(mujoco_replay PRIVATE cxx_std_20)
  target_include_directories(mujoco_replay SYSTEM PRIVATE ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(mujoco_replay PRIVATE ${MUJOCO_LIBRARY} wmrsim_warnings)
else()
  message(STATUS "wmrsim: no MuJoCo (libmujoco-dev): skipping mujoco_replay (tools/dev/validate)")
endif()
