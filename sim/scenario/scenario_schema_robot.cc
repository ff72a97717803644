// The robot's sections: motors, payload, encoders, uncertainty and the drive joints.

#include <algorithm>

#include "sim/scenario/scenario_schema.h"
#include "sim/scenario/scenario_schema_keys.h"

namespace wmr {

using scenario_schema_detail::read_positive_numbers;

namespace {

void read_payload_inertia(const YAML::Node& node, const std::string& path,
                          const std::filesystem::path& file, PayloadConfig& payload) {
  const std::vector<double> inertia = as_number_list(file, node, path, 3);
  for (std::size_t i = 0; i < 3; ++i) {
    if (inertia[i] < 0.0) {
      throw_at(file, node[i], path + "[" + std::to_string(i) + "]", "must be >= 0");
    }
  }
  if (inertia[0] + inertia[1] < inertia[2] || inertia[1] + inertia[2] < inertia[0] ||
      inertia[0] + inertia[2] < inertia[1]) {
    throw_at(file, node, path, "principal moments must obey I_a + I_b >= I_c");
  }
  std::copy(inertia.begin(), inertia.end(), payload.inertia.begin());
}

}  // namespace

const StructSchema<MotorConfig>& motors_schema() {
  using M = MotorConfig;
  static const auto schema =
      StructSchema<M>("motors",
                      "each drive wheel's DC motor with gearbox and its PI wheel-speed driver "
                      "(physics mode; equations in sim/drive/dc_motor.h and "
                      "wheel_speed_driver.h)")
          .number("resistance", &M::resistance, Bound::kPositive, "ohm", "armature resistance R")
          .number("inductance", &M::inductance, Bound::kNonNegative, "H",
                  "armature inductance L (0: the current is static)")
          .number("torque_constant", &M::torque_constant, Bound::kPositive, "N m/A",
                  "torque constant k_t")
          .number("back_emf_constant", &M::back_emf_constant, Bound::kPositive, "V s/rad",
                  "back-EMF constant k_e")
          .number("gear_ratio", &M::gear_ratio, Bound::kPositive, "-", "motor turns per wheel turn")
          .number("supply_voltage", &M::supply_voltage, Bound::kPositive, "V",
                  "limit on |armature voltage|")
          .number("current_limit", &M::current_limit, Bound::kPositive, "A",
                  "limit on |armature current| (sized to traction on the paper robot)")
          .number("viscous_friction", &M::viscous_friction, Bound::kNonNegative, "N m s/rad",
                  "viscous friction at the wheel")
          .number("coulomb_friction", &M::coulomb_friction, Bound::kNonNegative, "N m",
                  "Coulomb friction at the wheel")
          .number("driver_rate", &M::driver_rate, Bound::kPositive, "Hz",
                  "PI driver update rate (at most once per physics step)")
          .number("driver_kp", &M::driver_kp, Bound::kNonNegative, "V/(rad/s)",
                  "driver proportional gain on the wheel-speed error")
          .number("driver_ki", &M::driver_ki, Bound::kNonNegative, "V/rad",
                  "driver integral gain on the wheel-angle error")
          .number("dead_band", &M::dead_band, Bound::kNonNegative, "V",
                  "armature voltages below this in magnitude give none (an H-bridge's least "
                  "duty); larger ones pass as they are")
          .number("rotor_inertia", &M::rotor_inertia, Bound::kNonNegative, "kg m^2",
                  "rotor inertia J_r about the motor shaft; each drive wheel carries N^2 J_r "
                  "more about its axle");
  return schema;
}

const StructSchema<PayloadConfig>& payload_schema() {
  static const auto schema =
      StructSchema<PayloadConfig>("payload", "an extra mass rigidly attached to the chassis")
          .number("mass", &PayloadConfig::mass, Bound::kPositive, "kg", "its mass", true)
          .numbers<3>("position", &PayloadConfig::position, "m", "its centre of mass in base_link",
                      true)
          .custom({"inertia", "list of 3 numbers", "kg m^2", "[0, 0, 0]", ">= 0, I_a + I_b >= I_c",
                   "principal moments about its centre of mass", "", 3},
                  read_payload_inertia);
  return schema;
}

const StructSchema<EncoderConfig>& encoders_schema() {
  using E = EncoderConfig;
  static const auto schema =
      StructSchema<E>("encoders", "the drive wheels' incremental encoders, read every period")
          .integer("ppr", &E::pulses_per_revolution, 1, 1 << 24, "pulses/rev",
                   "pulses per wheel revolution (paper section 3: 500)")
          .boolean("quadrature", &E::quadrature, "x4 decoding: four counts per pulse")
          .number("noise_counts", &E::noise_counts, Bound::kNonNegative, "counts",
                  "standard deviation of Gaussian jitter on each reading (seeded)")
          .number("missed_count_probability", &E::missed_count_probability, Bound::kProbability,
                  "-", "chance that one count step is lost for good (seeded)");
  return schema;
}

const StructSchema<UncertaintyConfig>& uncertainty_schema() {
  using U = UncertaintyConfig;
  const auto positive_pair = [](const YAML::Node& node, const std::string& path,
                                const std::filesystem::path& file, U& u) {
    read_positive_numbers(node, path, file, 2, u.wheel_radius_scale.data());
  };
  static const auto schema =
      StructSchema<U>("uncertainty",
                      "how the simulated robot differs from its URDF, which the controller and "
                      "odometry keep (each factor true / nominal; physics mode)")
          .custom({"wheel_radius_scale", "list of 2 numbers", "-", "[1, 1]", "> 0",
                   "left and right drive wheels' true radius / nominal", "", 2},
                  positive_pair)
          .number("track_width_scale", &U::track_width_scale, Bound::kPositive, "-",
                  "the drive joints' true lateral distance from the axle centre / nominal")
          .number("mass_scale", &U::mass_scale, Bound::kPositive, "-",
                  "every URDF link's true mass and inertia / nominal (a payload is not scaled)");
  return schema;
}

const StructSchema<DriveJointNames>& drive_joints_schema() {
  // One joint name, or a list of them (skid steer: every driven joint of that side).
  const auto names = [](std::vector<std::string> DriveJointNames::*member) {
    return [member](const YAML::Node& node, const std::string& path,
                    const std::filesystem::path& file, DriveJointNames& joints) {
      std::vector<std::string>& out = joints.*member;
      out.clear();
      if (!node.IsSequence()) {
        out.push_back(as_string(file, node, path));
        return;
      }
      if (node.size() == 0) throw_at(file, node, path, "expected at least one joint name");
      for (std::size_t i = 0; i < node.size(); ++i) {
        out.push_back(as_string(file, node[i], path + "[" + std::to_string(i) + "]"));
      }
    };
  };
  static const auto schema =
      StructSchema<DriveJointNames>("drive_joints", "the URDF joints of the driven wheels")
          .custom({"left", "string or list of strings", "", "left_wheel_joint", "",
                   "left side's driven joint, or all of them (skid steer)"},
                  names(&DriveJointNames::left))
          .custom({"right", "string or list of strings", "", "right_wheel_joint", "",
                   "right side's driven joint, or all of them (skid steer)"},
                  names(&DriveJointNames::right));
  return schema;
}

}  // namespace wmr
