#include "tests/validation/planar_robots.h"

namespace wmr::validation {

// robots/paper_wmr/paper_wmr.urdf. base_link is the axle centre, 0.085 m above ground
// (the wheel radius); the caster swivel sits 0.35 m ahead at axle height, its fork COM
// (-0.015, 0, -0.02) from it, its wheel centre (-0.03, 0, -0.045): 0.04 m above ground,
// its radius, so its contact is (0.32, 0), as built (trailing, as when rolling forward;
// reversing swings it to 0.38 m, which this fixed point ignores).
//   link          m [kg]  x [m]   y [m]    height [m]            izz [kg m^2]
//   base_link     29.5    0.15578  0       0.085 + 0.1   = 0.185  3.14536
//   left_wheel     2.0    0        0.252   0.085                  0.36
//   right_wheel    2.0    0       -0.252   0.085                  0.36
//   caster_fork    0.3    0.335    0       0.085 - 0.02  = 0.065  0.0005
//   caster_wheel   0.2    0.32     0       0.085 - 0.045 = 0.040  0.000095
// m = 29.5 + 2 + 2 + 0.3 + 0.2 = 34.0 kg
// c_x = (29.5 * 0.15578 + 0.3 * 0.335 + 0.2 * 0.32) / 34 = 4.76001 / 34 = 0.1400003 m, c_y = 0
// h = (29.5 * 0.185 + 4 * 0.085 + 0.3 * 0.065 + 0.2 * 0.04) / 34 = 5.825 / 34 = 0.171324 m
// I about the axle centre = sum izz + sum m (x^2 + y^2)
//   = 3.865955 + (0.715889 + 2 * 0.127008 + 0.033668 + 0.020480) = 4.890007 kg m^2
//   (robots/README.md: 4.89); about the COM: 4.890007 - 34 * 0.1400003^2 = 4.223604 kg m^2.
// Wheel contacts (0, +-0.252), r = 0.085 m. Spin inertia 0.08 kg m^2 about the axle: the
// paper's I_w, the whole drive train as wmrsim's wheel body carries it (robots/README.md:
// link iyy plus the motor's reflected rotor inertia); it moves load gyroscopically (the
// model's header), 5 N a wheel on the high-speed circle.
RobotEntry paper_wmr() {
  constexpr double kWheelSpinInertia = 0.08;  // about the axle [kg m^2]
  return {"paper_wmr",
          {{"base_link", 29.5, 0.15578, 0.0, 0.185, 3.14536},
           {"left_wheel", 2.0, 0.0, 0.252, 0.085, 0.36},
           {"right_wheel", 2.0, 0.0, -0.252, 0.085, 0.36},
           {"caster_fork", 0.3, 0.335, 0.0, 0.065, 0.0005},
           {"caster_wheel", 0.2, 0.32, 0.0, 0.04, 0.000095}},
          {{0.0, 0.252, 0.085, WheelSide::kLeft, kWheelSpinInertia},
           {0.0, -0.252, 0.085, WheelSide::kRight, kWheelSpinInertia}},
          {{0.32, 0.0}}};
}

// robots/skid_steer/urdf/skid_steer.urdf. base_link is the body centre and carries the
// body's mass; the wheel joints sit at (+-L/2, +-B/2, -0.03), radius 0.1 m, so base_link
// is 0.13 m above ground. Track and wheelbase are the two constants below: the totals
// follow from them.
//   link       m [kg]   x [m]   y [m]   height [m]  izz [kg m^2]
//   base_link  12.0     0       0       0.13        0.34
//   4 wheels    0.8     +-0.15  +-0.18  0.10        0.00224
// m = 12 + 4 * 0.8 = 15.2 kg; COM (0, 0) by symmetry
// h = (12 * 0.13 + 3.2 * 0.10) / 15.2 = 1.88 / 15.2 = 0.123684 m
// I = 0.34 + 4 * (0.00224 + 0.8 * (0.15^2 + 0.18^2)) = 0.34 + 4 * 0.04616 = 0.52464 kg m^2
// Wheel contacts (+-0.15, +-0.18), r = 0.1 m. Spin inertia: the wheel's iyy, 0.004 kg m^2
// (wmrsim's motor armature, from motors sized for the robot, would add to it).
RobotEntry skid_steer() {
  constexpr double kWheelbase = 0.30;          // L [m]
  constexpr double kTrack = 0.36;              // B [m]
  constexpr double kWheelSpinInertia = 0.004;  // about the axle [kg m^2]
  constexpr double x = kWheelbase / 2;
  constexpr double y = kTrack / 2;
  return {"skid_steer",
          {{"base_link", 12.0, 0.0, 0.0, 0.13, 0.34},
           {"front_left_wheel", 0.8, x, y, 0.1, 0.00224},
           {"rear_left_wheel", 0.8, -x, y, 0.1, 0.00224},
           {"front_right_wheel", 0.8, x, -y, 0.1, 0.00224},
           {"rear_right_wheel", 0.8, -x, -y, 0.1, 0.00224}},
          {{x, y, 0.1, WheelSide::kLeft, kWheelSpinInertia},
           {-x, y, 0.1, WheelSide::kLeft, kWheelSpinInertia},
           {x, -y, 0.1, WheelSide::kRight, kWheelSpinInertia},
           {-x, -y, 0.1, WheelSide::kRight, kWheelSpinInertia}},
          {}};
}

// Totals of the links: mass, COM, its height, yaw inertia about it (parallel axes).
PlanarRobot planar_robot(const RobotEntry& entry, double mu) {
  PlanarRobot robot;
  robot.mass = 0.0;
  double moment_x = 0.0;
  double moment_y = 0.0;
  double moment_height = 0.0;
  for (const Link& link : entry.links) {
    robot.mass += link.mass;
    moment_x += link.mass * link.x;
    moment_y += link.mass * link.y;
    moment_height += link.mass * link.height;
  }
  robot.com_x = moment_x / robot.mass;
  robot.com_y = moment_y / robot.mass;
  robot.com_height = moment_height / robot.mass;
  robot.yaw_inertia = 0.0;
  for (const Link& link : entry.links) {
    const double dx = link.x - robot.com_x;
    const double dy = link.y - robot.com_y;
    robot.yaw_inertia += link.yaw_inertia + link.mass * (dx * dx + dy * dy);
  }
  robot.mu = mu;
  robot.wheels = entry.wheels;
  robot.casters = entry.casters;
  return robot;
}

}  // namespace wmr::validation
