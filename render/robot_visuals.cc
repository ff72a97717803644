#include "render/robot_visuals.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>

#include "render/mesh_loader.h"
#include "render/mesh_simplification.h"
#include "render/render_error.h"
#include "sim/io/input_error.h"
#include "sim/io/warning.h"

namespace wmr {
namespace {

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  out.linear() =
      Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
          .normalized()
          .toRotationMatrix();
  return out;
}

// A strip that stands out on the wheel: light on a dark wheel, dark on a light one.
Eigen::Vector4f contrasting(const Eigen::Vector4f& colour) {
  const float luminance = 0.2126f * colour[0] + 0.7152f * colour[1] + 0.0722f * colour[2];
  return luminance < 0.5f ? Eigen::Vector4f(0.95f, 0.95f, 0.95f, 1.0f)
                          : Eigen::Vector4f(0.1f, 0.1f, 0.1f, 1.0f);
}

// Where a part's triangles came from: the surface read from a mesh file (null for a
// primitive or a marker), so that each surface is simplified once however many parts draw it.
struct PartSource {
  const MeshSurface* surface{nullptr};
  std::filesystem::path file;
  std::string link;
};

// Simplifies the largest mesh surfaces until the robot draws at most kRobotTriangleBudget
// triangles (triangle_cap), each no further than that needs; warns where the error bound
// stops a surface above its share.
void simplify_to_budget(std::vector<VisualPart>& parts, const std::vector<PartSource>& sources,
                        const std::filesystem::path& urdf) {
  std::size_t total = 0, fixed = 0;
  std::vector<std::size_t> mesh_triangles;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::size_t triangles = parts[i].mesh.corner_count() / 3;
    total += triangles;
    if (sources[i].surface != nullptr) {
      mesh_triangles.push_back(triangles);
    } else {
      fixed += triangles;
    }
  }
  if (total <= kRobotTriangleBudget) return;
  const std::size_t cap = triangle_cap(mesh_triangles, fixed, kRobotTriangleBudget);
  std::map<const MeshSurface*, TriangleMesh> simplified;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const PartSource& source = sources[i];
    if (source.surface == nullptr || source.surface->mesh.corner_count() / 3 <= cap) continue;
    auto found = simplified.find(source.surface);
    if (found == simplified.end()) {
      SimplifiedMesh result = simplify_mesh(source.surface->mesh, cap);
      const std::size_t kept = result.mesh.corner_count() / 3;
      if (kept > cap) {
        char bound[16];
        std::snprintf(bound, sizeof bound, "%g", 100.0 * kSimplificationError);
        warn(urdf.string() + ": link '" + source.link + "': mesh " + source.file.string() +
             ": simplified from " + std::to_string(source.surface->mesh.corner_count() / 3) +
             " to " + std::to_string(kept) + " triangles, not " + std::to_string(cap) +
             ": fewer would move its surface by over " + bound +
             " % of its size (frames render slower)");
      }
      found = simplified.emplace(source.surface, std::move(result.mesh)).first;
    }
    parts[i].mesh = found->second;
  }
}

}  // namespace

