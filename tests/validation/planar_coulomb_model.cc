#include "tests/validation/planar_coulomb_model.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace wmr::validation {
namespace {

constexpr double kSolveTolerance = 1e-12;    // Newton stops below this contact-velocity step [m/s]
constexpr int kWarmIterations = 30;          // Newton iterations from the last step's u
constexpr int kStageIterations = 100;        // per continuation stage
constexpr double kContinuationFactor = 0.1;  // eps shrinks by this per stage [-]
// A computed load above -this * m g is round-off of a zero load, not a lifted support.
constexpr double kLoadRoundOff = 1e-12;

// The shortest text that reads back as the same double.
std::string text(double value) {
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("planar Coulomb model: " + what);
}

void require_finite(double value, const std::string& name) {
  if (!std::isfinite(value)) fail(name + " must be finite (got " + text(value) + ")");
}

void require_positive(double value, const std::string& name) {
  require_finite(value, name);
  if (value <= 0.0) fail(name + " must be > 0 (got " + text(value) + ")");
}

void require_non_negative(double value, const std::string& name) {
  require_finite(value, name);
  if (value < 0.0) fail(name + " must be >= 0 (got " + text(value) + ")");
}

Eigen::Matrix2d rotation(double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return (Eigen::Matrix2d() << c, -s, s, c).finished();
}

// The least-norm solution N of balance N = demand (rows: 1, d_x, d_y per support); least
// squares when balance has rank < 3.
Eigen::VectorXd least_norm_loads(const Eigen::Matrix3Xd& balance, const Eigen::Vector3d& demand,
                                 bool* rank_deficient = nullptr) {
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(balance);
  decomposition.setThreshold(1e-9);
  if (rank_deficient != nullptr) *rank_deficient = decomposition.rank() < 3;
  return decomposition.solve(demand);
}

// One wheel's term of E(u): s = J u - rolling, weight = dt mu N, A = diag(scale).
struct FrictionTerm {
  Eigen::Matrix<double, 2, 3> jacobian;
  Eigen::Vector2d rolling;
  double weight{0.0};                              // [N s]
  Eigen::Vector2d scale{Eigen::Vector2d::Ones()};  // (1, mu2 / mu) [-]
};

// E(u) of the header, its gradient and Hessian, and Newton's method on it.
class ImplicitFrictionProblem {
 public:
  ImplicitFrictionProblem(const Eigen::Vector3d& mass_diagonal, const Eigen::Vector3d& predicted,
                          const std::vector<FrictionTerm>& terms)
      : mass_(mass_diagonal), predicted_(predicted), terms_(terms) {}

  Eigen::Vector3d gradient(const Eigen::Vector3d& u, double eps) const {
    Eigen::Vector3d g = mass_.cwiseProduct(u - predicted_);
    for (const FrictionTerm& term : terms_) {
      const Eigen::Vector2d slip = term.scale.cwiseProduct(term.jacobian * u - term.rolling);
      g += term.weight / std::sqrt(slip.squaredNorm() + eps * eps) * term.jacobian.transpose() *
           term.scale.cwiseProduct(slip);
    }
    return g;
  }

  Eigen::Matrix3d hessian(const Eigen::Vector3d& u, double eps) const {
    Eigen::Matrix3d h = mass_.asDiagonal();
    for (const FrictionTerm& term : terms_) {
      // In the scaled slip A s: the isotropic curvature, then A on both sides.
      const Eigen::Vector2d slip = term.scale.cwiseProduct(term.jacobian * u - term.rolling);
      const double rho = std::sqrt(slip.squaredNorm() + eps * eps);
      const Eigen::Matrix2d curvature =
          term.scale.asDiagonal() *
          ((Eigen::Matrix2d::Identity() - slip * slip.transpose() / (rho * rho)) / rho) *
          term.scale.asDiagonal();
      h += term.weight * term.jacobian.transpose() * curvature * term.jacobian;
    }
    return h;
  }

  // The largest change a step du makes to the COM or a contact velocity [m/s].
  double step_size(const Eigen::Vector3d& du) const {
    double size = du.head<2>().norm();
    for (const FrictionTerm& term : terms_) size = std::max(size, (term.jacobian * du).norm());
    return size;
  }

