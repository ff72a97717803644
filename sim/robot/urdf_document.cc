#include "sim/robot/urdf_document.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

#include "sim/io/input_error.h"
#include "sim/io/number_text.h"

namespace wmr {
namespace {

// A plain URDF is expanded only when it says it is xacro (is_xacro in xacro_expander.h).
constexpr const char* kPlainHint =
    ": xacro in a plain URDF; name the file .xacro or declare "
    "xmlns:xacro=\"http://www.ros.org/wiki/xacro\" on <robot> to have it expanded";
constexpr const char* kExpandedHint =
    ": left in the URDF after xacro expansion (an unsupported xacro form, or '$${' written "
    "for a literal '${')";

/// `${` or `$(` in text: a xacro property or substitution arg that was never expanded.
bool has_xacro_expression(const char* text) {
  return text != nullptr &&
         (std::strstr(text, "${") != nullptr || std::strstr(text, "$(") != nullptr);
}

/// The link named by the single <tag link="..."/> child of a <joint>.
std::string joint_link(const std::string& where, const tinyxml2::XMLElement& joint,
                       const char* tag) {
  const tinyxml2::XMLElement* element = joint.FirstChildElement(tag);
  if (element == nullptr || element->Attribute("link") == nullptr) {
    throw InputError(where + tag + ": missing <" + tag + " link=\"...\"/>");
  }
  if (element->NextSiblingElement(tag) != nullptr) {
    throw InputError(where + tag + ": more than one <" + tag + ">");
  }
  return element->Attribute("link");
}

/// What a numeric attribute must hold: `count` numbers, finite, and with `non_negative`
/// each >= 0 (a size, a damping) or with `non_zero` each != 0 (a scale).
struct NumberRule {
  const char* element;
  const char* attribute;
  int count;
  bool non_negative;
  bool non_zero;
};

/// The attributes urdfdom needs on each URDF geometry: without one it drops the whole
/// <visual> or <collision> with only a console message.
struct GeometryRule {
  const char* shape;
  std::vector<const char*> attributes;
  const char* needs;  // the attributes, in words
};

const std::vector<GeometryRule>& geometry_rules() {
  static const std::vector<GeometryRule> rules = {
      {"box", {"size"}, "a size"},
      {"cylinder", {"radius", "length"}, "both radius and length"},
      {"sphere", {"radius"}, "a radius"},
      {"mesh", {"filename"}, "a filename"}};
  return rules;
}

/// `<shape a="1" b="2">`, the element as written (its attributes in file order).
std::string as_written(const tinyxml2::XMLElement& element) {
  std::string text = std::string("<") + element.Name();
  for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
    text += std::string(" ") + a->Name() + "=\"" + a->Value() + "\"";
  }
  return text + ">";
}

// The numbers urdfdom reads (it takes "abc" as 0 and "nan" as NaN without a word).
constexpr NumberRule kNumberRules[] = {
    {"origin", "xyz", 3, false, false},       {"origin", "rpy", 3, false, false},
    {"axis", "xyz", 3, false, false},         {"mass", "value", 1, false, false},
    {"inertia", "ixx", 1, false, false},      {"inertia", "ixy", 1, false, false},
    {"inertia", "ixz", 1, false, false},      {"inertia", "iyy", 1, false, false},
    {"inertia", "iyz", 1, false, false},      {"inertia", "izz", 1, false, false},
    {"box", "size", 3, true, false},          {"cylinder", "radius", 1, true, false},
    {"cylinder", "length", 1, true, false},   {"sphere", "radius", 1, true, false},
    {"mesh", "scale", 3, false, true},        {"limit", "lower", 1, false, false},
    {"limit", "upper", 1, false, false},      {"limit", "effort", 1, false, false},
    {"limit", "velocity", 1, false, false},   {"dynamics", "damping", 1, true, false},
    {"dynamics", "friction", 1, true, false},
};

/// The numbers of `text` separated by blanks, or nothing when one is not a number.
std::optional<std::vector<double>> numbers_of(const char* text) {
  std::vector<double> values;
  const char* at = text;
  while (true) {
    while (*at != '\0' && std::isspace(static_cast<unsigned char>(*at))) ++at;
    if (*at == '\0') return values;
    char* end = nullptr;
    const double value = c_strtod(at, &end);
    if (end == at || (*end != '\0' && !std::isspace(static_cast<unsigned char>(*end)))) {
      return std::nullopt;
    }
    values.push_back(value);
    at = end;
  }
}

}  // namespace

