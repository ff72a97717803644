#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace wmr {

class XacroNames;

/// A value of a xacro `${...}` expression. Xacro hands these expressions to Python, so
/// published robots rely on Python's types and their printing: an int stays an int
/// (`${2 // 3}` is 0, `${1 / 2}` is 0.5), a float prints as Python's repr (`1.0`,
/// `1.5707963267948966`, `1e-05`), a bool as `True`/`False`. This is the small part of
/// Python that robot descriptions use, not Python.
class XacroValue {
 public:
  using List = std::vector<XacroValue>;
  /// Keys as str() writes them: d['1'] and d[1] are the same entry (YAML keys are text).
  using Dict = std::map<std::string, XacroValue>;
  struct None {};
  struct Function {
    std::string name;  // a built-in: "sin", "load_yaml", ...
  };
  /// A name space: an included file's (xacro:include ns=...) or `math` / `xacro`.
  struct Namespace {
    std::shared_ptr<XacroNames> names;
  };

  XacroValue() = default;
  static XacroValue boolean(bool b) { return XacroValue(b); }
  static XacroValue integer(std::int64_t i) { return XacroValue(i); }
  static XacroValue real(double d) { return XacroValue(d); }
  static XacroValue text(std::string s) { return XacroValue(std::move(s)); }
  static XacroValue list(List l) { return XacroValue(std::make_shared<const List>(std::move(l))); }
  static XacroValue dict(Dict d) { return XacroValue(std::make_shared<const Dict>(std::move(d))); }
  static XacroValue function(std::string name) { return XacroValue(Function{std::move(name)}); }
  static XacroValue name_space(std::shared_ptr<XacroNames> names) {
    return XacroValue(Namespace{std::move(names)});
  }

  bool is_none() const { return std::holds_alternative<None>(value_); }
  bool is_bool() const { return std::holds_alternative<bool>(value_); }
  bool is_int() const { return std::holds_alternative<std::int64_t>(value_); }
  bool is_float() const { return std::holds_alternative<double>(value_); }
  /// An int, a float or a bool (Python's bool is an int).
  bool is_number() const { return is_bool() || is_int() || is_float(); }
  bool is_string() const { return std::holds_alternative<std::string>(value_); }
  bool is_list() const { return std::holds_alternative<std::shared_ptr<const List>>(value_); }
  bool is_dict() const { return std::holds_alternative<std::shared_ptr<const Dict>>(value_); }
  bool is_function() const { return std::holds_alternative<Function>(value_); }
  bool is_namespace() const { return std::holds_alternative<Namespace>(value_); }

  /// REQUIRES: the matching is_...().
  bool as_bool() const { return std::get<bool>(value_); }
  std::int64_t as_int() const { return std::get<std::int64_t>(value_); }
  const std::string& as_string() const { return std::get<std::string>(value_); }
  const List& as_list() const { return *std::get<std::shared_ptr<const List>>(value_); }
  const Dict& as_dict() const { return *std::get<std::shared_ptr<const Dict>>(value_); }
  const std::string& function_name() const { return std::get<Function>(value_).name; }
  XacroNames& names() const { return *std::get<Namespace>(value_).names; }
  /// An int, float or bool as a double. REQUIRES: is_number().
  double as_double() const;

  /// Python's truth: 0, 0.0, False, None, '' and empty containers are false.
  bool truthy() const;
  /// Python's str(): what `${x}` writes into the document.
  std::string str() const;
  /// Python's repr(): strings quoted (how a list prints its items).
  std::string repr() const;
  /// Python's type name, for messages ("int", "str", ...).
  std::string type_name() const;

 private:
  using Storage =
      std::variant<None, bool, std::int64_t, double, std::string, std::shared_ptr<const List>,
                   std::shared_ptr<const Dict>, Function, Namespace>;
  template <typename T>
  explicit XacroValue(T value) : value_(std::move(value)) {}

  Storage value_{None{}};
};

/// What an expression's names mean: the properties in scope (the expander's tables),
/// and the files load_yaml reads. The evaluator adds the built-ins (pi, e, True,
/// False, None, the math functions, `math.` and `xacro.`) behind what these give.
class XacroNames {
 public:
  virtual ~XacroNames() = default;
  /// The value of property `name`, or nothing when there is none. May throw InputError
  /// (a lazily evaluated property that is itself wrong).
  virtual std::optional<XacroValue> lookup(const std::string& name) = 0;
  /// load_yaml(`file`): the YAML document as dicts, lists and scalars. The default has
  /// no files to read.
  virtual XacroValue load_yaml(const std::string& file);
};

/// A wrong expression: its text holds no place; the expander adds "FILE:LINE: ${...}: ".
class XacroExpressionError : public std::runtime_error {
 public:
  explicit XacroExpressionError(const std::string& what) : std::runtime_error(what) {}
};

/// The longest expression evaluated [characters], and the deepest nesting of
/// parentheses, brackets and operators: hostile input must not exhaust the stack.
inline constexpr std::size_t kMaxXacroExpressionLength = 64 * 1024;
inline constexpr int kMaxXacroExpressionDepth = 200;
/// The longest string or list an expression may build ('x' * 10**9 must not take the
/// memory) [characters or items].
inline constexpr std::size_t kMaxXacroValueSize = 1 << 20;

/// Evaluates the body of `${...}` (without `${` and `}`) as Python would: literals
/// (ints, floats, 'single' or "double" quoted strings, [lists]), names, + - * / // % **,
/// unary - + not, comparisons (chained as Python), `in`, `and` / `or` (yielding an
/// operand, short-circuit), `a if c else b` (only the chosen branch is evaluated),
/// calls, subscripts x[k] and attributes d.key (a dict's entry or a name space's
/// name). Throws XacroExpressionError naming what is wrong: "no property 'r'",
/// "division by zero", "syntax error at '*'".
XacroValue evaluate_xacro_expression(const std::string& expression, XacroNames& names);

/// What xacro makes of a property's text before use (its `_eval_literal`): an int
/// ("3", not "1_000"), else a float ("0.5", "1e-3", "inf"), else a bool ("true",
/// "True", "false", "False"), else the text (without one pair of enclosing single
/// quotes).
XacroValue xacro_literal(const std::string& text);

}  // namespace wmr