  // Damped Newton from u; true when converged. Along the Newton direction the step is
  // halved until the directional derivative is no longer positive: E is convex along the
  // line, so that step lowers E and keeps at least half the way to the line's minimum,
  // and the test needs no energy difference, which round-off swamps near the solution.
  bool newton(Eigen::Vector3d& u, double eps, int max_iterations) const {
    for (int i = 0; i < max_iterations; ++i) {
      const Eigen::Vector3d g = gradient(u, eps);
      const Eigen::Vector3d du = -hessian(u, eps).llt().solve(g);
      if (!du.allFinite()) return false;
      if (step_size(du) <= kSolveTolerance) {
        u += du;
        return true;
      }
      double t = 1.0;
      while (gradient(u + t * du, eps).dot(du) > 0.0 && t > 1e-30) t *= 0.5;
      u += t * du;
    }
    return false;
  }

  // Continuation: a large eps first, each stage starting from the last one's solution.
  bool continuation(Eigen::Vector3d& u, double eps) const {
    double scale = 0.0;
    for (const FrictionTerm& term : terms_) {
      scale = std::max(scale, (term.jacobian * predicted_ - term.rolling).norm());
    }
    u = predicted_;
    double stage_eps = std::max(eps, 0.1 * (1.0 + scale));
    while (true) {
      if (!newton(u, stage_eps, kStageIterations)) return false;
      if (stage_eps == eps) return true;
      stage_eps = std::max(eps, stage_eps * kContinuationFactor);
    }
  }

 private:
  Eigen::Vector3d mass_;  // m, m, I
  Eigen::Vector3d predicted_;
  const std::vector<FrictionTerm>& terms_;
};

}  // namespace

PlanarCoulombModel::PlanarCoulombModel(const PlanarRobot& robot, const PlanarPose& initial_pose,
                                       const PlanarVelocity& initial_velocity)
    : robot_(robot), pose_(initial_pose) {
  require_positive(robot.mass, "mass");
  require_positive(robot.yaw_inertia, "yaw_inertia");
  require_finite(robot.com_x, "com_x");
  require_finite(robot.com_y, "com_y");
  require_non_negative(robot.com_height, "com_height");
  require_non_negative(robot.mu, "mu");
  require_positive(robot.lateral_ratio, "lateral_ratio");
  require_positive(robot.gravity, "gravity");
  require_positive(robot.slip_regularisation, "slip_regularisation");
  if (robot.wheels.empty()) fail("needs at least one drive wheel (got 0)");
  const Eigen::Vector2d com(robot.com_x, robot.com_y);
  for (std::size_t i = 0; i < robot.wheels.size(); ++i) {
    const DriveWheel& wheel = robot.wheels[i];
    const std::string name = "wheel " + std::to_string(i) + " ";
    require_finite(wheel.x, name + "x");
    require_finite(wheel.y, name + "y");
    require_positive(wheel.radius, name + "radius");
    require_non_negative(wheel.spin_inertia, name + "spin_inertia");
    support_from_com_.push_back(Eigen::Vector2d(wheel.x, wheel.y) - com);
  }
  for (std::size_t i = 0; i < robot.casters.size(); ++i) {
    const std::string name = "caster " + std::to_string(i) + " ";
    require_finite(robot.casters[i].x, name + "x");
    require_finite(robot.casters[i].y, name + "y");
    support_from_com_.push_back(Eigen::Vector2d(robot.casters[i].x, robot.casters[i].y) - com);
  }
  if (support_from_com_.size() < 3) {
    fail("needs at least 3 support points, wheels and casters (got " +
         std::to_string(support_from_com_.size()) + ")");
  }
  require_finite(initial_pose.x, "initial x");
  require_finite(initial_pose.y, "initial y");
  require_finite(initial_pose.theta, "initial theta");
  require_finite(initial_velocity.v, "initial v");
  require_finite(initial_velocity.v_lat, "initial v_lat");
  require_finite(initial_velocity.w, "initial w");

  // The COM's velocity from the reference point's: v_c = v_ref + w e_z x c.
  yaw_rate_ = initial_velocity.w;
  com_velocity_ = Eigen::Vector2d(initial_velocity.v - yaw_rate_ * com.y(),
                                  initial_velocity.v_lat + yaw_rate_ * com.x());
  wheels_.resize(robot.wheels.size());
  caster_loads_.resize(robot.casters.size());
  Eigen::Matrix3Xd all(3, support_from_com_.size());
  for (std::size_t k = 0; k < support_from_com_.size(); ++k) {
    all.col(static_cast<Eigen::Index>(k)) << 1.0, support_from_com_[k];
  }
  Eigen::FullPivLU<Eigen::Matrix3Xd> lu(all);
  lu.setThreshold(1e-9);
  if (lu.rank() < 3) fail("the support points lie on one line");
  // Static loads before clamping: a negative one means the COM is outside the supports.
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(all);
  all_grounded_loads_ = decomposition.pseudoInverse();
  const double weight = robot.mass * robot.gravity;
  const Eigen::VectorXd static_loads = all_grounded_loads_ * Eigen::Vector3d(weight, 0.0, 0.0);
  for (Eigen::Index k = 0; k < static_loads.size(); ++k) {
    if (static_loads(k) < -kLoadRoundOff * weight) {
      const auto wheel_count = static_cast<Eigen::Index>(robot.wheels.size());
      const std::string support = k < wheel_count ? "wheel " + std::to_string(k)
                                                  : "caster " + std::to_string(k - wheel_count);
      fail("the COM (" + text(robot.com_x) + ", " + text(robot.com_y) +
           ") is outside the supports: " + support + " would carry a static load of " +
           text(static_loads(k)) + " N");
    }
  }
  update_loads(0.0);
}

