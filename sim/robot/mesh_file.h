#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace wmr {

/// The points of a mesh file (STL binary or ASCII, Collada, OBJ, or anything else assimp
/// reads) in the file's own units and axes, every node's transform applied: what a
/// collision hull or a wheel radius is computed from.
///
/// Collada's <up_axis> is not applied, as RViz does not apply it (RViz skips assimp's
/// root-node rotation): a URDF's meshes are drawn and collide in the link frame as
/// authored. Collada's <unit meter> is applied.
struct MeshPoints {
  std::vector<Eigen::Vector3d> points;  // [file units; * URDF scale = m]
  int triangles{0};                     // faces with three corners
};

/// The largest mesh file a robot may name [bytes]: the URDF loader refuses a bigger one
/// before assimp reads it (a path to a disk image or /proc/kcore must not take the run's
/// memory).
inline constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t{256} << 20;

/// Throws std::runtime_error when assimp cannot read the file (never with assimp's own
/// message, which may quote the file's content), or when it holds no triangles.
std::shared_ptr<const MeshPoints> read_mesh_points(const std::filesystem::path& file);

/// Sets the assimp importer options that read_mesh_points uses (the Collada up-axis
/// rule above), so that the renderer reads files the same way. `importer` is an
/// Assimp::Importer*, passed untyped to keep assimp out of this header.
void configure_mesh_importer(void* importer);

}  // namespace wmr
