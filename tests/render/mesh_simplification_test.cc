// Tests render/mesh_simplification.h: a fine sphere and a fine box come down to the
// target within the error bound, the box keeping its faces flat and its size exactly; a
// surface too bumpy for the bound stops above the target; light meshes stay as they are;
// and the triangle cap shares a budget so that only the largest meshes give triangles up.
#include "render/mesh_simplification.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmr {
namespace {

Eigen::Vector3d corner(const TriangleMesh& mesh, std::size_t i) {
  return Eigen::Vector3d(mesh.positions[3 * i], mesh.positions[3 * i + 1],
                         mesh.positions[3 * i + 2]);
}

Eigen::Vector3d corner_normal(const TriangleMesh& mesh, std::size_t i) {
  return Eigen::Vector3d(mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]);
}

std::size_t triangles(const TriangleMesh& mesh) { return mesh.corner_count() / 3; }

// A box of `size` centred on the origin with each face an n x n grid of quads,
// counter-clockwise from outside. Corners come from one integer lattice, so that faces
// meeting at an edge share its corners exactly (a closed mesh).
TriangleMesh grid_box(const Eigen::Vector3d& size, int n) {
  TriangleMesh mesh;
  const auto at = [&](const Eigen::Vector3i& lattice) {
    return Eigen::Vector3d(
        size.cwiseProduct(lattice.cast<double>() / n - Eigen::Vector3d::Constant(0.5)));
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (const int side : {0, 1}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      Eigen::Vector3d normal = Eigen::Vector3d::Zero();
      normal[axis] = side == 1 ? 1.0 : -1.0;
      const auto p = [&](int i, int j) {
        Eigen::Vector3i lattice;
        lattice[axis] = side * n;
        lattice[a] = side == 1 ? i : j;  // swapped on the far side: its winding turns
        lattice[b] = side == 1 ? j : i;
        return at(lattice);
      };
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          for (const Eigen::Vector3d& q :
               {p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j), p(i + 1, j + 1), p(i, j + 1)}) {
            mesh.add_corner(q, normal);
          }
        }
      }
    }
  }
  return mesh;
}

TEST(MeshSimplificationTest, FineSphereComesDownToTheTargetAndKeepsItsSilhouette) {
  const double r = 0.2;
  const TriangleMesh sphere = make_sphere_mesh(r, 400, 200);  // 160,000 triangles
  ASSERT_EQ(triangles(sphere), 160000u);
  const SimplifiedMesh out = simplify_mesh(sphere, 8000);
  // Never more than the target, and not far below it: the edge collapses stop there.
  EXPECT_LE(triangles(out.mesh), 8000u);
  EXPECT_GE(triangles(out.mesh), 7200u);
  EXPECT_LE(out.error, kSimplificationError);
  // The surface stays near the sphere. meshoptimizer's error is its quadric estimate of
  // the deviation from the original facets, relative to the largest extent 2r (0.22 mm
  // reached here); the facets' interiors deviate more, by up to 0.52 mm measured at
  // their centroids (a new facet of circumradius c sags c^2 / 2r inside the sphere), so
  // the test allows three times the bound, 1.2 mm, as the silhouette's tolerance.
  const double tolerance = 3 * kSimplificationError * 2 * r;
  for (std::size_t t = 0; t < triangles(out.mesh); ++t) {
    const Eigen::Vector3d centroid =
        (corner(out.mesh, 3 * t) + corner(out.mesh, 3 * t + 1) + corner(out.mesh, 3 * t + 2)) / 3;
    ASSERT_NEAR(centroid.norm(), r, tolerance) << "triangle " << t;
  }
  // Rebuilt normals are smooth (neighbouring facets meet at ~3 degrees, under the
  // crease angle): within 5 degrees of the radial direction at their corner, but for the
  // slivers the collapses leave in the poles' 400-triangle fans, under 1 % of the area.
  double area = 0, bent_area = 0;
  for (std::size_t t = 0; t < triangles(out.mesh); ++t) {
    const Eigen::Vector3d a = corner(out.mesh, 3 * t);
    const double facet =
        (corner(out.mesh, 3 * t + 1) - a).cross(corner(out.mesh, 3 * t + 2) - a).norm() / 2;
    area += facet;
    for (std::size_t i = 3 * t; i < 3 * t + 3; ++i) {
      const double cos_angle = corner_normal(out.mesh, i).dot(corner(out.mesh, i).normalized());
      if (cos_angle < std::cos(5.0 * std::numbers::pi / 180)) bent_area += facet / 3;
    }
  }
  EXPECT_LT(bent_area, 0.01 * area);
}