UrdfDocument::UrdfDocument(const std::string& xml, const std::filesystem::path& file,
                           std::vector<std::string> line_origins)
    : file_(file), line_origins_(std::move(line_origins)) {
  if (document_.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    throw InputError(file.string() + ":" + std::to_string(document_.ErrorLineNum()) +
                     ": invalid XML: " + document_.ErrorName());
  }
  const tinyxml2::XMLElement* root = document_.RootElement();
  if (root == nullptr || std::string(root->Name()) != "robot") {
    throw InputError(
        at_line(root ? root->GetLineNum() : 1) + "expected a <robot> root element (got " +
        (root ? "<" + std::string(root->Name()) + ">" : std::string("no element")) + ")");
  }
  check_no_xacro(*root);
  std::size_t links = 0, joints = 0;
  for (const auto* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    links += std::strcmp(e->Name(), "link") == 0 ? 1u : 0u;
    joints += std::strcmp(e->Name(), "joint") == 0 ? 1u : 0u;
  }
  if (links > kMaxUrdfLinks || joints > kMaxUrdfLinks) {
    throw InputError(at_line(root->GetLineNum()) + "<robot>: " + std::to_string(links) +
                     " links and " + std::to_string(joints) + " joints, more than " +
                     std::to_string(kMaxUrdfLinks) + " (a wheeled robot has a few dozen)");
  }
  for (const auto* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (name != nullptr) lines_.emplace(std::string(e->Name()) + ":" + name, e->GetLineNum());
  }
  check_numbers(*root);
  check_joint_tree();
  check_geometry();
  read_meshes();
  read_degenerate_geometry();
  read_gazebo_friction();
}

std::string UrdfDocument::at(const std::string& tag, const std::string& name) const {
  const auto found = lines_.find(tag + ":" + name);
  if (found == lines_.end()) return file_.string() + ": ";
  return at_line(found->second);
}

std::string UrdfDocument::at_line(int line) const {
  if (line >= 1 && static_cast<std::size_t>(line) <= line_origins_.size()) {
    return line_origins_[static_cast<std::size_t>(line) - 1] + ": ";
  }
  return file_.string() + ":" + std::to_string(line) + ": ";
}

void UrdfDocument::check_no_xacro(const tinyxml2::XMLElement& element) const {
  const char* const hint = line_origins_.empty() ? kPlainHint : kExpandedHint;
  // Iterative depth-first walk: a deeply nested (hostile) file must not exhaust the stack.
  std::vector<const tinyxml2::XMLElement*> pending{&element};
  while (!pending.empty()) {
    const tinyxml2::XMLElement* e = pending.back();
    pending.pop_back();
    const std::string name = e->Name();
    if (name.starts_with("xacro:")) {
      throw InputError(at_line(e->GetLineNum()) + "<" + name + ">" + hint);
    }
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      if (has_xacro_expression(a->Value())) {
        throw InputError(at_line(e->GetLineNum()) + "<" + name + " " + a->Name() + "=\"" +
                         a->Value() + "\">" + hint);
      }
    }
    if (has_xacro_expression(e->GetText())) {
      throw InputError(at_line(e->GetLineNum()) + "<" + name + ">" + e->GetText() + hint);
    }
    for (const auto* child = e->LastChildElement(); child != nullptr;
         child = child->PreviousSiblingElement()) {
      pending.push_back(child);
    }
  }
}

void UrdfDocument::check_numbers(const tinyxml2::XMLElement& root) const {
  std::vector<const tinyxml2::XMLElement*> pending{&root};
  while (!pending.empty()) {
    const tinyxml2::XMLElement* e = pending.back();
    pending.pop_back();
    for (const NumberRule& rule : kNumberRules) {
      if (std::strcmp(e->Name(), rule.element) != 0) continue;
      const char* text = e->Attribute(rule.attribute);
      if (text == nullptr) continue;
      const std::optional<std::vector<double>> values = numbers_of(text);
      const auto bad = [&](const std::string& what) {
        return InputError(at_line(e->GetLineNum()) + "<" + rule.element + " " + rule.attribute +
                          ">: " + what + " (got '" + text + "')");
      };
      const std::string expected =
          rule.count == 1 ? std::string("a number") : std::to_string(rule.count) + " numbers";
      if (!values || static_cast<int>(values->size()) != rule.count) {
        throw bad("expected " + expected);
      }
      for (const double v : *values) {
        if (!std::isfinite(v)) throw bad("expected finite numbers");
        if (rule.non_negative && !(v >= 0.0)) throw bad("must be >= 0");
        if (rule.non_zero && v == 0.0) throw bad("must not be 0");
      }
    }
    for (const auto* child = e->FirstChildElement(); child != nullptr;
         child = child->NextSiblingElement()) {
      pending.push_back(child);
    }
  }
}