RobotVisuals::RobotVisuals(const RobotModel& model) {
  const urdf::ModelInterface& urdf_model = *model.urdf;
  std::map<std::string, int> index;
  // Breadth-first from the root so that parents precede children.
  std::vector<urdf::LinkConstSharedPtr> order{urdf_model.getRoot()};
  for (std::size_t i = 0; i < order.size(); ++i) {
    index[order[i]->name] = static_cast<int>(i);
    for (const urdf::LinkSharedPtr& child : order[i]->child_links) order.push_back(child);
  }
  links_.resize(order.size());
  std::vector<bool> turns(order.size(), false);
  for (std::size_t i = 0; i < order.size(); ++i) {
    const urdf::JointConstSharedPtr& joint = order[i]->parent_joint;
    if (!joint) continue;
    LinkNode& node = links_[i];
    node.parent = index.at(joint->parent_link_name);
    node.joint_origin = to_isometry(joint->parent_to_joint_origin_transform);
    node.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
    if (node.axis.norm() > 0) node.axis.normalize();
    if (joint->type == urdf::Joint::REVOLUTE || joint->type == urdf::Joint::CONTINUOUS) {
      node.motion = 1;
      turns[i] = true;
    } else if (joint->type == urdf::Joint::PRISMATIC) {
      node.motion = 2;
    }
    const auto lists = [&](const std::vector<std::string>& names) {
      return std::find(names.begin(), names.end(), joint->name) != names.end();
    };
    if (lists(model.drive_joints.left)) node.drive = 1;
    if (lists(model.drive_joints.right)) node.drive = 2;
  }
  // The root link stands so that the axle centre (on the ground) is at the pose.
  axle_centre_ = model.axle_centre;
  base_height_ = -model.axle_centre.z();

  // Each file and scale is read once: both wheels usually draw the same meshes, and
  // assimp's OBJ reader alone spends ~50 ms on a 16 MB line buffer per file.
  std::map<std::pair<std::filesystem::path, std::array<double, 3>>, std::vector<MeshSurface>>
      read_meshes;
  std::vector<PartSource> sources;  // one per part
  for (std::size_t i = 0; i < order.size(); ++i) {
    const urdf::Link& link = *order[i];
    for (const urdf::VisualSharedPtr& visual : link.visual_array) {
      if (!visual || !visual->geometry) continue;
      std::vector<MeshSurface> surfaces;  // of a <mesh>; one untextured for a primitive
      const std::vector<MeshSurface>* read = nullptr;  // the surfaces' originals (a <mesh>)
      std::filesystem::path mesh_file;
      const auto add_primitive = [&surfaces](TriangleMesh mesh) {
        surfaces.emplace_back().mesh = std::move(mesh);
      };
      bool marked_cylinder = false;
      double cylinder_radius = 0, cylinder_length = 0;
      switch (visual->geometry->type) {
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*visual->geometry);
          add_primitive(make_box_mesh(Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z)));
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cylinder = static_cast<const urdf::Cylinder&>(*visual->geometry);
          add_primitive(make_cylinder_mesh(cylinder.radius, cylinder.length, 40));
          marked_cylinder = turns[i];
          cylinder_radius = cylinder.radius;
          cylinder_length = cylinder.length;
          break;
        }
        case urdf::Geometry::SPHERE: {
          const auto& sphere = static_cast<const urdf::Sphere&>(*visual->geometry);
          add_primitive(make_sphere_mesh(sphere.radius, 24, 12));
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& mesh = static_cast<const urdf::Mesh&>(*visual->geometry);
          // Resolved and read at load (RobotModel::meshes); drawn from the same file.
          const RobotMesh& resolved = model.mesh(link.name, mesh.filename, false);
          const std::filesystem::path& file = resolved.file;
          const auto key =
              std::make_pair(file, std::array{mesh.scale.x, mesh.scale.y, mesh.scale.z});
          try {
            auto found = read_meshes.find(key);
            if (found == read_meshes.end()) {
              found = read_meshes
                          .emplace(key, load_mesh(file, Eigen::Vector3d(mesh.scale.x, mesh.scale.y,
                                                                        mesh.scale.z))
                                            .surfaces)
                          .first;
            }
            surfaces = found->second;
            read = &found->second;
            mesh_file = file;
          } catch (const RenderError& e) {
            // The robot's files are bad input (exit 2), found when a run first draws them.
            throw InputError(model.source.string() + ":" + std::to_string(resolved.line) +
                             ": link '" + link.name + "': " + e.what());
          }
          break;
        }
      }
      for (std::size_t s = 0; s < surfaces.size(); ++s) {
        MeshSurface& surface = surfaces[s];
        const PartSource source{read != nullptr ? &(*read)[s] : nullptr, mesh_file, link.name};
        VisualPart part;
        part.link = static_cast<int>(i);
        part.link_to_visual = to_isometry(visual->origin);
        part.mesh = std::move(surface.mesh);
        part.texture = std::move(surface.texture);
        part.texture_file = std::move(surface.texture_file);
        if (visual->material) {
          const urdf::Color& c = visual->material->color;
          part.colour = Eigen::Vector4f(c.r, c.g, c.b, c.a);
        } else if (surface.colour) {
          part.colour = *surface.colour;
        }
        if (marked_cylinder) {
          VisualPart marker = part;
          marker.mesh = make_cylinder_marker_mesh(cylinder_radius, cylinder_length);
          marker.colour = contrasting(part.colour);
          parts_.push_back(std::move(part));
          parts_.push_back(std::move(marker));
          sources.push_back(source);
          sources.push_back({});
        } else {
          parts_.push_back(std::move(part));
          sources.push_back(source);
        }
      }
    }
  }

  simplify_to_budget(parts_, sources, model.source);

  const std::vector<Eigen::Isometry3d> rest = link_poses(Pose2{}, 0.0, 0.0);
  for (const VisualPart& part : parts_) {
    const Eigen::Isometry3d pose = rest[static_cast<std::size_t>(part.link)] * part.link_to_visual;
    for (std::size_t c = 0; c < part.mesh.corner_count(); ++c) {
      const Eigen::Vector3d p(part.mesh.positions[3 * c], part.mesh.positions[3 * c + 1],
                              part.mesh.positions[3 * c + 2]);
      rest_bounds_.extend(pose * p);
    }
  }
}

std::vector<Eigen::Isometry3d> RobotVisuals::link_poses(const Pose2& pose, double wheel_angle_l,
                                                        double wheel_angle_r) const {
  return link_poses(Eigen::Vector3d(pose.x, pose.y, 0.0),
                    Eigen::AngleAxisd(pose.theta, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                    wheel_angle_l, wheel_angle_r);
}

std::vector<Eigen::Isometry3d> RobotVisuals::link_poses(const Eigen::Vector3d& axle_ground,
                                                        const Eigen::Matrix3d& attitude,
                                                        double wheel_angle_l,
                                                        double wheel_angle_r) const {
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = attitude;
  base.translation() = axle_ground - base.linear() * axle_centre_;
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const LinkNode& node = links_[i];
    if (node.parent < 0) {
      poses[i] = base;
      continue;
    }
    const double q = node.drive == 1 ? wheel_angle_l : node.drive == 2 ? wheel_angle_r : 0.0;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (node.motion == 1) motion.linear() = Eigen::AngleAxisd(q, node.axis).toRotationMatrix();
    if (node.motion == 2) motion.translation() = q * node.axis;
    poses[i] = poses[static_cast<std::size_t>(node.parent)] * node.joint_origin * motion;
  }
  return poses;
}

}  // namespace wmr
