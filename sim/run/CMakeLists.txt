# The stepping loop and what it feeds: encoders, odometry, the disturbances' schedule,
# divergence, metrics and expectations. No YAML, no Bullet.
add_library(wmr_run
  command_channel.cc
  disturbance_schedule.cc
  divergence_monitor.cc
  encoder_model.cc
  expectations.cc
  metrics.cc
  metrics_accumulator.cc
  metrics_observer.cc
  odometry_estimator.cc
  path_progress.cc
  portable_random.cc
  run_status.cc
  simulation.cc
  step_record.cc)
add_library(wmr::run ALIAS wmr_run)
target_link_libraries(wmr_run PUBLIC wmr::plant PRIVATE wmr::io wmrsim_warnings)
