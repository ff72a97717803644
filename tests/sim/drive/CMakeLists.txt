wmr_add_test(motor_sizing_test motor_sizing_test.cc wmr::drive)
# The motor and the driver are also checked on the paper robot's wheel in Bullet.
wmr_add_test(dc_motor_test dc_motor_test.cc wmr::bullet)
wmr_add_test(wheel_speed_driver_test wheel_speed_driver_test.cc wmr::bullet)
