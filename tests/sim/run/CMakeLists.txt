wmr_add_test(divergence_monitor_test divergence_monitor_test.cc wmr::run)
wmr_add_test(encoder_model_test encoder_model_test.cc wmr::run)
wmr_add_test(metrics_test metrics_test.cc wmr::run)
wmr_add_test(odometry_estimator_test odometry_estimator_test.cc wmr::run)
