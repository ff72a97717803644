#pragma once
// Test material the render tests write for themselves: a scratch folder, Collada and
// OBJ boxes (optionally textured), texture images, and a box-and-cylinder URDF robot
// at any scale. Include from one source file per test binary (it compiles
// stb_image_write).

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "sim/robot/robot_model.h"

#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

namespace wmr::testing {

/// A fresh folder per test, removed afterwards.
class ScratchFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("wmrsim_") + test->test_suite_name() + "_" + test->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file, std::ios::binary) << text;
}

/// An 8-bit image with `channels` (1 grey, 3 RGB, 4 RGBA) bytes per texel, rows top first.
struct TestImage {
  int width{0};
  int height{0};
  int channels{3};
  std::vector<std::uint8_t> texels;
};

/// A `size` x `size` RGB image in four quadrants: top-left, top-right, bottom-left,
/// bottom-right.
inline TestImage quadrant_image(int size,
                                const std::array<std::array<std::uint8_t, 3>, 4>& colours) {
  TestImage image{size, size, 3, {}};
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const auto& c = colours[static_cast<std::size_t>((y >= size / 2 ? 2 : 0) + (x >= size / 2))];
      image.texels.insert(image.texels.end(), c.begin(), c.end());
    }
  }
  return image;
}

inline void write_png_file(const std::filesystem::path& file, const TestImage& image) {
  std::filesystem::create_directories(file.parent_path());
  ASSERT_NE(stbi_write_png(file.c_str(), image.width, image.height, image.channels,
                           image.texels.data(), image.width * image.channels),
            0);
}

inline void write_jpeg_file(const std::filesystem::path& file, const TestImage& image) {
  std::filesystem::create_directories(file.parent_path());
  ASSERT_NE(stbi_write_jpg(file.c_str(), image.width, image.height, image.channels,
                           image.texels.data(), 95),
            0);
}

/// How a test box is written to a mesh file.
struct BoxFile {
  std::array<double, 3> size{0.1, 0.1, 0.4};    // x, y, z extent in file units
  std::string up_axis{"Z_UP"};                  // Collada <up_axis>
  double unit{1.0};                             // Collada <unit meter>
  std::string texture;                          // diffuse texture path as written; "" = none
  std::array<double, 3> colour{0.8, 0.2, 0.2};  // diffuse colour when untextured
};

namespace detail {

// The box's 6 faces as 4 corners each, counter-clockwise seen from outside, with the
// face normal and texture coordinates (0,0) (1,0) (1,1) (0,1) at the corners. On the
// top face (+z) u runs along +x and v along +y.
struct BoxFace {
  std::array<std::array<double, 3>, 4> corners;
  std::array<double, 3> normal;
};

inline std::vector<BoxFace> box_faces(const std::array<double, 3>& size) {
  const double x = size[0] / 2, y = size[1] / 2, z = size[2] / 2;
  return {
      {{{{x, -y, -z}, {x, y, -z}, {x, y, z}, {x, -y, z}}}, {1, 0, 0}},
      {{{{-x, y, -z}, {-x, -y, -z}, {-x, -y, z}, {-x, y, z}}}, {-1, 0, 0}},
      {{{{x, y, -z}, {-x, y, -z}, {-x, y, z}, {x, y, z}}}, {0, 1, 0}},
      {{{{-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {-x, -y, z}}}, {0, -1, 0}},
      {{{{-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}}}, {0, 0, 1}},
      {{{{-x, y, -z}, {x, y, -z}, {x, -y, -z}, {-x, -y, -z}}}, {0, 0, -1}},
  };
}

constexpr std::array<std::array<double, 2>, 4> kFaceUv{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}};

}  // namespace detail

