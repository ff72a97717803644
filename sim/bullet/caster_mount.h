#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

namespace wmr {

/// How far a fixed caster's mount gives under its static share of the robot's weight [m]:
/// the play of a real ball caster's housing and chassis plate, enough that a caster a few
/// tenths of a millimetre lower than the drive wheels' ground takes a few per cent of the
/// load instead of all of it.
constexpr double kCasterMountDeflection = 3e-3;
/// The mount's travel either way from its rest position [m]: three static deflections, so
/// a caster that takes three times its share hits a hard stop instead of sinking through.
constexpr double kCasterMountTravel = 3.0 * kCasterMountDeflection;

/// A caster mount's spring and damper.
struct CasterMountSpring {
  double stiffness{0.0};  // k [N/m], > 0
  double damping{0.0};    // c [N s/m], >= 0
};

/// The mount of a caster whose static share of the weight is `load` [N] > 0 under
/// `gravity` [m/s^2] > 0: k = load / kCasterMountDeflection, and c = 2 sqrt(k m) critical
/// for the share's mass m = load / g bouncing on it (natural frequency sqrt(g / delta),
/// 57 rad/s or 9 Hz for delta = 3 mm, whatever the robot).
CasterMountSpring caster_mount_spring(double load, double gravity);

/// The spring-damper of a caster's prismatic mount (q its extension along the joint axis
/// from rest [m]) as a soft constraint of Bullet's solver, solved with the contacts:
///   F = -k q_next - c q'_next,   q_next = q + dt q'_next
/// (implicit Euler), i.e. the velocity row
///   q'_next + gamma P = -k q / (c + k dt),   gamma = 1 / (dt (c + k dt)),
/// on the joint's impulse P = F dt (ERP and CFM as ODE derives them from k and c). The
/// solver finds P with the contacts' impulses, so the mass the spring works against is the
/// one the step really moves (the chassis when the caster stands on the ground, the caster
/// alone when it hangs free) and the step is stable for any k, c and masses; at rest it
/// holds F = -k q exactly. The world and the body must outlive it.
class CasterMountConstraint final : public btMultiBodyJointMotor {
 public:
  /// `link`: the caster's prismatic link of `body`.
  CasterMountConstraint(btMultiBody* body, int link, const CasterMountSpring& spring);

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;

  const CasterMountSpring& spring() const { return spring_; }

 private:
  CasterMountSpring spring_;
};

}  // namespace wmr
