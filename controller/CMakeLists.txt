# Pure math: reference trajectories, tracking error, control laws, limits, odometry.
add_library(wmr_controller
  circle_trajectory.cc
  classic_sliding_mode_controller.cc
  command_limits.cc
  cubic_spline.cc
  differential_drive.cc
  heading_surface.cc
  improved_sliding_mode_controller.cc
  kanayama_controller.cc
  lemniscate_trajectory.cc
  line_trajectory.cc
  odometry.cc
  path_parameters.cc
  rate_limiter.cc
  reference_limits_check.cc
  reference_trajectory.cc
  sampled_trajectory.cc
  tracking_error.cc
  waypoint_trajectory.cc)
add_library(wmr::controller ALIAS wmr_controller)
target_include_directories(wmr_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_controller PUBLIC cxx_std_20)
target_link_libraries(wmr_controller PUBLIC Eigen3::Eigen PRIVATE wmrsim_warnings)

add_subdirectory(plugin)