/// A Collada 1.4.1 file holding `box` as 12 triangles with positions, normals and one
/// UV set, and one material: a diffuse texture or a diffuse colour.
inline std::string box_collada(const BoxFile& box) {
  std::ostringstream positions, normals, uvs, indices;
  int corner = 0;
  for (const detail::BoxFace& face : detail::box_faces(box.size)) {
    for (int k = 0; k < 4; ++k) {
      const auto& p = face.corners[static_cast<std::size_t>(k)];
      positions << p[0] << ' ' << p[1] << ' ' << p[2] << ' ';
      normals << face.normal[0] << ' ' << face.normal[1] << ' ' << face.normal[2] << ' ';
      uvs << detail::kFaceUv[static_cast<std::size_t>(k)][0] << ' '
          << detail::kFaceUv[static_cast<std::size_t>(k)][1] << ' ';
    }
    for (const int k : {0, 1, 2, 0, 2, 3}) indices << corner + k << ' ';
    corner += 4;
  }
  std::ostringstream dae;
  dae << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="test" meter=")"
      << box.unit << R"("/><up_axis>)" << box.up_axis << R"(</up_axis></asset>
)";
  if (!box.texture.empty()) {
    dae << R"(  <library_images><image id="skin"><init_from>)" << box.texture
        << R"(</init_from></image></library_images>
)";
  }
  dae << R"(  <library_effects><effect id="box-effect"><profile_COMMON>
)";
  if (!box.texture.empty()) {
    dae << R"(    <newparam sid="skin-surface"><surface type="2D"><init_from>skin</init_from></surface></newparam>
    <newparam sid="skin-sampler"><sampler2D><source>skin-surface</source></sampler2D></newparam>
    <technique sid="common"><lambert><diffuse><texture texture="skin-sampler" texcoord="UVMap"/></diffuse></lambert></technique>
)";
  } else {
    dae << R"(    <technique sid="common"><lambert><diffuse><color>)" << box.colour[0] << ' '
        << box.colour[1] << ' ' << box.colour[2] << R"( 1</color></diffuse></lambert></technique>
)";
  }
  dae << R"(  </profile_COMMON></effect></library_effects>
  <library_materials><material id="box-material"><instance_effect url="#box-effect"/></material></library_materials>
  <library_geometries><geometry id="box"><mesh>
    <source id="box-positions"><float_array id="box-positions-array" count="72">)"
      << positions.str() << R"(</float_array>
      <technique_common><accessor source="#box-positions-array" count="24" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <source id="box-normals"><float_array id="box-normals-array" count="72">)"
      << normals.str() << R"(</float_array>
      <technique_common><accessor source="#box-normals-array" count="24" stride="3"><param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/></accessor></technique_common></source>
    <source id="box-uvs"><float_array id="box-uvs-array" count="48">)"
      << uvs.str() << R"(</float_array>
      <technique_common><accessor source="#box-uvs-array" count="24" stride="2"><param name="S" type="float"/><param name="T" type="float"/></accessor></technique_common></source>
    <vertices id="box-vertices"><input semantic="POSITION" source="#box-positions"/></vertices>
    <triangles material="box-material" count="12">
      <input semantic="VERTEX" source="#box-vertices" offset="0"/>
      <input semantic="NORMAL" source="#box-normals" offset="0"/>
      <input semantic="TEXCOORD" source="#box-uvs" offset="0" set="0"/>
      <p>)"
      << indices.str() << R"(</p>
    </triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="scene"><node id="box-node" name="box" type="NODE">
    <instance_geometry url="#box"><bind_material><technique_common>
      <instance_material symbol="box-material" target="#box-material"><bind_vertex_input semantic="UVMap" input_semantic="TEXCOORD" input_set="0"/></instance_material>
    </technique_common></bind_material></instance_geometry>
  </node></visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#scene"/></scene>
</COLLADA>
)";
  return dae.str();
}

