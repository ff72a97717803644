# A loaded scenario, run: its plant, law and reference built and stepped, its outputs
# written. One entry point for run, check, compare and sweep.
add_library(wmr_execution
  drive_joint_limits.cc
  plant_factory.cc
  run_execution.cc
  run_verdict.cc)
add_library(wmr::execution ALIAS wmr_execution)
target_link_libraries(wmr_execution PUBLIC wmr::scenario PRIVATE wmrsim_warnings)