/// The joints must form a tree: each link the child of at most one joint, no joint
/// joining a link to itself, no cycle. Checked before urdfdom sees the model, whose
/// links would otherwise keep each other alive (and whose parents could be walked
/// forever).
void UrdfDocument::check_joint_tree() const {
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  const tinyxml2::XMLElement* robot = document_.RootElement();
  for (const auto* joint = robot->FirstChildElement("joint"); joint != nullptr;
       joint = joint->NextSiblingElement("joint")) {
    const std::string where = at_line(joint->GetLineNum()) + "joint '" +
                              (joint->Attribute("name") ? joint->Attribute("name") : "") + "': ";
    const std::string parent = joint_link(where, *joint, "parent");
    const std::string child = joint_link(where, *joint, "child");
    if (parent == child) throw InputError(where + "joins link '" + child + "' to itself");
    if (!parent_of.emplace(child, parent).second) {
      throw InputError(where + "link '" + child + "' already has a parent joint");
    }
  }
  // Each link is walked towards the root once: a walk stops at a link already known to
  // reach the root, and meeting a link of the current walk is a cycle. Linear in links.
  enum class Mark { kOnWalk, kReachesRoot };
  std::map<std::string, Mark> marks;
  for (const auto& [child, first_parent] : parent_of) {
    std::vector<const std::string*> walk;
    const std::string* link = &child;
    while (true) {
      const auto mark = marks.find(*link);
      if (mark != marks.end()) {
        if (mark->second == Mark::kOnWalk) {
          throw InputError(file_.string() + ": joints form a cycle through link '" + *link + "'");
        }
        break;
      }
      marks.emplace(*link, Mark::kOnWalk);
      walk.push_back(link);
      const auto parent = parent_of.find(*link);
      if (parent == parent_of.end()) break;
      link = &parent->second;
    }
    for (const std::string* done : walk) marks[*done] = Mark::kReachesRoot;
  }
}

void UrdfDocument::check_geometry() {
  const tinyxml2::XMLElement* robot = document_.RootElement();
  for (const auto* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const std::string link_name = link->Attribute("name") ? link->Attribute("name") : "";
    for (const char* kind : {"visual", "collision"}) {
      std::size_t count = 0;
      for (const auto* part = link->FirstChildElement(kind); part != nullptr;
           part = part->NextSiblingElement(kind), ++count) {
        const auto refusal = [&](const tinyxml2::XMLElement& at, const std::string& what) {
          return InputError(at_line(at.GetLineNum()) + "link '" + link_name + "': <" + kind +
                            ">: " + what);
        };
        const auto* geometry = part->FirstChildElement("geometry");
        if (geometry == nullptr)
          throw refusal(*part, "no <geometry> (box, cylinder, sphere or mesh)");
        // urdfdom reads the first element in <geometry> only.
        const auto* shape = geometry->FirstChildElement();
        if (shape == nullptr)
          throw refusal(*geometry, "empty <geometry> (expected box, cylinder, sphere or mesh)");
        const auto rule = std::find_if(
            geometry_rules().begin(), geometry_rules().end(),
            [&](const GeometryRule& r) { return std::strcmp(r.shape, shape->Name()) == 0; });
        if (rule == geometry_rules().end()) {
          throw refusal(*shape,
                        as_written(*shape) +
                            ": not a URDF geometry (expected box, cylinder, sphere or mesh)");
        }
        for (const char* attribute : rule->attributes) {
          const char* value = shape->Attribute(attribute);
          if (value != nullptr && *value != '\0') continue;
          throw refusal(*shape, as_written(*shape) + ": missing " + attribute + " (a " +
                                    rule->shape + " needs " + rule->needs + ")");
        }
      }
      parts_[{link_name, std::strcmp(kind, "collision") == 0}] = count;
    }
  }
}

std::size_t UrdfDocument::parts(const std::string& link, bool collision) const {
  const auto found = parts_.find({link, collision});
  return found == parts_.end() ? 0 : found->second;
}

