#pragma once

#include <tinyxml2.h>

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wmr {

/// A <mesh filename="..." scale="..."/> of a link's <visual> or <collision>, as written.
struct MeshElement {
  std::string link;  // the link it belongs to
  int line{0};       // of the <mesh> element
  std::string uri;   // filename as written: package://, file://, absolute or relative
  bool collision{false};
};

/// A link's contact friction from `<gazebo reference="LINK"><mu1>..</mu1><mu2>..</mu2>`.
struct GazeboFriction {
  double mu1{1.0};  // [-], >= 0
  double mu2{1.0};  // [-], >= 0 (mu1 when absent)
  int line{0};      // of the <gazebo> element
};

/// A <visual> or <collision> whose box, cylinder or sphere has a zero size (`<box size="0 0
/// 0">`, a cylinder of zero radius or length, a sphere of zero radius). RViz and Gazebo
/// accept one; it draws and collides nothing, so the model drops it with a warning.
struct DegenerateGeometry {
  std::string link;       // the link it belongs to
  int line{0};            // of the <box>, <cylinder> or <sphere> element
  bool collision{false};  // a <collision> (else a <visual>)
  std::size_t index{0};   // among the link's <collision>s (or <visual>s), in file order
  std::string element;    // as written, e.g. <box size="0 0 0">
};

/// The most links (and the most joints) a URDF may have: a wheeled robot has a few
/// dozen; a bound keeps every walk over the model (and Bullet's) short.
inline constexpr std::size_t kMaxUrdfLinks = 1000;

/// The URDF as XML, read before urdfdom sees it: urdfdom reports neither lines nor the
/// conventions it ignores (xacro leftovers, Gazebo extensions). Every check throws
/// InputError "FILE:LINE: what".
class UrdfDocument {
 public:
  /// Parses `xml` (REQUIRES: valid UTF-8) and checks, in order: XML syntax, a <robot>
  /// root, no leftover xacro (an element in the xacro namespace, or `${...}` / `$(...)`
  /// in an attribute or text: in a plain URDF xacro that was never expanded, in an
  /// expansion an unsupported form), at most kMaxUrdfLinks
  /// links and joints, numbers urdfdom would misread (every origin, axis, mass, inertia,
  /// geometry size, mesh scale, limit and dynamics attribute finite; sizes >= 0, scales
  /// != 0, damping and friction >= 0), joints that form a tree
  /// (each link the child of at most one joint, no self-joint, no cycle), every <visual>
  /// and <collision> a <geometry> whose first element is a box, cylinder, sphere or mesh
  /// with the attributes urdfdom needs (else it drops the part with a console message),
  /// and numeric Gazebo mu1/mu2.
  /// `line_origins`, when `xml` is a xacro expansion (XacroExpansion::line_origins):
  /// "FILE:LINE" for each line of `xml`, what messages name instead of `file`'s lines.
  UrdfDocument(const std::string& xml, const std::filesystem::path& file,
               std::vector<std::string> line_origins = {});

  /// "FILE:LINE: " of <tag name="name"> (a direct child of <robot>), or "FILE: ".
  std::string at(const std::string& tag, const std::string& name) const;
  /// "FILE:LINE: " (for an expansion, where that line came from).
  std::string at_line(int line) const;

  const std::vector<MeshElement>& meshes() const { return meshes_; }
  const std::map<std::string, GazeboFriction>& gazebo_friction() const { return friction_; }
  /// How many <collision>s (`collision`) or <visual>s `link` holds in the file.
  std::size_t parts(const std::string& link, bool collision) const;
  /// Every zero-size box, cylinder or sphere, in file order.
  const std::vector<DegenerateGeometry>& degenerate_geometry() const { return degenerate_; }

 private:
  void check_no_xacro(const tinyxml2::XMLElement& element) const;
  void check_numbers(const tinyxml2::XMLElement& root) const;
  void check_joint_tree() const;
  void check_geometry();
  void read_meshes();
  void read_degenerate_geometry();
  void read_gazebo_friction();

  std::filesystem::path file_;
  std::vector<std::string> line_origins_;  // empty: the lines are file_'s
  tinyxml2::XMLDocument document_;
  std::map<std::string, int> lines_;  // "tag:name" -> line
  std::vector<MeshElement> meshes_;
  std::map<std::string, GazeboFriction> friction_;
  std::vector<DegenerateGeometry> degenerate_;
  std::map<std::pair<std::string, bool>, std::size_t> parts_;  // (link, collision) -> count
};

}  // namespace wmr
