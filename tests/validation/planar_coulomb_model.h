#pragma once

#include <Eigen/Core>
#include <vector>

namespace wmr::validation {

/// Which side's imposed wheel speed turns a drive wheel.
enum class WheelSide { kLeft, kRight };

/// A driven wheel's ground contact.
struct DriveWheel {
  double x{0.0};       // contact point, body frame, from the reference point [m]
  double y{0.0};       // [m], left > 0
  double radius{0.1};  // rolling radius [m], > 0
  WheelSide side{WheelSide::kLeft};
  double spin_inertia{0.0};  // about the axle [kg m^2], >= 0; acts on the loads only
};

/// An ideal caster: a support point that carries normal load and no horizontal force.
struct Caster {
  double x{0.0};  // contact point, body frame, from the reference point [m]
  double y{0.0};  // [m]
};

/// The robot as the planar model sees it. The reference point is the one whose pose and
/// velocity the model reports: the axle centre of a differential drive, the body centre
/// of a skid steer.
struct PlanarRobot {
  double mass{1.0};                  // all links [kg], > 0
  double yaw_inertia{1.0};           // all links, about the vertical through the COM [kg m^2], > 0
  double com_x{0.0};                 // COM, body frame, from the reference point [m]
  double com_y{0.0};                 // [m]
  double com_height{0.0};            // COM above the ground [m], >= 0
  double mu{0.8};                    // wheel-ground Coulomb coefficient [-], >= 0
  double lateral_ratio{1.0};         // mu across the wheels (along their axles) / mu [-], > 0
  double gravity{9.81};              // [m/s^2], > 0
  double slip_regularisation{1e-8};  // eps of the friction law [m/s], > 0 (class comment)
  std::vector<DriveWheel> wheels;    // at least one
  std::vector<Caster> casters;       // wheels and casters together: >= 3, not on one line
};

/// The reference point's pose in the world.
struct PlanarPose {
  double x{0.0};      // [m]
  double y{0.0};      // [m]
  double theta{0.0};  // heading, counter-clockwise from world x, unwrapped [rad]
};

/// The reference point's velocity in the body frame.
struct PlanarVelocity {
  double v{0.0};      // forward [m/s]
  double v_lat{0.0};  // to the left [m/s]
  double w{0.0};      // yaw rate [rad/s]
};

/// One drive wheel's contact after a step, body frame.
struct WheelContact {
  double normal_force{0.0};                                 // [N], >= 0
  Eigen::Vector2d friction_force{Eigen::Vector2d::Zero()};  // ground on body [N]
  Eigen::Vector2d slip_velocity{Eigen::Vector2d::Zero()};   // [m/s]
};

/// A planar rigid body on drive wheels with imposed spin speeds and ideal casters, with
/// Coulomb friction and quasi-static load transfer: a reference to validate wmrsim's
/// Bullet physics against, written independently of Bullet and of wmrsim. Friction is
/// isotropic unless lateral_ratio a != 1: then the friction set is the ellipse
/// |(F_x / mu, F_y / (a mu))| <= N (Gazebo's mu along the rolling direction x, mu2 = a mu
/// along the axle y), and maximum dissipation puts a sliding force where the ellipse's
/// normal is the slip, F = -mu N A^2 s / |A s|, A = diag(1, a).
///
/// With c the COM, d_i = p_i - c a contact's position from it, u = (v_c, w) the COM's
/// velocity in the body frame and the yaw rate, and omega_i the wheel's imposed speed:
///   slip      s_i = v_c + w e_z x d_i - r_i omega_i e_x
///   friction  F_i = -mu N_i A^2 s_i / sqrt(|A s_i|^2 + eps^2)   (A = I when isotropic)
///   motion    m a_c = sum F_i,   I dw/dt = sum d_i x F_i   (a_c inertial, body axes)
///   loads     sum N_k = m g,   sum N_k d_k = -h m a_c - (dL/dt, w L)   (supports k)
/// L = sum_i I_i omega_i is the drive wheels' spin momentum about the body y axis: the
/// moment its change and its turning with the body need (the spin-up reaction in pitch,
/// the gyroscopic couple in roll) comes from the ground too. Spin inertia has no other
/// effect, since the spin speeds are imposed; it defaults to 0, the plain rigid-body
/// balance. The load balance takes a_c from the previous step (zero before the first)
/// and dL/dt over this step's change of imposed speeds (zero on the first step). Its
/// least-norm solution N_k = alpha + beta . d_k is the rigid-plate distribution: the
/// only solution for three supports, the even-stiffness one for more. A negative N_k is
/// a lifted support: it is set to 0 and the rest re-solved; if the rest cannot hold the
/// moments (fewer than three supports not on a line) the robot would tip, tipping() says
/// so, and only the vertical balance is kept.
///
/// Time step: implicit (backward Euler) in the friction, so it is stable at any dt and
/// eps. The body frame turns by w dt: the COM velocity held in body axes is first turned
/// by -w dt with the old w (first order), giving u*. The end-of-step u then minimises
///   E(u) = 1/2 (u - u*)' M (u - u*) + dt sum_i mu N_i sqrt(|A s_i(u)|^2 + eps^2),
/// strictly convex, whose stationarity is exactly M (u - u*) = dt sum_i J_i' F_i(u):
/// friction evaluated at the end-of-step slip. Newton's method with a line search solves
/// it to 1e-12 m/s, from the last step's u, falling back to continuation in eps. The pose
/// then moves along the exact arc of the end-of-step twist.
///
/// Why regularised inside an implicit step: the implicit solve makes eps free of any
/// stability bound (an explicit step needs dt below about eps / (mu g), so eps = 1e-4 m/s
/// would need dt ~ 1e-5 s), so eps can be 1e-8 m/s, where the law is Coulomb's to well
/// below any tolerance, while the solve stays a smooth 3-variable minimisation. Error of
/// the law: a sliding force is exactly anti-parallel to its slip, of magnitude
/// mu N (1 - eps^2 / (2 |s|^2)), under 1e-6 relative once |s| > 1e-5 m/s; a sticking
/// contact using a fraction phi of mu N creeps at eps phi / sqrt(1 - phi^2) (2.1 eps at
/// phi = 0.9: 2e-7 m in 12 s); on the 12 s high-speed skid (paper robot, mu 0.3) eps
/// 1e-6 instead of 1e-8 m/s moves the final position 3e-8 m, 1e-4 m/s moves it 0.11 mm.
/// Error of the step: first order in dt; on that skid the final position moves 0.37 mm
/// from dt = 2e-4 s to 1e-4 s and 0.18 mm from 1e-4 s to 5e-5 s, so at 1e-4 s it is
/// about 0.37 mm. 12 s at dt = 1e-4 s take about 0.1 s (3 Newton iterations a step).
///
/// Not thread-safe; one instance per thread.
class PlanarCoulombModel {
 public:
  /// Throws std::invalid_argument, its message naming the value, when a parameter is not
  /// finite or out of range, when there is no wheel, fewer than three supports or all on
  /// one line, or when the COM lies outside the supports (a negative static load).
  PlanarCoulombModel(const PlanarRobot& robot, const PlanarPose& initial_pose,
                     const PlanarVelocity& initial_velocity);