void UrdfDocument::read_meshes() {
  const tinyxml2::XMLElement* robot = document_.RootElement();
  for (const auto* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* link_name = link->Attribute("name");
    for (const char* kind : {"visual", "collision"}) {
      for (const auto* part = link->FirstChildElement(kind); part != nullptr;
           part = part->NextSiblingElement(kind)) {
        const auto* geometry = part->FirstChildElement("geometry");
        const auto* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
        if (mesh == nullptr) continue;
        meshes_.push_back({link_name ? link_name : "", mesh->GetLineNum(),
                           mesh->Attribute("filename"), std::strcmp(kind, "collision") == 0});
      }
    }
  }
}

void UrdfDocument::read_degenerate_geometry() {
  // The sizes were checked finite and >= 0 (check_numbers); a zero one has no volume.
  const auto zero_size = [](const tinyxml2::XMLElement& shape) {
    for (const char* attribute : {"size", "radius", "length"}) {
      const char* text = shape.Attribute(attribute);
      const std::optional<std::vector<double>> values =
          text ? numbers_of(text) : std::optional<std::vector<double>>();
      if (!values) continue;
      for (const double v : *values) {
        if (v == 0.0) return true;
      }
    }
    return false;
  };
  const tinyxml2::XMLElement* robot = document_.RootElement();
  for (const auto* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const char* link_name = link->Attribute("name");
    for (const char* kind : {"visual", "collision"}) {
      std::size_t index = 0;
      for (const auto* part = link->FirstChildElement(kind); part != nullptr;
           part = part->NextSiblingElement(kind), ++index) {
        const auto* geometry = part->FirstChildElement("geometry");
        const auto* shape = geometry ? geometry->FirstChildElement() : nullptr;
        if (shape == nullptr) continue;
        const std::string type = shape->Name();
        if (type != "box" && type != "cylinder" && type != "sphere") continue;
        if (!zero_size(*shape)) continue;
        degenerate_.push_back({link_name ? link_name : "", shape->GetLineNum(),
                               std::strcmp(kind, "collision") == 0, index, as_written(*shape)});
      }
    }
  }
}

void UrdfDocument::read_gazebo_friction() {
  const tinyxml2::XMLElement* robot = document_.RootElement();
  for (const auto* gazebo = robot->FirstChildElement("gazebo"); gazebo != nullptr;
       gazebo = gazebo->NextSiblingElement("gazebo")) {
    const char* reference = gazebo->Attribute("reference");
    if (reference == nullptr) continue;  // a plugin block for the whole robot
    // Gazebo classic writes <mu1> directly under <gazebo>; an SDF-style block nests it
    // as <collision><surface><friction><ode><mu> (and <mu2>).
    const auto sdf_ode = [&]() -> const tinyxml2::XMLElement* {
      const tinyxml2::XMLElement* e = gazebo->FirstChildElement("collision");
      for (const char* tag : {"surface", "friction", "ode"}) {
        if (e != nullptr) e = e->FirstChildElement(tag);
      }
      return e;
    }();
    const auto coefficient = [&](const char* tag) -> std::optional<double> {
      const tinyxml2::XMLElement* e = gazebo->FirstChildElement(tag);
      if (e == nullptr && sdf_ode != nullptr) {
        e = sdf_ode->FirstChildElement(std::string(tag) == "mu1" ? "mu" : tag);
      }
      if (e == nullptr) return std::nullopt;
      // Older files write <mu1 value="..."/>.
      const char* text = e->GetText() ? e->GetText() : e->Attribute("value");
      char* end = nullptr;
      const double value = text ? c_strtod(text, &end) : std::nan("");
      while (end != nullptr && std::isspace(static_cast<unsigned char>(*end))) ++end;
      if (text == nullptr || end == text || *end != '\0' || !std::isfinite(value) || value < 0.0) {
        throw InputError(at_line(e->GetLineNum()) + "<gazebo reference=\"" + reference + "\">: <" +
                         tag + ">: must be a number >= 0 (got '" + (text ? text : "") + "')");
      }
      return value;
    };
    const std::optional<double> mu1 = coefficient("mu1");
    const std::optional<double> mu2 = coefficient("mu2");
    if (!mu1 && !mu2) continue;
    GazeboFriction friction;
    friction.mu1 = mu1 ? *mu1 : *mu2;
    friction.mu2 = mu2 ? *mu2 : *mu1;
    friction.line = gazebo->GetLineNum();
    friction_[reference] = friction;
  }
}

}  // namespace wmr
