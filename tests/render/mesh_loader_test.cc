// Tests render/mesh_loader.h: Collada's up axis is ignored and its unit applied as in
// RViz, diffuse textures of Collada and OBJ files come with their texture coordinates,
// and a missing texture is a RenderError naming the mesh and the texture.
#include "render/mesh_loader.h"

#include <gtest/gtest.h>

#include <regex>

#include "render/render_error.h"
#include "tests/render/render_test_files.h"

namespace wmr {
namespace {

using testing::BoxFile;

class MeshLoaderTest : public testing::ScratchFolderTest {
 protected:
  // A 4 x 4 texture: red, green / blue, yellow quadrants (top row first).
  void write_quadrant_texture(const std::filesystem::path& file) {
    testing::write_png_file(
        file, testing::quadrant_image(
                  4, {{{220, 40, 40}, {40, 200, 60}, {40, 70, 220}, {230, 210, 40}}}));
  }
};

Eigen::AlignedBox3d bounds(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (std::size_t i = 0; i < mesh.corner_count(); ++i) {
    box.extend(Eigen::Vector3d(mesh.positions[3 * i], mesh.positions[3 * i + 1],
                               mesh.positions[3 * i + 2]));
  }
  return box;
}

TEST_F(MeshLoaderTest, ZUpColladaStaysElongatedAlongZ) {
  // assimp alone would turn a Z_UP file to Y_UP (z -> y); RViz skips that rotation.
  testing::write_text(dir_ / "tall.dae", testing::box_collada(BoxFile{}));
  const LoadedMesh loaded = load_mesh(dir_ / "tall.dae", Eigen::Vector3d::Ones());
  ASSERT_EQ(loaded.surfaces.size(), 1u);
  const Eigen::Vector3d size = bounds(loaded.surfaces[0].mesh).sizes();
  EXPECT_NEAR(size.x(), 0.1, 1e-6);
  EXPECT_NEAR(size.y(), 0.1, 1e-6);
  EXPECT_NEAR(size.z(), 0.4, 1e-6);
  EXPECT_EQ(loaded.surfaces[0].mesh.corner_count(), 36u);
  EXPECT_FALSE(loaded.surfaces[0].mesh.textured());
}

TEST_F(MeshLoaderTest, YUpColladaIsDrawnAsAuthoredToo) {
  // RViz applies no up axis at all: the same vertices under Y_UP are the same triangles,
  // still tall along z (lying on its side, were the file meant with y up).
  BoxFile box;
  box.up_axis = "Y_UP";
  testing::write_text(dir_ / "tall_y_up.dae", testing::box_collada(box));
  const Eigen::Vector3d size =
      bounds(load_mesh(dir_ / "tall_y_up.dae", Eigen::Vector3d::Ones()).surfaces[0].mesh).sizes();
  EXPECT_NEAR(size.x(), 0.1, 1e-6);
  EXPECT_NEAR(size.y(), 0.1, 1e-6);
  EXPECT_NEAR(size.z(), 0.4, 1e-6);
}

TEST_F(MeshLoaderTest, ColladaUnitAndUrdfScaleApply) {
  // 10 x 10 x 40 cm in a file of centimetres, URDF scale (1, 2, 0.5).
  BoxFile box;
  box.size = {10, 10, 40};
  box.unit = 0.01;
  testing::write_text(dir_ / "centimetres.dae", testing::box_collada(box));
  const Eigen::Vector3d size =
      bounds(load_mesh(dir_ / "centimetres.dae", Eigen::Vector3d(1, 2, 0.5)).surfaces[0].mesh)
          .sizes();
  EXPECT_NEAR(size.x(), 0.1, 1e-6);
  EXPECT_NEAR(size.y(), 0.2, 1e-6);
  EXPECT_NEAR(size.z(), 0.2, 1e-6);
}

TEST_F(MeshLoaderTest, TexturedColladaCarriesItsTextureResolvedBesideTheMesh) {
  write_quadrant_texture(dir_ / "meshes" / "textures" / "skin.png");
  BoxFile box;
  box.texture = "textures/skin.png";
  testing::write_text(dir_ / "meshes" / "skin.dae", testing::box_collada(box));
  const LoadedMesh loaded = load_mesh(dir_ / "meshes" / "skin.dae", Eigen::Vector3d::Ones());
  ASSERT_EQ(loaded.surfaces.size(), 1u);
  const MeshSurface& surface = loaded.surfaces[0];
  ASSERT_NE(surface.texture, nullptr);
  EXPECT_EQ(surface.texture_file, dir_ / "meshes" / "textures" / "skin.png");
  EXPECT_EQ(surface.texture->width, 4);
  EXPECT_EQ(surface.texture->rgba[0], 220);  // top-left texel red
  ASSERT_TRUE(surface.mesh.textured());
  ASSERT_EQ(surface.mesh.texcoords.size(), 2 * surface.mesh.corner_count());
  // Each face's corners carry (u, v) = (0,0) (1,0) (1,1) (0,1); t = 1 - v counts from
  // the top row. The top face's (+x, +y) corner: u = 1, v = 1, so (s, t) = (1, 0).
  bool found = false;
  for (std::size_t i = 0; i < surface.mesh.corner_count(); ++i) {
    const Eigen::Vector3f p(surface.mesh.positions[3 * i], surface.mesh.positions[3 * i + 1],
                            surface.mesh.positions[3 * i + 2]);
    const Eigen::Vector3f n(surface.mesh.normals[3 * i], surface.mesh.normals[3 * i + 1],
                            surface.mesh.normals[3 * i + 2]);
    if (n.z() > 0.9f && p.x() > 0 && p.y() > 0) {
      found = true;
      EXPECT_NEAR(surface.mesh.texcoords[2 * i], 1.0, 1e-6);
      EXPECT_NEAR(surface.mesh.texcoords[2 * i + 1], 0.0, 1e-6);
    }
    if (n.z() > 0.9f && p.x() < 0 && p.y() < 0) {
      EXPECT_NEAR(surface.mesh.texcoords[2 * i], 0.0, 1e-6);
      EXPECT_NEAR(surface.mesh.texcoords[2 * i + 1], 1.0, 1e-6);
    }
  }
  EXPECT_TRUE(found);
}

TEST_F(MeshLoaderTest, TexturedObjCarriesItsMapKd) {
  write_quadrant_texture(dir_ / "skin.png");
  BoxFile box;
  box.texture = "skin.png";
  testing::write_box_obj(dir_, "skin.obj", "skin.mtl", box);
  const LoadedMesh loaded = load_mesh(dir_ / "skin.obj", Eigen::Vector3d::Ones());
  ASSERT_EQ(loaded.surfaces.size(), 1u);
  ASSERT_NE(loaded.surfaces[0].texture, nullptr);
  EXPECT_EQ(loaded.surfaces[0].texture_file, dir_ / "skin.png");
  EXPECT_EQ(loaded.surfaces[0].mesh.corner_count(), 36u);
  EXPECT_TRUE(loaded.surfaces[0].mesh.textured());
}

TEST_F(MeshLoaderTest, UntexturedMaterialKeepsItsDiffuseColour) {
  BoxFile box;
  box.colour = {0.25, 0.5, 0.75};
  testing::write_text(dir_ / "plain.dae", testing::box_collada(box));
  const LoadedMesh loaded = load_mesh(dir_ / "plain.dae", Eigen::Vector3d::Ones());
  ASSERT_EQ(loaded.surfaces.size(), 1u);
  EXPECT_EQ(loaded.surfaces[0].texture, nullptr);
  ASSERT_TRUE(loaded.surfaces[0].colour.has_value());
  EXPECT_TRUE(loaded.surfaces[0].colour->isApprox(Eigen::Vector4f(0.25f, 0.5f, 0.75f, 1.0f)));
}

TEST_F(MeshLoaderTest, MissingTextureIsARenderErrorNamingTheMeshAndTheTexture) {
  BoxFile box;
  box.texture = "textures/gone.png";
  testing::write_text(dir_ / "orphan.dae", testing::box_collada(box));
  const std::string mesh = (dir_ / "orphan.dae").string();
  const std::string texture = (dir_ / "textures" / "gone.png").string();
  try {
    load_mesh(dir_ / "orphan.dae", Eigen::Vector3d::Ones());
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_EQ(std::string(e.what()), mesh + ": diffuse texture \"textures/gone.png\": " + texture +
                                         ": cannot open the texture image (No such file or "
                                         "directory)");
  }
}

TEST_F(MeshLoaderTest, UndecodableTextureIsARenderErrorNamingTheMeshAndTheTexture) {
  testing::write_text(dir_ / "skin.jpg", "JFIF? no");
  BoxFile box;
  box.texture = "skin.jpg";
  testing::write_box_obj(dir_, "broken.obj", "broken.mtl", box);
  try {
    load_mesh(dir_ / "broken.obj", Eigen::Vector3d::Ones());
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_TRUE(
        std::regex_match(e.what(), std::regex(".*/broken\\.obj: diffuse texture \"skin\\.jpg\": "
                                              ".*/skin\\.jpg: cannot decode the texture "
                                              "image \\(.+\\)")))
        << e.what();
  }
}

}  // namespace
}  // namespace wmr
