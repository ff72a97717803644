#include "sim/robot/xacro_expander.h"

#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <memory>
#include <optional>
#include <unordered_map>

#include "sim/io/input_error.h"
#include "sim/io/text_file.h"
#include "sim/io/utf8.h"
#include "sim/robot/mesh_locator.h"
#include "sim/robot/xacro_expression.h"

namespace wmr {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLAttribute;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;
using tinyxml2::XMLNode;

constexpr std::string_view kXacroPrefix = "xacro:";
constexpr int kMaxYamlDepth = 100;

/// Where a node was written: its file and line.
struct Place {
  const fs::path* file{nullptr};
  int line{0};
  std::string text() const { return file->string() + ":" + std::to_string(line); }
};

/// Content a <xacro:insert_block> writes: an element, or the children of one.
struct Block {
  const XMLElement* element{nullptr};
  bool content_only{false};  // a **param or a block property: the element's children
};

struct MacroParam {
  enum class Kind { kPlain, kBlock, kContent };  // p, *p, **p
  std::string name;
  Kind kind{Kind::kPlain};
  bool forward{false};                  // p:=^ or p:=^|default
  std::optional<std::string> fallback;  // the default's text
};

struct Macro {
  std::string name;
  std::vector<MacroParam> params;
  const XMLElement* definition{nullptr};
  Place defined_at;
};

class Expander;

/// One level of names: the global one, an included file's name space, or one macro
/// call's. Lookups climb to the parent.
class Scope final : public XacroNames {
 public:
  Scope(Expander& expander, Scope* parent) : expander_(expander), parent_(parent) {}

  struct Property {
    std::optional<std::string> text;  // not evaluated yet (lazy)
    XacroValue value;
    Place defined_at;
    bool resolving{false};
  };

  std::optional<XacroValue> lookup(const std::string& name) override;
  XacroValue load_yaml(const std::string& file) override;

  Scope* parent() const { return parent_; }
  Scope& root() { return parent_ ? parent_->root() : *this; }

  /// The scope (this or above) that holds `name`, or null.
  Scope* holder(const std::string& name) {
    for (Scope* s = this; s != nullptr; s = s->parent_) {
      if (s->properties_.count(name) || s->blocks_.count(name)) return s;
    }
    return nullptr;
  }
  void set_lazy(const std::string& name, std::string text, Place at) {
    blocks_.erase(name);
    properties_[name] = Property{std::move(text), {}, at, false};
  }
  void set_value(const std::string& name, XacroValue value, Place at) {
    blocks_.erase(name);
    properties_[name] = Property{std::nullopt, std::move(value), at, false};
  }
  void set_block(const std::string& name, Block block) {
    properties_.erase(name);
    blocks_[name] = block;
  }
  std::optional<Block> block(const std::string& name) const {
    for (const Scope* s = this; s != nullptr; s = s->parent_) {
      if (const auto found = s->blocks_.find(name); found != s->blocks_.end()) return found->second;
      if (s->properties_.count(name)) return std::nullopt;
    }
    return std::nullopt;
  }
  void set_macro(std::shared_ptr<const Macro> macro) { macros_[macro->name] = std::move(macro); }
  std::shared_ptr<const Macro> macro(const std::string& name) const {
    for (const Scope* s = this; s != nullptr; s = s->parent_) {
      if (const auto found = s->macros_.find(name); found != s->macros_.end()) return found->second;
    }
    return nullptr;
  }
  void set_namespace(const std::string& name, Scope* names, Place at);
  Scope* name_space(const std::string& name) const {
    for (const Scope* s = this; s != nullptr; s = s->parent_) {
      if (const auto found = s->namespaces_.find(name); found != s->namespaces_.end()) {
        return found->second;
      }
    }
    return nullptr;
  }

 private:
  Expander& expander_;
  Scope* parent_;
  std::map<std::string, Property> properties_;
  std::map<std::string, Block> blocks_;
  std::map<std::string, std::shared_ptr<const Macro>> macros_;
  std::map<std::string, Scope*> namespaces_;
};

bool blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && blank(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !blank(text[i])) ++i;
    if (i > start) out.push_back(text.substr(start, i - start));
  }
  return out;
}

/// "<name a="1" b="2">" as written, for messages.
std::string tag_of(const XMLElement& e) {
  std::string out = "<";
  out += e.Name();
  for (const XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    out += ' ';
    out += a->Name();
    out += "=\"";
    out += a->Value();
    out += '"';
  }
  out += '>';
  return out;
}

