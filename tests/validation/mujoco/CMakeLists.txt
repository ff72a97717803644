# MuJoCo's second opinion on wmrsim's wheel-ground physics (tools/dev/validate): a program
# that replays a per-step wmrsim log on an MJCF twin of the robot. Debian libmujoco-dev is
# a validation-only dependency: without it the build goes on without this target.
# (Found by file: Debian 12's mujocoConfig.cmake names include folders it does not ship.)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(MUJOCO_INCLUDE_DIR AND MUJOCO_LIBRARY)
  # The MJCF twin's layout, state readout and placement: the replay's and the accuracy
  # benchmark's (tests/bench/mujoco_plant).
  add_library(wmr_mujoco_twin STATIC mujoco_robot.cc)
  target_compile_features(wmr_mujoco_twin PUBLIC cxx_std_20)
  target_include_directories(wmr_mujoco_twin PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(wmr_mujoco_twin SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
  target_link_libraries(wmr_mujoco_twin PUBLIC ${MUJOCO_LIBRARY} PRIVATE wmrsim_warnings)

  add_executable(mujoco_replay mujoco_replay.cc)
  target_link_libraries(mujoco_replay PRIVATE wmr_mujoco_twin wmrsim_warnings)
else()
  message(STATUS "wmrsim: no MuJoCo (libmujoco-dev): skipping mujoco_replay (tools/dev/validate)")
endif()