TEST(MeshSimplificationTest, FineBoxKeepsItsSizeAndFlatFaces) {
  const Eigen::Vector3d size(0.7, 0.44, 0.2);
  const TriangleMesh box = grid_box(size, 60);  // 6 faces x 2 x 60^2 = 43,200 triangles
  ASSERT_EQ(triangles(box), 43200u);
  const SimplifiedMesh out = simplify_mesh(box, 1000);
  // Collapses within a flat face cost nothing, so the collapses go on to the target.
  EXPECT_LE(triangles(out.mesh), 1000u);
  EXPECT_GE(triangles(out.mesh), 900u);
  EXPECT_LE(out.error, kSimplificationError);
  // Every corner on the box's surface within the bound (relative to the largest extent,
  // 0.7 mm), the box's size kept to that bound, and the faces flat-shaded: the 90-degree
  // edges are creases (over kCreaseAngleDegrees), so normals do not bend round them. A
  // corner normal off the axes belongs to a sliver the collapses left across an edge:
  // at most 1 % of the area.
  const double bound = kSimplificationError * size.maxCoeff();
  Eigen::AlignedBox3d bounds;
  double area = 0, bent_area = 0;
  for (std::size_t i = 0; i < out.mesh.corner_count(); ++i) {
    const Eigen::Vector3d p = corner(out.mesh, i);
    bounds.extend(p);
    ASSERT_LE((size / 2 - p.cwiseAbs()).minCoeff(), bound) << "corner " << i;
    if (i % 3 == 0) {
      const double a = (corner(out.mesh, i + 1) - p).cross(corner(out.mesh, i + 2) - p).norm() / 2;
      area += a;
      for (std::size_t k = i; k < i + 3; ++k) {
        if (corner_normal(out.mesh, k).cwiseAbs().maxCoeff() <
            std::cos(1.0 * std::numbers::pi / 180)) {
          bent_area += a / 3;
        }
      }
    }
  }
  EXPECT_LT((bounds.sizes() - size).cwiseAbs().maxCoeff(), bound);
  EXPECT_LT(bent_area, 0.01 * area);
}

TEST(MeshSimplificationTest, SurfaceTooBumpyForTheBoundStopsAboveTheTarget) {
  // Bumps of 2 % of the radius, 40 around: flattening any of them moves the surface by
  // up to 0.02 r = 1 % of the extent 2r, ten times the bound, so the collapses stop.
  const double r = 0.2;
  TriangleMesh bumpy;
  const TriangleMesh sphere = make_sphere_mesh(r, 240, 120);
  for (std::size_t i = 0; i < sphere.corner_count(); ++i) {
    const Eigen::Vector3d d = corner(sphere, i).normalized();
    const double bump = 1 + 0.02 * std::sin(40 * std::atan2(d.y(), d.x())) * std::sin(20 * d.z());
    bumpy.add_corner(r * bump * d, d);
  }
  const SimplifiedMesh out = simplify_mesh(bumpy, 500);
  EXPECT_GT(triangles(out.mesh), 5000u);
  EXPECT_LE(out.error, kSimplificationError);
}

TEST(MeshSimplificationTest, MeshUnderTheTargetIsUnchanged) {
  const TriangleMesh sphere = make_sphere_mesh(0.1, 24, 12);
  const SimplifiedMesh out = simplify_mesh(sphere, triangles(sphere));
  EXPECT_EQ(out.mesh.positions, sphere.positions);
  EXPECT_EQ(out.mesh.normals, sphere.normals);
  EXPECT_EQ(out.error, 0.0f);
}

TEST(MeshSimplificationTest, TexturedMeshKeepsItsTextureCoordinates) {
  // Texture coordinates (s, t) = (x + 0.5, y + 0.5) on a fine flat square: after
  // simplification each corner still carries its own position's.
  TriangleMesh square;
  const int n = 80;
  const auto p = [&](int i, int j) {
    return Eigen::Vector3d(1.0 * i / n - 0.5, 1.0 * j / n - 0.5, 0);
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (const Eigen::Vector3d& q :
           {p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j), p(i + 1, j + 1), p(i, j + 1)}) {
        square.add_corner(q, Eigen::Vector3d::UnitZ(), Eigen::Vector2d(q.x() + 0.5, q.y() + 0.5));
      }
    }
  }
  const SimplifiedMesh out = simplify_mesh(square, 200);
  ASSERT_TRUE(out.mesh.textured());
  EXPECT_LE(triangles(out.mesh), 200u);
  for (std::size_t i = 0; i < out.mesh.corner_count(); ++i) {
    ASSERT_NEAR(out.mesh.texcoords[2 * i], out.mesh.positions[3 * i] + 0.5, 1e-6);
    ASSERT_NEAR(out.mesh.texcoords[2 * i + 1], out.mesh.positions[3 * i + 1] + 0.5, 1e-6);
  }
}

TEST(MeshSimplificationTest, TriangleCapTakesFromTheLargestMeshesFirst) {
  // Budget 20,000 less 500 fixed leaves 19,500: the 100- and 1,000-triangle meshes fit
  // whole, and the 50,000-triangle one gets the remaining 18,400.
  EXPECT_EQ(triangle_cap({100, 50000, 1000}, 500, 20000), 18400u);
  // Two wheels drawing one 30,000-triangle mesh share 20,000: 10,000 each.
  EXPECT_EQ(triangle_cap({30000, 30000}, 0, 20000), 10000u);
  // Everything fits: the cap is the largest mesh, and nothing is simplified.
  EXPECT_EQ(triangle_cap({100, 3000}, 500, 20000), 3000u);
  // Nothing left after the fixed triangles: one triangle, not zero.
  EXPECT_EQ(triangle_cap({5000}, 30000, 20000), 1u);
}

}  // namespace
}  // namespace wmr