/// A YAML node as xacro's load_yaml gives it (PyYAML's safe loader): maps, lists, and
/// plain scalars typed as YAML 1.1 types them; quoted scalars are text. `!radians x`
/// and `!degrees x` give radians, as xacro's YAML tags do.
XacroValue from_yaml(const YAML::Node& node, int depth, XacroNames& builtins) {
  if (depth > kMaxYamlDepth) {
    throw XacroExpressionError("YAML nested deeper than " + std::to_string(kMaxYamlDepth) +
                               " levels");
  }
  if (node.IsMap()) {
    XacroValue::Dict out;
    for (const auto& entry : node) {
      out[entry.first.IsScalar() ? entry.first.Scalar() : std::string()] =
          from_yaml(entry.second, depth + 1, builtins);
    }
    return XacroValue::dict(std::move(out));
  }
  if (node.IsSequence()) {
    XacroValue::List out;
    for (const auto& item : node) out.push_back(from_yaml(item, depth + 1, builtins));
    return XacroValue::list(std::move(out));
  }
  if (!node.IsScalar()) return XacroValue();  // null
  const std::string& text = node.Scalar();
  if (node.Tag() == "!radians" || node.Tag() == "!degrees") {
    const XacroValue angle = evaluate_xacro_expression(text, builtins);
    if (!angle.is_number()) {
      throw XacroExpressionError(node.Tag() + " " + text + ": not a number");
    }
    const double value = angle.as_double();
    return XacroValue::real(node.Tag() == "!degrees" ? value * 3.14159265358979323846 / 180.0
                                                     : value);
  }
  if (node.Tag() != "?") return XacroValue::text(text);  // quoted: always text
  for (const char* word : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"}) {
    if (text == word) return XacroValue::boolean(true);
  }
  for (const char* word : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"}) {
    if (text == word) return XacroValue::boolean(false);
  }
  if (text.empty() || text == "~" || text == "null" || text == "Null" || text == "NULL") {
    return XacroValue();
  }
  if (text == ".inf" || text == "+.inf" || text == ".Inf" || text == ".INF") {
    return XacroValue::real(HUGE_VAL);
  }
  if (text == "-.inf" || text == "-.Inf" || text == "-.INF") return XacroValue::real(-HUGE_VAL);
  if (text == ".nan" || text == ".NaN" || text == ".NAN") return XacroValue::real(std::nan(""));
  // PyYAML's YAML 1.1 floats need a point ("1e3" is text); its ints are plain digits.
  const XacroValue literal = xacro_literal(text);
  if (literal.is_int()) return literal;
  if (literal.is_float() && text.find('.') != std::string::npos) return literal;
  return XacroValue::text(text);
}

/// The builtins only (for YAML angle tags).
class NoNames final : public XacroNames {
 public:
  std::optional<XacroValue> lookup(const std::string&) override { return std::nullopt; }
};

class Expander {
 public:
  Expander(const std::map<std::string, std::string>& args, MeshLocator& packages)
      : args_(args), packages_(packages) {}

  XacroExpansion expand(const std::string& xml, const fs::path& file) {
    const XMLDocument& document = parse(xml, file, nullptr);
    const XMLElement* root = document.RootElement();
    Scope& global = new_scope(nullptr);
    if (root == nullptr) {
      throw InputError(file.string() + ":1: no root element");
    }
    expand_node(*root, output_, global);

    XacroExpansion out;
    tinyxml2::XMLPrinter printer;
    output_.Print(&printer);
    out.xml.assign(printer.CStr(), static_cast<std::size_t>(printer.CStrSize() - 1));
    out.line_origins = line_origins(out.xml);
    out.files_read = files_read_;
    out.arg_names = arg_names_;
    return out;
  }

  /// Evaluates `text` (`${...}`, `$(...)`, `$$`): the value of a lone `${...}`, or
  /// else the text with each part's str() in its place.
  XacroValue evaluate_text(const std::string& text, const Place& at, Scope& scope) {
    if (text.find('$') == std::string::npos) return XacroValue::text(text);
    const Place* outer = evaluating_at_;
    evaluating_at_ = &at;
    struct Restore {
      const Place*& slot;
      const Place* value;
      ~Restore() { slot = value; }
    } restore{evaluating_at_, outer};

    std::vector<XacroValue> parts;
    std::string literal;
    std::size_t i = 0;
    const auto flush = [&] {
      if (!literal.empty()) parts.push_back(XacroValue::text(std::move(literal)));
      literal.clear();
    };
    while (i < text.size()) {
      const std::size_t dollar = text.find('$', i);
      if (dollar == std::string::npos) {
        literal += text.substr(i);
        break;
      }
      literal += text.substr(i, dollar - i);
      std::size_t run = dollar;
      while (run < text.size() && text[run] == '$') ++run;
      const char next = run < text.size() ? text[run] : '\0';
      if (run - dollar >= 2 && (next == '{' || next == '(')) {
        literal += std::string(run - dollar - 1, '$');  // $${ -> ${ (one $ fewer)
        literal.push_back(next);
        i = run + 1;
        continue;
      }
      if (run - dollar >= 2) {
        literal += text.substr(dollar, run - dollar);
        i = run;
        continue;
      }
      if (next == '{') {
        const std::size_t close = text.find('}', run);
        if (close == std::string::npos) {
          throw error(at, text.substr(dollar) + ": '${' without its '}'");
        }
        flush();
        parts.push_back(expression(text.substr(run + 1, close - run - 1), at, scope));
        i = close + 1;
      } else if (next == '(') {
        const std::size_t close = text.find(')', run);
        if (close == std::string::npos) {
          throw error(at, text.substr(dollar) + ": '$(' without its ')'");
        }
        // As xacro, the body is evaluated first: $(find ${package_name}).
        std::string body = text.substr(run + 1, close - run - 1);
        if (body.find('$') != std::string::npos) body = evaluate_text(body, at, scope).str();
        literal += substitution(body, at);
        i = close + 1;
      } else {
        literal.push_back('$');
        i = dollar + 1;
      }
    }
    flush();
    if (parts.size() == 1) return parts[0];
    std::string joined;
    for (const XacroValue& part : parts) {
      joined += part.str();
      if (joined.size() > kMaxXacroValueSize) {
        throw error(at, "text longer than " + std::to_string(kMaxXacroValueSize) +
                            " characters after expansion");
      }
    }
    return XacroValue::text(std::move(joined));
  }

