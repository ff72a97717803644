#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wmr {

class MeshLocator;

/// Published robots ship `.urdf.xacro` files, and Debian has no xacro tool: this
/// expands them in-process, so that a scenario can name the file as published. It does
/// what ROS 2 xacro does with the forms robot descriptions use:
/// - `<xacro:property name value|default [scope=parent|global] [lazy_eval]>` and block
///   properties (the element's content); a property set in a macro body is local to
///   that call; values are evaluated when first used (lazily), as xacro does;
/// - `<xacro:arg name default>`, `$(arg NAME)`, with the caller's `args` first;
/// - `$(find PKG)` (through `packages`, as `package://` meshes are found), `$(env VAR)`,
///   `$(optenv VAR default)`, `$(dirname)`;
/// - `${...}` in attributes and text (evaluate_xacro_expression); `$${` writes `${`;
/// - `<xacro:macro name params>` with `p`, `p:=default`, `p:=^`, `p:=^|default`, `*block`
///   and `**content` params, called as `<xacro:NAME>` or `<xacro:call macro>`; its body is
///   evaluated in a scope whose parent is the caller's (xacro's dynamic scoping);
/// - `<xacro:insert_block name>`, `<xacro:if value>`, `<xacro:unless value>` (the value
///   must be true, false, 1 or 0 after evaluation), `<xacro:element xacro:name>`,
///   `<xacro:attribute name value>`;
/// - `<xacro:include filename [ns]>`, relative to the including file;
/// - `load_yaml(file)` in expressions (relative to the file that calls it).
/// The xacro namespace declaration is dropped; comments are not kept.
///
/// Throws InputError "FILE:LINE: what" for anything wrong or unsupported, at the file
/// and line where it is written (an included file's own), naming the expression or
/// element, e.g. "robot.urdf.xacro:12: ${wheel_radius * 2}: no property 'wheel_radius'";
/// inside a macro the message ends "(in macro 'NAME' called at FILE:LINE)".
/// Every file it reads (included, YAML) must lie where `packages` lets meshes lie
/// (MeshLocator::may_read): a robot file must not make a run read arbitrary files.
/// Bounded so that hostile input ends quickly: kMaxXacroIncludeDepth nested includes,
/// kMaxXacroMacroDepth nested macro calls (a macro calling itself is an error),
/// kMaxXacroSteps nodes processed, kMaxXacroOutputElements elements and
/// kMaxXacroOutputBytes of text and attributes out, kMaxXacroFileBytes per file read.
/// Not thread-safe (`packages` caches what it finds).
struct XacroExpansion {
  std::string xml;  // the URDF
  /// "FILE:LINE" whence each line of `xml` came ([0] is line 1): the element that was
  /// written there in a xacro file (inside a macro, the line in the macro's body).
  std::vector<std::string> line_origins;
  std::vector<std::filesystem::path> files_read;  // included and YAML files, read order
  /// The args the expansion met, declared (<xacro:arg>) or read ($(arg NAME)), in the
  /// order first met: a caller's arg not among them had no effect.
  std::vector<std::string> arg_names;
};

inline constexpr int kMaxXacroIncludeDepth = 32;
inline constexpr int kMaxXacroMacroDepth = 100;
inline constexpr std::size_t kMaxXacroSteps = 2'000'000;
inline constexpr std::size_t kMaxXacroOutputElements = 200'000;
inline constexpr std::size_t kMaxXacroOutputBytes = std::size_t{64} << 20;
inline constexpr std::size_t kMaxXacroFileBytes = std::size_t{16} << 20;

/// Whether `xml` (from `file`) is xacro to expand: the file name ends ".xacro", or the
/// text declares the xacro namespace (xmlns:xacro) or holds a `<xacro:` element.
bool is_xacro(const std::string& xml, const std::filesystem::path& file);

/// Expands `xml`, read from `file` (named in messages; includes and $(dirname) are
/// relative to it), with `args` for its <xacro:arg>s. REQUIRES: `xml` is valid UTF-8.
XacroExpansion expand_xacro(const std::string& xml, const std::filesystem::path& file,
                            const std::map<std::string, std::string>& args, MeshLocator& packages);

}  // namespace wmr
