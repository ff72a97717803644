#include "render/triangle_mesh.h"

#include <cmath>
#include <numbers>

namespace wmr {
namespace {

void add_quad(TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
              const Eigen::Vector3d& c, const Eigen::Vector3d& d, const Eigen::Vector3d& na,
              const Eigen::Vector3d& nb, const Eigen::Vector3d& nc, const Eigen::Vector3d& nd) {
  mesh.add_corner(a, na);
  mesh.add_corner(b, nb);
  mesh.add_corner(c, nc);
  mesh.add_corner(a, na);
  mesh.add_corner(c, nc);
  mesh.add_corner(d, nd);
}

void add_flat_quad(TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                   const Eigen::Vector3d& c, const Eigen::Vector3d& d) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  add_quad(mesh, a, b, c, d, n, n, n, n);
}

}  // namespace

void TriangleMesh::add_corner(const Eigen::Vector3d& position, const Eigen::Vector3d& normal) {
  for (int i = 0; i < 3; ++i) {
    positions.push_back(static_cast<float>(position[i]));
    normals.push_back(static_cast<float>(normal[i]));
  }
}

void TriangleMesh::add_corner(const Eigen::Vector3d& position, const Eigen::Vector3d& normal,
                              const Eigen::Vector2d& texcoord) {
  add_corner(position, normal);
  texcoords.push_back(static_cast<float>(texcoord.x()));
  texcoords.push_back(static_cast<float>(texcoord.y()));
}

void TriangleMesh::append(const TriangleMesh& other, const Eigen::Isometry3d& pose) {
  for (std::size_t i = 0; i < other.corner_count(); ++i) {
    const Eigen::Vector3d p(other.positions[3 * i], other.positions[3 * i + 1],
                            other.positions[3 * i + 2]);
    const Eigen::Vector3d n(other.normals[3 * i], other.normals[3 * i + 1],
                            other.normals[3 * i + 2]);
    add_corner(pose * p, pose.linear() * n);
  }
  texcoords.insert(texcoords.end(), other.texcoords.begin(), other.texcoords.end());
}

TriangleMesh make_box_mesh(const Eigen::Vector3d& size) {
  TriangleMesh mesh;
  const Eigen::Vector3d h = size / 2;
  const auto p = [&](double sx, double sy, double sz) {
    return Eigen::Vector3d(sx * h.x(), sy * h.y(), sz * h.z());
  };
  // Counter-clockwise seen from outside.
  add_flat_quad(mesh, p(1, -1, -1), p(1, 1, -1), p(1, 1, 1), p(1, -1, 1));
  add_flat_quad(mesh, p(-1, 1, -1), p(-1, -1, -1), p(-1, -1, 1), p(-1, 1, 1));
  add_flat_quad(mesh, p(1, 1, -1), p(-1, 1, -1), p(-1, 1, 1), p(1, 1, 1));
  add_flat_quad(mesh, p(-1, -1, -1), p(1, -1, -1), p(1, -1, 1), p(-1, -1, 1));
  add_flat_quad(mesh, p(-1, -1, 1), p(1, -1, 1), p(1, 1, 1), p(-1, 1, 1));
  add_flat_quad(mesh, p(-1, 1, -1), p(1, 1, -1), p(1, -1, -1), p(-1, -1, -1));
  return mesh;
}

TriangleMesh make_cylinder_mesh(double radius, double length, int segments) {
  TriangleMesh mesh;
  const double hz = length / 2;
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  for (int s = 0; s < segments; ++s) {
    const double a0 = 2 * std::numbers::pi * s / segments;
    const double a1 = 2 * std::numbers::pi * (s + 1) / segments;
    const Eigen::Vector3d n0(std::cos(a0), std::sin(a0), 0);
    const Eigen::Vector3d n1(std::cos(a1), std::sin(a1), 0);
    const Eigen::Vector3d b0 = radius * n0 - hz * up;
    const Eigen::Vector3d b1 = radius * n1 - hz * up;
    add_quad(mesh, b0, b1, b1 + length * up, b0 + length * up, n0, n1, n1, n0);
    mesh.add_corner(hz * up, up);
    mesh.add_corner(b0 + length * up, up);
    mesh.add_corner(b1 + length * up, up);
    mesh.add_corner(-hz * up, -up);
    mesh.add_corner(b1, -up);
    mesh.add_corner(b0, -up);
  }
  return mesh;
}

TriangleMesh make_cylinder_marker_mesh(double radius, double length) {
  TriangleMesh mesh;
  const double proud = 0.001;  // [m] above the cap, against depth fighting
  const double half_width = 0.12 * radius;
  for (const double side : {1.0, -1.0}) {
    const double z = side * (length / 2 + proud);
    const Eigen::Vector3d a(0.15 * radius, -half_width, z);
    const Eigen::Vector3d b(0.95 * radius, -half_width, z);
    const Eigen::Vector3d c(0.95 * radius, half_width, z);
    const Eigen::Vector3d d(0.15 * radius, half_width, z);
    if (side > 0) {
      add_flat_quad(mesh, a, b, c, d);
    } else {
      add_flat_quad(mesh, d, c, b, a);
    }
  }
  return mesh;
}

TriangleMesh make_sphere_mesh(double radius, int slices, int stacks) {
  TriangleMesh mesh;
  const auto point = [&](int i, int j) {
    const double polar = std::numbers::pi * j / stacks;
    const double azimuth = 2 * std::numbers::pi * i / slices;
    return Eigen::Vector3d(std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                           std::cos(polar));
  };
  for (int j = 0; j < stacks; ++j) {
    for (int i = 0; i < slices; ++i) {
      const Eigen::Vector3d a = point(i, j), b = point(i, j + 1), c = point(i + 1, j + 1),
                            d = point(i + 1, j);
      add_quad(mesh, radius * a, radius * b, radius * c, radius * d, a, b, c, d);
    }
  }
  return mesh;
}

}  // namespace wmr