  /// A property's value when it is first used, evaluated in the scope that holds it.
  XacroValue resolve(Scope& scope, const std::string& name, Scope::Property& property) {
    if (!property.text) return property.value;
    if (property.resolving) {
      throw error(property.defined_at,
                  "property '" + name + "' is defined in terms of itself: " + *property.text);
    }
    property.resolving = true;
    XacroValue value;
    try {
      value = evaluate_text(*property.text, property.defined_at, scope);
    } catch (...) {
      property.resolving = false;
      throw;
    }
    if (value.is_string()) value = xacro_literal(value.as_string());
    property.value = value;
    property.text.reset();
    property.resolving = false;
    return value;
  }

  XacroValue load_yaml(const std::string& file) {
    const Place& at = *evaluating_at_;
    const fs::path path = relative_to(at, file).lexically_normal();
    const std::string text = read_file(path, at, "load_yaml('" + file + "')");
    YAML::Node node;
    try {
      node = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw XacroExpressionError("load_yaml('" + file + "'): " + path.string() + ":" +
                                 std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
    }
    NoNames builtins;
    return from_yaml(node, 0, builtins);
  }

  Scope& new_scope(Scope* parent) {
    scopes_.push_back(std::make_unique<Scope>(*this, parent));
    return *scopes_.back();
  }

 private:
  // ---- Errors and places ----

  InputError error(const Place& at, const std::string& what) const {
    std::string text = at.text() + ": " + what;
    if (!calls_.empty()) {
      text +=
          " (in macro '" + calls_.back().first + "' called at " + calls_.back().second.text() + ")";
    }
    return InputError(text);
  }

  Place place_of(const XMLNode& node) const {
    if (const auto found = origins_.find(&node); found != origins_.end()) return found->second;
    return Place{file_of_.at(node.GetDocument()), node.GetLineNum()};
  }

  // ---- Files ----

  fs::path relative_to(const Place& at, const std::string& file) const {
    const fs::path path(file);
    return path.is_absolute() ? path : at.file->parent_path() / path;
  }

  std::string read_file(const fs::path& path, const Place& at, const std::string& what) {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw error(at, what + ": no such file: " + path.string());
    if (!packages_.may_read(path)) {
      throw error(at, what + ": outside the robot's folder, its package and the package roots: " +
                          path.string());
    }
    if (!fs::is_regular_file(path, ec)) {
      throw error(at, what + ": not a regular file: " + path.string());
    }
    const std::uintmax_t bytes = fs::file_size(path, ec);
    if (!ec && bytes > kMaxXacroFileBytes) {
      throw error(at, what + ": larger than " + std::to_string(kMaxXacroFileBytes >> 20) +
                          " MiB: " + path.string());
    }
    std::string text = read_text_file(path);
    if (const auto bad = first_invalid_utf8(text)) {
      throw InputError(path.string() + ":" + line_and_column(text, *bad) +
                       ": not valid UTF-8 text");
    }
    files_read_.push_back(path);
    return text;
  }

  const XMLDocument& parse(const std::string& xml, const fs::path& file, const Place* at) {
    documents_.push_back(std::make_unique<XMLDocument>());
    XMLDocument& document = *documents_.back();
    files_.push_back(std::make_unique<fs::path>(file));
    file_of_.emplace(&document, files_.back().get());
    if (document.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
      const std::string what = file.string() + ":" + std::to_string(document.ErrorLineNum()) +
                               ": invalid XML: " + document.ErrorName();
      if (at == nullptr) throw InputError(what);
      throw error(*at, "<xacro:include>: " + what);
    }
    return document;
  }

  // ---- The walk ----

  void count_step(const XMLNode& node) {
    if (++steps_ > kMaxXacroSteps) {
      throw error(place_of(node), "more than " + std::to_string(kMaxXacroSteps) +
                                      " xacro steps (a macro or include that never ends?)");
    }
  }

  void count_output(const Place& at, std::size_t bytes, bool element) {
    output_bytes_ += bytes;
    output_elements_ += element ? 1 : 0;
    if (output_elements_ > kMaxXacroOutputElements || output_bytes_ > kMaxXacroOutputBytes) {
      throw error(at, "the expanded URDF passes " + std::to_string(kMaxXacroOutputElements) +
                          " elements or " + std::to_string(kMaxXacroOutputBytes >> 20) + " MiB");
    }
  }

  void expand_children(const XMLNode& parent, XMLNode& out, Scope& scope) {
    for (const XMLNode* child = parent.FirstChild(); child != nullptr;
         child = child->NextSibling()) {
      expand_node(*child, out, scope);
    }
  }

  void expand_node(const XMLNode& node, XMLNode& out, Scope& scope) {
    count_step(node);
    if (const XMLElement* element = node.ToElement()) {
      if (++nesting_ > kMaxNesting) {
        throw error(place_of(node), "elements nested deeper than " + std::to_string(kMaxNesting));
      }
      struct Unnest {
        int& nesting;
        ~Unnest() { --nesting; }
      } unnest{nesting_};
      expand_element(*element, out, scope);
      return;
    }
    if (const tinyxml2::XMLText* text = node.ToText()) {
      const Place at = place_of(node);
      const std::string value = evaluate_text(text->Value(), at, scope).str();
      count_output(at, value.size(), false);
      tinyxml2::XMLText* copy = output_.NewText(value.c_str());
      copy->SetCData(text->CData());
      origins_[copy] = at;
      out.InsertEndChild(copy);
    }
    // Comments, declarations and unknown nodes are not kept.
  }

  /// `e` as an element called `name` in `out`: its attributes but `skipped` substituted,
  /// its children expanded.
  void copy_element(const XMLElement& e, const std::string& name, const Place& at,
                    const char* skipped, XMLNode& out, Scope& scope) {
    XMLElement* copy = output_.NewElement(name.c_str());
    origins_[copy] = at;
    count_output(at, name.size(), true);
    for (const XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
      if (std::strcmp(a->Name(), skipped) == 0) continue;
      set_attribute(*copy, a->Name(), a->Value(), attribute_place(e, *a), scope);
    }
    out.InsertEndChild(copy);
    expand_children(e, *copy, scope);
  }

  void expand_element(const XMLElement& e, XMLNode& out, Scope& scope) {
    const std::string name = e.Name();
    if (!name.starts_with(kXacroPrefix)) {
      copy_element(e, name, place_of(e), "xmlns:xacro", out, scope);
      return;
    }
    const std::string tag = name.substr(kXacroPrefix.size());
    if (tag == "property") return define_property(e, scope);
    if (tag == "macro") return define_macro(e, scope);
    if (tag == "arg") return define_arg(e, scope);
    if (tag == "include") return include(e, out, scope);
    if (tag == "if" || tag == "unless") return condition(e, out, scope, tag == "if");
    if (tag == "insert_block") return insert_block(e, out, scope);
    if (tag == "element") return element(e, out, scope);
    if (tag == "attribute") return attribute(e, out, scope);
    if (tag == "call") {
      const std::string macro = evaluate_text(required(e, "macro"), place_of(e), scope).str();
      return call_macro(e, macro, out, scope, {"macro"});
    }
    for (const char* unsupported : {"eval-comments", "include_block"}) {
      if (tag == unsupported) throw error(place_of(e), "<" + name + ">: not supported");
    }
    return call_macro(e, tag, out, scope, {});
  }

  Place attribute_place(const XMLElement& e, const XMLAttribute& a) const {
    Place at = place_of(e);
    // An attribute of a source file has its own line; an expanded one its element's.
    if (!origins_.count(&e)) at.line = a.GetLineNum();
    return at;
  }

  void set_attribute(XMLElement& out, const char* name, const char* text, const Place& at,
                     Scope& scope) {
    const std::string value = evaluate_text(text, at, scope).str();
    count_output(at, value.size() + std::strlen(name), false);
    out.SetAttribute(name, value.c_str());
  }

  std::string required(const XMLElement& e, const char* attribute) const {
    const char* value = e.Attribute(attribute);
    if (value == nullptr) {
      throw error(place_of(e), tag_of(e) + ": missing " + attribute + "=\"...\"");
    }
    return value;
  }

  void only_attributes(const XMLElement& e, std::initializer_list<const char*> allowed) const {
    for (const XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
      bool known = false;
      for (const char* name : allowed) known = known || std::strcmp(a->Name(), name) == 0;
      if (!known) {
        throw error(place_of(e), tag_of(e) + ": unsupported attribute '" + a->Name() + "'");
      }
    }
  }

  // ---- Properties, args, macros ----

  void define_property(const XMLElement& e, Scope& scope) {
    only_attributes(e, {"name", "value", "default", "scope", "lazy_eval"});
    const Place at = place_of(e);
    const std::string name = required(e, "name");
    check_name(e, name);
    const char* value = e.Attribute("value");
    const char* fallback = e.Attribute("default");
    if (value != nullptr && fallback != nullptr) {
      throw error(at, tag_of(e) + ": both value and default");
    }
    Scope* target = &scope;
    bool eager = false;
    if (const char* where = e.Attribute("scope")) {
      if (std::strcmp(where, "parent") == 0) {
        target = scope.parent() ? scope.parent() : &scope;
      } else if (std::strcmp(where, "global") == 0) {
        target = &scope.root();
      } else {
        throw error(at, tag_of(e) + ": scope must be parent or global (got '" + where + "')");
      }
      eager = target != &scope;  // the value must not depend on a scope that ends
    }
    if (const char* lazy = e.Attribute("lazy_eval")) {
      const XacroValue flag = evaluate_text(lazy, at, scope);
      eager = eager || !boolean(flag, e, "lazy_eval");
    }
    if (value == nullptr && fallback == nullptr) {
      if (e.FirstChildElement() == nullptr && e.FirstChild() != nullptr) {
        throw error(at, tag_of(e) + ": a block property holds elements (got only text)");
      }
      target->set_block(name, Block{&e, true});
      return;
    }
    if (fallback != nullptr && target->holder(name) != nullptr) return;  // already set
    const std::string text = value != nullptr ? value : fallback;
    if (!eager) return target->set_lazy(name, text, at);
    XacroValue evaluated = evaluate_text(text, at, scope);
    if (evaluated.is_string()) evaluated = xacro_literal(evaluated.as_string());
    target->set_value(name, std::move(evaluated), at);
  }

  void check_name(const XMLElement& e, const std::string& name) const {
    const bool valid =
        !name.empty() && (std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_');
    bool rest = true;
    for (const char c : name)
      rest = rest && (std::isalnum(static_cast<unsigned char>(c)) || c == '_');
    if (!valid || !rest) {
      throw error(place_of(e),
                  tag_of(e) + ": '" + name + "' is not a valid name (letters, digits, _)");
    }
  }

  void define_arg(const XMLElement& e, Scope& scope) {
    only_attributes(e, {"name", "default"});
    const std::string name = required(e, "name");
    note_arg(name);
    if (args_.count(name)) return;  // the caller's value wins
    if (const char* fallback = e.Attribute("default")) {
      args_[name] = evaluate_text(fallback, place_of(e), scope).str();
    }
  }

  void note_arg(const std::string& name) {
    if (std::find(arg_names_.begin(), arg_names_.end(), name) == arg_names_.end()) {
      arg_names_.push_back(name);
    }
  }

  void define_macro(const XMLElement& e, Scope& scope) {
    only_attributes(e, {"name", "params"});
    const Place at = place_of(e);
    auto macro = std::make_shared<Macro>();
    macro->name = required(e, "name");
    macro->definition = &e;
    macro->defined_at = at;
    const char* params = e.Attribute("params");
    const std::string spec = params ? params : "";
    std::size_t i = 0;
    while (true) {
      while (i < spec.size() && blank(spec[i])) ++i;
      if (i >= spec.size()) break;
      MacroParam param;
      std::size_t start = i;
      while (i < spec.size() && !blank(spec[i]) && spec[i] != ':' && spec[i] != '=') ++i;
      std::string word = spec.substr(start, i - start);
      if (word.starts_with("**")) {
        param.kind = MacroParam::Kind::kContent;
        word = word.substr(2);
      } else if (word.starts_with("*")) {
        param.kind = MacroParam::Kind::kBlock;
        word = word.substr(1);
      }
      param.name = word;
      const auto bad = [&](const std::string& what) {
        return error(at, tag_of(e) + ": params: " + what);
      };
      if (word.empty()) throw bad("an empty parameter name");
      if (i < spec.size() && (spec[i] == ':' || spec[i] == '=')) {
        if (spec[i] == ':' && (i + 1 >= spec.size() || spec[i + 1] != '=')) {
          throw bad("'" + spec.substr(start, i + 1 - start) + "': expected ':=' after the name");
        }
        i += spec[i] == ':' ? 2u : 1u;
        if (param.kind != MacroParam::Kind::kPlain) {
          throw bad("block parameter '" + word + "' cannot have a default");
        }
        if (spec.compare(i, 2, "^|") == 0) {
          param.forward = true;
          i += 2;
        } else if (spec.compare(i, 1, "^") == 0) {
          param.forward = true;
          i += 1;
        }
        std::string fallback;
        while (i < spec.size() && !blank(spec[i])) {  // quoted parts may hold blanks
          if (spec[i] == '\'' || spec[i] == '"') {
            const std::size_t close = spec.find(spec[i], i + 1);
            if (close == std::string::npos)
              throw bad("unterminated quote in the default of '" + word + "'");
            fallback += spec.substr(i, close + 1 - i);
            i = close + 1;
          } else {
            fallback.push_back(spec[i++]);
          }
        }
        if (!fallback.empty() || !param.forward) param.fallback = fallback;
      }
      for (const MacroParam& other : macro->params) {
        if (other.name == param.name) throw bad("parameter '" + word + "' named twice");
      }
      macro->params.push_back(std::move(param));
    }
    scope.set_macro(std::move(macro));
  }

  void call_macro(const XMLElement& e, const std::string& name, XMLNode& out, Scope& caller,
                  std::initializer_list<const char*> skip) {
    const Place at = place_of(e);
    std::shared_ptr<const Macro> macro;
    if (const auto dot = name.rfind('.'); dot != std::string::npos) {
      Scope* names = &caller;
      std::size_t start = 0;
      while (names != nullptr && start < dot) {
        const std::size_t next = name.find('.', start);
        names = names->name_space(name.substr(start, next - start));
        start = next + 1;
      }
      if (names != nullptr) macro = names->macro(name.substr(dot + 1));
    } else {
      macro = caller.macro(name);
    }
    if (!macro) throw error(at, "<" + std::string(e.Name()) + ">: no macro '" + name + "'");
    if (static_cast<int>(calls_.size()) >= kMaxXacroMacroDepth) {
      throw error(at, "<" + std::string(e.Name()) + ">: macro calls nested deeper than " +
                          std::to_string(kMaxXacroMacroDepth) + " (a macro that calls itself?)");
    }
    // The call's scope ends with it, unless an include gave it a name space (whose
    // value may have been copied out).
    auto owned = std::make_unique<Scope>(*this, &caller);
    Scope& scope = *owned;
    const std::size_t scopes_before = scopes_.size();
    std::vector<const MacroParam*> unset;
    for (const MacroParam& param : macro->params) unset.push_back(&param);
    const auto take = [&](const std::string& param_name) -> const MacroParam* {
      for (auto it = unset.begin(); it != unset.end(); ++it) {
        if ((*it)->name == param_name) {
          const MacroParam* found = *it;
          unset.erase(it);
          return found;
        }
      }
      return nullptr;
    };
    for (const XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
      bool skipped = false;
      for (const char* s : skip) skipped = skipped || std::strcmp(a->Name(), s) == 0;
      if (skipped) continue;
      const MacroParam* param = take(a->Name());
      if (param == nullptr || param->kind != MacroParam::Kind::kPlain) {
        throw error(at, "<" + std::string(e.Name()) + ">: macro '" + name + "' has no parameter '" +
                            a->Name() + "'");
      }
      XacroValue value = evaluate_text(a->Value(), attribute_place(e, *a), caller);
      if (value.is_string()) value = xacro_literal(value.as_string());
      scope.set_value(param->name, std::move(value), at);
    }
    // The blocks are the call's child elements, expanded where the call is written.
    const XMLElement* next_block = nullptr;
    if (e.FirstChildElement() != nullptr) {
      XMLElement* blocks = output_.NewElement("xacro:blocks");
      origins_[blocks] = at;
      expand_children(e, *blocks, caller);
      next_block = blocks->FirstChildElement();
    }
    for (const MacroParam& param : macro->params) {
      if (param.kind == MacroParam::Kind::kPlain) continue;
      take(param.name);
      if (next_block == nullptr) {
        throw error(at, "<" + std::string(e.Name()) + ">: macro '" + name +
                            "' expects a block for '" +
                            (param.kind == MacroParam::Kind::kBlock ? "*" : "**") + param.name +
                            "' (not enough child elements)");
      }
      scope.set_block(param.name, Block{next_block, param.kind == MacroParam::Kind::kContent});
      next_block = next_block->NextSiblingElement();
    }
    if (next_block != nullptr) {
      throw error(at, "<" + std::string(e.Name()) + ">: macro '" + name + "': unused block <" +
                          next_block->Name() + "> (more child elements than block parameters)");
    }
    std::vector<std::string> missing;
    for (const MacroParam* param : unset) {
      if (param->forward) {
        if (std::optional<XacroValue> value = caller.lookup(param->name)) {
          scope.set_value(param->name, *value, at);
          continue;
        }
        if (!param->fallback) {
          throw error(at, "<" + std::string(e.Name()) + ">: macro '" + name + "': parameter '" +
                              param->name + ":=^' has no property '" + param->name +
                              "' to take from the caller and no default");
        }
      }
      if (!param->fallback) {
        missing.push_back(param->name);
        continue;
      }
      // Lazily, in the call's scope: a default may name the other parameters.
      scope.set_lazy(param->name, *param->fallback, macro->defined_at);
    }
    if (!missing.empty()) {
      std::string list;
      for (const std::string& m : missing) list += (list.empty() ? "'" : ", '") + m + "'";
      throw error(at, "<" + std::string(e.Name()) + ">: macro '" + name + "' needs parameter" +
                          (missing.size() > 1 ? "s " : " ") + list);
    }
    calls_.emplace_back(name, at);
    expand_children(*macro->definition, out, scope);
    calls_.pop_back();
    if (scopes_.size() != scopes_before) scopes_.push_back(std::move(owned));
  }

  void insert_block(const XMLElement& e, XMLNode& out, Scope& scope) {
    only_attributes(e, {"name"});
    const std::string name = evaluate_text(required(e, "name"), place_of(e), scope).str();
    const std::optional<Block> block = scope.block(name);
    if (!block) throw error(place_of(e), tag_of(e) + ": no block '" + name + "'");
    if (block->content_only) {
      expand_children(*block->element, out, scope);
    } else {
      expand_node(*block->element, out, scope);
    }
  }

  // ---- Conditions, elements, attributes ----

  bool boolean(const XacroValue& value, const XMLElement& e, const char* attribute) const {
    if (value.is_bool()) return value.as_bool();
    if (value.is_number() && (value.as_double() == 0.0 || value.as_double() == 1.0)) {
      return value.as_double() == 1.0;
    }
    if (value.is_string()) {
      const std::string& t = value.as_string();
      if (t == "true" || t == "True" || t == "1") return true;
      if (t == "false" || t == "False" || t == "0") return false;
    }
    throw error(place_of(e), tag_of(e) + ": " + attribute + " is " + value.repr() +
                                 ", not a boolean (true, false, 1 or 0)");
  }

  void condition(const XMLElement& e, XMLNode& out, Scope& scope, bool when) {
    only_attributes(e, {"value"});
    const XacroValue value = evaluate_text(required(e, "value"), place_of(e), scope);
    if (boolean(value, e, "value") == when) expand_children(e, out, scope);
  }

  void element(const XMLElement& e, XMLNode& out, Scope& scope) {
    const Place at = place_of(e);
    const std::string name = evaluate_text(required(e, "xacro:name"), at, scope).str();
    bool valid = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0]));
    for (const char c : name) {
      valid = valid && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                        c == '.' || c == ':' || (static_cast<unsigned char>(c) & 0x80));
    }
    if (!valid) throw error(at, tag_of(e) + ": '" + name + "' is not an element name");
    if (name.starts_with(kXacroPrefix)) {
      throw error(at, tag_of(e) + ": cannot make a xacro element ('" + name + "')");
    }
    copy_element(e, name, at, "xacro:name", out, scope);
  }

  void attribute(const XMLElement& e, XMLNode& out, Scope& scope) {
    only_attributes(e, {"name", "value"});
    const Place at = place_of(e);
    XMLElement* parent = out.ToElement();
    if (parent == nullptr) {
      throw error(at, tag_of(e) + ": must be inside an element");
    }
    const std::string name = evaluate_text(required(e, "name"), at, scope).str();
    if (name.empty()) throw error(at, tag_of(e) + ": empty attribute name");
    set_attribute(*parent, name.c_str(), required(e, "value").c_str(), at, scope);
  }

  // ---- Includes and substitution args ----

  void include(const XMLElement& e, XMLNode& out, Scope& scope) {
    only_attributes(e, {"filename", "ns"});
    const Place at = place_of(e);
    const std::string file = evaluate_text(required(e, "filename"), at, scope).str();
    if (file.find_first_of("*?[") != std::string::npos) {
      throw error(at, tag_of(e) + ": file name patterns are not supported ('" + file + "')");
    }
    if (include_depth_ >= kMaxXacroIncludeDepth) {
      throw error(at, tag_of(e) + ": includes nested deeper than " +
                          std::to_string(kMaxXacroIncludeDepth) +
                          " (a file that includes itself?)");
    }
    const fs::path path = relative_to(at, file).lexically_normal();
    const std::string text = read_file(path, at, tag_of(e));
    const XMLDocument& document = parse(text, path, &at);
    const XMLElement* root = document.RootElement();
    if (root == nullptr) throw error(at, tag_of(e) + ": " + path.string() + " has no root element");
    Scope* target = &scope;
    if (const char* ns = e.Attribute("ns")) {
      const std::string name = evaluate_text(ns, at, scope).str();
      check_name(e, name);
      target = &new_scope(&scope);
      scope.set_namespace(name, target, at);
    }
    ++include_depth_;
    expand_children(*root, out, *target);
    --include_depth_;
  }

  std::string substitution(const std::string& body, const Place& at) {
    const std::vector<std::string> parts = words(body);
    const auto bad = [&](const std::string& what) { return error(at, "$(" + body + "): " + what); };
    if (parts.empty()) throw bad("empty substitution");
    const std::string& command = parts[0];
    const auto arity = [&](std::size_t n) {
      if (parts.size() != n + 1) {
        throw bad("$(" + command + ") takes " + std::to_string(n) + " argument" +
                  (n == 1 ? "" : "s"));
      }
    };
    if (command == "arg") {
      arity(1);
      note_arg(parts[1]);
      const auto found = args_.find(parts[1]);
      if (found == args_.end()) {
        throw bad("no arg '" + parts[1] + "' (declare <xacro:arg name=\"" + parts[1] +
                  "\" default=\"...\"/> or pass it)");
      }
      return found->second;
    }
    if (command == "find") {
      arity(1);
      const MeshLocator::Result package = packages_.locate_package(parts[1]);
      if (!package.file) throw bad(package.why_not);
      // Absolute, as xacro's is: an include of "$(find p)/..." is relative to the including
      // file otherwise, and a package root given relative to the working folder is not.
      return fs::absolute(*package.file).string();
    }
    if (command == "env") {
      arity(1);
      const char* value = std::getenv(parts[1].c_str());
      if (value == nullptr) throw bad("environment variable '" + parts[1] + "' is not set");
      return value;
    }
    if (command == "optenv") {
      if (parts.size() < 2) throw bad("$(optenv) takes a variable and an optional default");
      if (const char* value = std::getenv(parts[1].c_str())) return value;
      std::string fallback;
      for (std::size_t i = 2; i < parts.size(); ++i) fallback += (i > 2 ? " " : "") + parts[i];
      return fallback;
    }
    if (command == "dirname") {
      arity(0);
      std::error_code ec;
      const fs::path folder = fs::absolute(*at.file, ec).parent_path();
      return folder.lexically_normal().string();
    }
    throw bad("unsupported substitution '" + command + "' (arg, find, env, optenv, dirname)");
  }

  XacroValue expression(const std::string& body, const Place& at, Scope& scope) {
    std::string source = body;
    if (body.find("$(") != std::string::npos) source = evaluate_text(body, at, scope).str();
    try {
      return evaluate_xacro_expression(source, scope);
    } catch (const XacroExpressionError& e) {
      throw error(at, "${" + body + "}: " + e.what());
    }
  }

  // ---- Lines of the output ----

  /// Parses the printed output again and walks it beside the expanded tree: each
  /// element's printed line gets the place the element was written.
  std::vector<std::string> line_origins(const std::string& xml) const {
    XMLDocument printed;
    if (printed.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
      throw std::logic_error("xacro output does not parse: " + std::string(printed.ErrorName()));
    }
    std::vector<std::string> lines;
    std::vector<std::pair<const XMLElement*, const XMLElement*>> pending{
        {output_.RootElement(), printed.RootElement()}};
    while (!pending.empty()) {
      const auto [made, read] = pending.back();
      pending.pop_back();
      if (made == nullptr || read == nullptr) continue;
      const auto line = static_cast<std::size_t>(read->GetLineNum());
      if (lines.size() < line) lines.resize(line);
      if (lines[line - 1].empty()) lines[line - 1] = origins_.at(made).text();
      for (const XMLElement *a = made->FirstChildElement(), *b = read->FirstChildElement();
           a != nullptr && b != nullptr; a = a->NextSiblingElement(), b = b->NextSiblingElement()) {
        pending.emplace_back(a, b);
      }
    }
    lines.resize(std::max<std::size_t>(
        lines.size(), static_cast<std::size_t>(std::count(xml.begin(), xml.end(), '\n'))));
    // A line without an element (a closing tag, more text) belongs to the one above.
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (lines[i].empty()) lines[i] = lines[i - 1];
    }
    return lines;
  }

  static constexpr int kMaxNesting = 2000;

  std::map<std::string, std::string> args_;
  MeshLocator& packages_;
  std::deque<std::unique_ptr<XMLDocument>> documents_;
  std::deque<std::unique_ptr<fs::path>> files_;
  std::unordered_map<const XMLDocument*, const fs::path*> file_of_;
  std::deque<std::unique_ptr<Scope>> scopes_;
  XMLDocument output_;
  std::unordered_map<const XMLNode*, Place> origins_;  // expanded element -> where written
  std::vector<std::pair<std::string, Place>> calls_;   // macro name, call place
  std::vector<fs::path> files_read_;
  std::vector<std::string> arg_names_;  // XacroExpansion::arg_names
  const Place* evaluating_at_{nullptr};
  std::size_t steps_{0};
  std::size_t output_elements_{0};
  std::size_t output_bytes_{0};
  int include_depth_{0};
  int nesting_{0};
};