PlanarVelocity PlanarCoulombModel::velocity() const {
  // v_ref = v_c + w e_z x (-c).
  return {com_velocity_.x() + yaw_rate_ * robot_.com_y,
          com_velocity_.y() - yaw_rate_ * robot_.com_x, yaw_rate_};
}

void PlanarCoulombModel::update_loads(double spin_momentum_rate) {
  const double m = robot_.mass;
  const double h = robot_.com_height;
  const Eigen::Vector3d demand(m * robot_.gravity,
                               -h * m * com_acceleration_.x() - spin_momentum_rate,
                               -h * m * com_acceleration_.y() - yaw_rate_ * spin_momentum_);
  const std::size_t n = support_from_com_.size();
  const double round_off = kLoadRoundOff * demand.x();
  Eigen::VectorXd loads = all_grounded_loads_ * demand;
  tipping_ = false;
  // Lift the most negative support and re-solve on the rest, until none is negative.
  std::vector<bool> grounded(n, true);
  Eigen::Index lowest = 0;
  while (loads.minCoeff(&lowest) < -round_off) {
    grounded[static_cast<std::size_t>(lowest)] = false;
    std::vector<Eigen::Index> active;
    for (std::size_t k = 0; k < n; ++k) {
      if (grounded[k]) active.push_back(static_cast<Eigen::Index>(k));
    }
    Eigen::Matrix3Xd balance(3, active.size());
    for (std::size_t j = 0; j < active.size(); ++j) {
      balance.col(static_cast<Eigen::Index>(j)) << 1.0,
          support_from_com_[static_cast<std::size_t>(active[j])];
    }
    bool rank_deficient = false;
    const Eigen::VectorXd solved = least_norm_loads(balance, demand, &rank_deficient);
    tipping_ = tipping_ || rank_deficient;
    loads.setZero();
    for (std::size_t j = 0; j < active.size(); ++j) {
      loads(active[j]) = solved(static_cast<Eigen::Index>(j));
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    const double load = std::max(loads(static_cast<Eigen::Index>(k)), 0.0);
    if (k < wheels_.size()) {
      wheels_[k].normal_force = load;
    } else {
      caster_loads_[k - wheels_.size()] = load;
    }
  }
}

Eigen::Vector3d PlanarCoulombModel::solve_friction_step(const Eigen::Vector3d& predicted, double dt,
                                                        const Eigen::Vector2d& wheel_speeds) {
  std::vector<FrictionTerm> terms(wheels_.size());
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    const DriveWheel& wheel = robot_.wheels[i];
    const Eigen::Vector2d& d = support_from_com_[i];
    // Contact velocity v_c + w e_z x d = (v_cx - w d_y, v_cy + w d_x).
    terms[i].jacobian << 1.0, 0.0, -d.y(), 0.0, 1.0, d.x();
    const double speed = wheel.side == WheelSide::kLeft ? wheel_speeds.x() : wheel_speeds.y();
    terms[i].rolling = Eigen::Vector2d(wheel.radius * speed, 0.0);
    terms[i].weight = dt * robot_.mu * wheels_[i].normal_force;
    terms[i].scale = Eigen::Vector2d(1.0, robot_.lateral_ratio);
  }
  const Eigen::Vector3d mass(robot_.mass, robot_.mass, robot_.yaw_inertia);
  const ImplicitFrictionProblem problem(mass, predicted, terms);
  const double eps = robot_.slip_regularisation;
  Eigen::Vector3d u(com_velocity_.x(), com_velocity_.y(), yaw_rate_);
  if (!problem.newton(u, eps, kWarmIterations) && !problem.continuation(u, eps)) {
    throw std::runtime_error(
        "planar Coulomb model: the implicit friction step did not converge at t = " + text(time_) +
        " s");
  }
  for (std::size_t i = 0; i < wheels_.size(); ++i) {
    const Eigen::Vector2d slip = terms[i].jacobian * u - terms[i].rolling;
    const Eigen::Vector2d scaled = terms[i].scale.cwiseProduct(slip);
    wheels_[i].slip_velocity = slip;
    wheels_[i].friction_force = -robot_.mu * wheels_[i].normal_force *
                                terms[i].scale.cwiseProduct(scaled) /
                                std::sqrt(scaled.squaredNorm() + eps * eps);
  }
  return u;
}

