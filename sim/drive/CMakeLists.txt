# The drive train: a DC motor with gearbox (dc_motor), its PI wheel-speed driver
# (wheel_speed_driver) and the sizing of both to a robot (motor_sizing). Plain math.
add_library(wmr_drive
  dc_motor.cc
  motor_sizing.cc
  wheel_speed_driver.cc)
add_library(wmr::drive ALIAS wmr_drive)
target_include_directories(wmr_drive PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_features(wmr_drive PUBLIC cxx_std_20)
target_link_libraries(wmr_drive PRIVATE wmrsim_warnings)