std::optional<XacroValue> Scope::lookup(const std::string& name) {
  for (Scope* s = this; s != nullptr; s = s->parent_) {
    if (auto found = s->properties_.find(name); found != s->properties_.end()) {
      return expander_.resolve(*s, name, found->second);
    }
    if (s->blocks_.count(name)) {
      throw XacroExpressionError("'" + name + "' is a block (insert it with <xacro:insert_block>)");
    }
  }
  return std::nullopt;
}

XacroValue Scope::load_yaml(const std::string& file) { return expander_.load_yaml(file); }

void Scope::set_namespace(const std::string& name, Scope* names, Place at) {
  namespaces_[name] = names;
  // A non-owning handle: the expander keeps every scope until it ends.
  set_value(name,
            XacroValue::name_space(std::shared_ptr<XacroNames>(std::shared_ptr<void>(), names)),
            at);
}

}  // namespace

bool is_xacro(const std::string& xml, const fs::path& file) {
  return file.extension() == ".xacro" || xml.find("xmlns:xacro") != std::string::npos ||
         xml.find("<xacro:") != std::string::npos;
}

XacroExpansion expand_xacro(const std::string& xml, const fs::path& file,
                            const std::map<std::string, std::string>& args, MeshLocator& packages) {
  return Expander(args, packages).expand(xml, file);
}

}  // namespace wmr