void PlanarCoulombModel::step(double dt, double wheel_speed_left, double wheel_speed_right) {
  require_positive(dt, "dt");
  require_finite(wheel_speed_left, "wheel_speed_left");
  require_finite(wheel_speed_right, "wheel_speed_right");
  // The wheels' spin momentum about the axle direction, and its rate over this step
  // (zero on the first step: the speeds before it are unknown).
  double spin_momentum = 0.0;
  for (const DriveWheel& wheel : robot_.wheels) {
    spin_momentum += wheel.spin_inertia *
                     (wheel.side == WheelSide::kLeft ? wheel_speed_left : wheel_speed_right);
  }
  const double spin_momentum_rate = time_ > 0.0 ? (spin_momentum - spin_momentum_) / dt : 0.0;
  update_loads(spin_momentum_rate);
  spin_momentum_ = spin_momentum;

  // The body frame turns by w dt: a COM velocity fixed in the world turns by -w dt in it.
  const Eigen::Vector2d turned = rotation(-yaw_rate_ * dt) * com_velocity_;
  const Eigen::Vector3d predicted(turned.x(), turned.y(), yaw_rate_);
  const Eigen::Vector3d u =
      solve_friction_step(predicted, dt, Eigen::Vector2d(wheel_speed_left, wheel_speed_right));

  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  for (const WheelContact& wheel : wheels_) force += wheel.friction_force;
  com_acceleration_ = force / robot_.mass;
  com_velocity_ = u.head<2>();
  yaw_rate_ = u.z();

  // Exact arc of the constant body twist (v, v_lat, w) over dt, in the start frame.
  const PlanarVelocity twist = velocity();
  const double turn = twist.w * dt;
  double along = 0.0;   // sin(turn) / w [s]
  double across = 0.0;  // (1 - cos(turn)) / w [s]
  if (std::abs(turn) < 1e-6) {
    along = dt * (1.0 - turn * turn / 6.0);
    across = dt * turn / 2.0;
  } else {
    along = std::sin(turn) / twist.w;
    across = (1.0 - std::cos(turn)) / twist.w;
  }
  const Eigen::Vector2d displacement(twist.v * along - twist.v_lat * across,
                                     twist.v * across + twist.v_lat * along);
  const Eigen::Vector2d world = rotation(pose_.theta) * displacement;
  pose_.x += world.x();
  pose_.y += world.y();
  pose_.theta += turn;
  time_ += dt;
}

}  // namespace wmr::validation
