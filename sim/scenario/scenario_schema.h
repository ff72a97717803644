#pragma once

#include "sim/scenario/scenario.h"
#include "sim/scenario/schema_reader.h"

namespace wmr {

/// The declarations of every scenario section (sim/scenario/schema.h), read by the
/// loader and listed by the reference. Sections read into the whole Scenario where a
/// key depends on another section (controller.period on physics.dt).
const StructSchema<Scenario>& scenario_root_schema();
const StructSchema<PhysicsConfig>& physics_schema();
const StructSchema<FrictionPatch>& friction_patch_schema();
const StructSchema<MotorConfig>& motors_schema();
const StructSchema<PayloadConfig>& payload_schema();
const StructSchema<ControllerConfig>& controller_limits_schema();
const StructSchema<EncoderConfig>& encoders_schema();
const StructSchema<LogConfig>& log_schema();
const StructSchema<RenderConfig>& render_schema();
const StructSchema<MetricsConfig>& metrics_schema();
const StructSchema<DriveJointNames>& drive_joints_schema();
const StructSchema<CommunicationConfig>& communication_schema();
const StructSchema<UncertaintyConfig>& uncertainty_schema();
const StructSchema<TerrainConfig>& terrain_schema();
const StructSchema<ObstacleConfig>& obstacle_schema();
const StructSchema<DisturbanceConfig>& disturbance_schema();

/// The keys of `trajectory` and `controller` besides the registered parameters.
SectionDoc trajectory_section_doc();
SectionDoc controller_section_doc();
/// `controller.parameters` of a plugin: free names, each a number.
SectionDoc controller_parameters_section_doc();
/// `expect`: a map of metric names to bounds.
SectionDoc expect_section_doc();
/// `robot_args`: free names, each a xacro arg's value.
SectionDoc robot_args_section_doc();

}  // namespace wmr