/// The same box as an OBJ file and, beside it, `material_file` with one material whose
/// map_Kd is `box.texture` (or whose Kd is `box.colour`). Writes both into `dir`.
inline void write_box_obj(const std::filesystem::path& dir, const std::string& obj_file,
                          const std::string& material_file, const BoxFile& box) {
  std::ostringstream obj;
  obj << "mtllib " << material_file << "\n";
  for (const auto& uv : detail::kFaceUv) obj << "vt " << uv[0] << ' ' << uv[1] << "\n";
  int face_index = 0;
  for (const detail::BoxFace& face : detail::box_faces(box.size)) {
    for (const auto& p : face.corners) obj << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << "\n";
    obj << "vn " << face.normal[0] << ' ' << face.normal[1] << ' ' << face.normal[2] << "\n";
    ++face_index;
  }
  obj << "usemtl skin\n";
  for (int f = 0; f < face_index; ++f) {
    obj << "f";
    for (int k = 0; k < 4; ++k) obj << ' ' << 4 * f + k + 1 << '/' << k + 1 << '/' << f + 1;
    obj << "\n";
  }
  write_text(dir / obj_file, obj.str());
  std::ostringstream mtl;
  mtl << "newmtl skin\nKd " << box.colour[0] << ' ' << box.colour[1] << ' ' << box.colour[2]
      << "\n";
  if (!box.texture.empty()) mtl << "map_Kd " << box.texture << "\n";
  write_text(dir / material_file, mtl.str());
}

/// A differential-drive URDF in the paper robot's proportions scaled by `k`: a chassis
/// 0.70 k x 0.44 k x 0.20 k m centred 0.12 k ahead of the axle (the `chassis` geometry
/// element replaces its box when given), wheels of radius 0.085 k at y = +-0.252 k.
/// Its size by view_scale's rule is 0.70 k m.
inline std::string box_robot_urdf(double k, const std::string& chassis = "") {
  std::ostringstream u;
  const auto inertial = [&](double mass) {
    u << "<inertial><mass value=\"" << mass << "\"/><inertia ixx=\"" << mass * k * k * 0.01
      << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << mass * k * k * 0.01 << "\" iyz=\"0\" izz=\""
      << mass * k * k * 0.01 << "\"/></inertial>";
  };
  u << "<robot name=\"box_robot\">\n<link name=\"base_link\">";
  inertial(30 * k * k * k);
  const std::string geometry = chassis.empty() ? "<box size=\"" + std::to_string(0.70 * k) + " " +
                                                     std::to_string(0.44 * k) + " " +
                                                     std::to_string(0.20 * k) + "\"/>"
                                               : chassis;
  u << "<visual><origin xyz=\"" << 0.12 * k << " 0 " << 0.12 * k << "\"/><geometry>" << geometry
    << "</geometry><material name=\"chassis_blue\"><color rgba=\"0.16 0.38 0.74 1\"/>"
    << "</material></visual>\n<collision><origin xyz=\"" << 0.12 * k << " 0 " << 0.12 * k
    << "\"/><geometry><box size=\"" << 0.70 * k << ' ' << 0.44 * k << ' ' << 0.20 * k
    << "\"/></geometry></collision></link>\n";
  for (const char* side : {"left", "right"}) {
    const double y = std::string(side) == "left" ? 0.252 * k : -0.252 * k;
    const std::string cylinder =
        "<origin xyz=\"0 0 0\" rpy=\"1.5707963267948966 0 0\"/>"
        "<geometry><cylinder radius=\"" +
        std::to_string(0.085 * k) + "\" length=\"" + std::to_string(0.04 * k) + "\"/></geometry>";
    u << "<link name=\"" << side << "_wheel\">";
    inertial(2 * k * k * k);
    u << "<visual>" << cylinder
      << "<material name=\"tyre_black\"><color rgba=\"0.12 0.12 0.12 1\"/></material></visual>"
      << "<collision>" << cylinder << "</collision></link>\n"
      << "<joint name=\"" << side
      << "_wheel_joint\" type=\"continuous\"><parent link=\"base_link\"/>"
      << "<child link=\"" << side << "_wheel\"/><origin xyz=\"0 " << y << " 0\"/>"
      << "<axis xyz=\"0 1 0\"/></joint>\n";
  }
  u << "</robot>\n";
  return u.str();
}

/// Writes `urdf` as `dir`/robot.urdf and loads it (meshes relative to `dir`).
inline RobotModel load_test_robot(const std::filesystem::path& dir, const std::string& urdf) {
  write_text(dir / "robot.urdf", urdf);
  return load_robot_model(dir / "robot.urdf", RobotLoadOptions{});
}

}  // namespace wmr::testing