  /// Advances by dt [s] (> 0) with the wheels of each side spinning at the given speed
  /// [rad/s] (positive rolls forward) at the end of the step. Throws std::invalid_argument
  /// for a bad dt or a speed that is not finite; std::runtime_error if the solve fails.
  void step(double dt, double wheel_speed_left, double wheel_speed_right);

  const PlanarPose& pose() const { return pose_; }
  /// The reference point's velocity after the last step.
  PlanarVelocity velocity() const;
  /// In the robot's wheel order, as of the last step (normal forces: static before it).
  const std::vector<WheelContact>& wheels() const { return wheels_; }
  /// In the robot's caster order [N].
  const std::vector<double>& caster_normal_forces() const { return caster_loads_; }
  /// The COM's inertial acceleration in body axes over the last step [m/s^2].
  const Eigen::Vector2d& com_acceleration() const { return com_acceleration_; }
  /// Whether the last load balance needed more supports than stayed on the ground.
  bool tipping() const { return tipping_; }
  double time() const { return time_; }  // [s] since construction

 private:
  void update_loads(double spin_momentum_rate);
  Eigen::Vector3d solve_friction_step(const Eigen::Vector3d& predicted, double dt,
                                      const Eigen::Vector2d& wheel_speeds);

  PlanarRobot robot_;
  std::vector<Eigen::Vector2d> support_from_com_;  // wheels then casters [m]
  // Loads N = this * (m g, -h m a_x, -h m a_y) with every support down (rows as above).
  Eigen::MatrixXd all_grounded_loads_;  // [-] and [1/m]
  PlanarPose pose_;
  Eigen::Vector2d com_velocity_{Eigen::Vector2d::Zero()};  // body axes [m/s]
  double yaw_rate_{0.0};                                   // [rad/s]
  double spin_momentum_{0.0};  // the wheels' L of the last step [kg m^2/s]
  Eigen::Vector2d com_acceleration_{Eigen::Vector2d::Zero()};  // body axes [m/s^2]
  std::vector<WheelContact> wheels_;
  std::vector<double> caster_loads_;  // [N]
  bool tipping_{false};
  double time_{0.0};  // [s]
};

}  // namespace wmr::validation
