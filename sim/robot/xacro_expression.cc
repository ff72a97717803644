#include "sim/robot/xacro_expression.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include "sim/io/number_text.h"

namespace wmr {
namespace {

using List = XacroValue::List;
using Dict = XacroValue::Dict;

[[noreturn]] void fail(const std::string& what) { throw XacroExpressionError(what); }

/// Python's repr of a float: the shortest digits that read back the same, written
/// fixed between 1e-4 and 1e16 (with ".0" when whole) and with an exponent outside.
std::string float_repr(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value < 0 ? "-inf" : "inf";
  if (value == 0.0) return std::signbit(value) ? "-0.0" : "0.0";
  char buffer[64];
  const auto [end, ec] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific);
  const std::string scientific(buffer, end);  // "-1.2345e-05"
  const auto e = scientific.find('e');
  const bool negative = scientific[0] == '-';
  std::string digits;
  for (std::size_t i = negative ? 1 : 0; i < e; ++i) {
    if (scientific[i] != '.') digits.push_back(scientific[i]);
  }
  const int exponent = std::atoi(scientific.c_str() + e + 1);
  std::string out = negative ? "-" : "";
  if (exponent < -4 || exponent >= 16) {
    out += digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    const int magnitude = std::abs(exponent);
    out += std::string("e") + (exponent < 0 ? "-" : "+") + (magnitude < 10 ? "0" : "") +
           std::to_string(magnitude);
  } else if (exponent < 0) {
    out += "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  } else {
    const auto whole = static_cast<std::size_t>(exponent + 1);
    if (digits.size() <= whole) {
      out += digits + std::string(whole - digits.size(), '0') + ".0";
    } else {
      out += digits.substr(0, whole) + "." + digits.substr(whole);
    }
  }
  return out;
}

std::string quote(const std::string& text) {
  const char q =
      text.find('\'') != std::string::npos && text.find('"') == std::string::npos ? '"' : '\'';
  std::string out(1, q);
  for (const char c : text) {
    if (c == q || c == '\\') out.push_back('\\');
    out.push_back(c);
  }
  out.push_back(q);
  return out;
}

std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

/// Python's int(text): optional sign and decimal digits, blanks around.
std::optional<std::int64_t> parse_int(const std::string& text) {
  const std::string t = trimmed(text);
  const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), value);
  if (t.empty() || ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
  return value;
}

/// Python's float(text): a decimal or exponent number, "inf", "nan", blanks around.
std::optional<double> parse_float(const std::string& text) {
  std::string t = trimmed(text);
  if (t.empty()) return std::nullopt;
  std::string lower = t;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool sign = lower[0] == '-' || lower[0] == '+';
  const std::string magnitude = lower.substr(sign ? 1 : 0);
  const double signum = lower[0] == '-' ? -1.0 : 1.0;
  if (magnitude == "inf" || magnitude == "infinity") return signum * HUGE_VAL;
  if (magnitude == "nan") return std::nan("");
  // Digits, one point, an optional exponent: nothing strtod would also take (hex, "0x").
  bool digit = false, point = false;
  std::size_t i = 0;
  for (; i < magnitude.size(); ++i) {
    const char c = magnitude[i];
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else if (c == '.' && !point) {
      point = true;
    } else {
      break;
    }
  }
  if (!digit) return std::nullopt;
  if (i < magnitude.size()) {
    if (magnitude[i] != 'e') return std::nullopt;
    ++i;
    if (i < magnitude.size() && (magnitude[i] == '+' || magnitude[i] == '-')) ++i;
    if (i == magnitude.size()) return std::nullopt;
    for (; i < magnitude.size(); ++i) {
      if (!std::isdigit(static_cast<unsigned char>(magnitude[i]))) return std::nullopt;
    }
  }
  return c_strtod(t.c_str(), nullptr);
}

/// The built-in names behind `math.` and `xacro.` (and behind every bare name).
class BuiltinNames final : public XacroNames {
 public:
  std::optional<XacroValue> lookup(const std::string& name) override {
    static const char* const kFunctions[] = {
        "sin", "cos",   "tan",  "asin",  "acos",  "atan", "atan2",   "sqrt",    "exp",
        "log", "pow",   "fabs", "abs",   "floor", "ceil", "radians", "degrees", "min",
        "max", "round", "int",  "float", "str",   "len",  "bool",    "hypot",   "load_yaml"};
    if (name == "pi") return XacroValue::real(std::numbers::pi);
    if (name == "e") return XacroValue::real(std::numbers::e);
    if (name == "inf") return XacroValue::real(HUGE_VAL);
    for (const char* function : kFunctions) {
      if (name == function) return XacroValue::function(name);
    }
    return std::nullopt;
  }
};

std::shared_ptr<XacroNames> builtins() {
  static const std::shared_ptr<XacroNames> names = std::make_shared<BuiltinNames>();
  return names;
}

// ---- Lexer ----

struct Token {
  enum class Kind { kNumber, kString, kName, kOperator, kEnd };
  Kind kind{Kind::kEnd};
  std::string text;  // the operator or name; a string's contents
  XacroValue number;
};

std::vector<Token> tokenize(const std::string& source) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  const auto at = [&](std::size_t k) { return k < source.size() ? source[k] : '\0'; };
  while (i < source.size()) {
    const char c = source[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    Token token;
    if (std::isdigit(static_cast<unsigned char>(c)) ||
        (c == '.' && std::isdigit(static_cast<unsigned char>(at(i + 1))))) {
      std::size_t end = i;
      bool real = false;
      while (std::isdigit(static_cast<unsigned char>(at(end))) || at(end) == '.') {
        real = real || at(end) == '.';
        ++end;
      }
      if (at(end) == 'e' || at(end) == 'E') {
        std::size_t exp = end + 1;
        if (at(exp) == '+' || at(exp) == '-') ++exp;
        if (std::isdigit(static_cast<unsigned char>(at(exp)))) {
          real = true;
          end = exp;
          while (std::isdigit(static_cast<unsigned char>(at(end)))) ++end;
        }
      }
      const std::string text = source.substr(i, end - i);
      token.kind = Token::Kind::kNumber;
      token.text = text;
      if (real) {
        const std::optional<double> value = parse_float(text);
        if (!value) fail("invalid number '" + text + "'");
        token.number = XacroValue::real(*value);
      } else {
        const std::optional<std::int64_t> value = parse_int(text);
        // A whole number past 2^63 is still a number to Python: keep it as a float.
        token.number =
            value ? XacroValue::integer(*value) : XacroValue::real(c_strtod(text.c_str(), nullptr));
      }
      i = end;
    } else if (c == '\'' || c == '"') {
      std::size_t end = i + 1;
      std::string text;
      while (end < source.size() && source[end] != c) {
        if (source[end] == '\\' && end + 1 < source.size()) {
          const char escaped = source[++end];
          text.push_back(escaped == 'n' ? '\n' : escaped == 't' ? '\t' : escaped);
        } else {
          text.push_back(source[end]);
        }
        ++end;
      }
      if (end >= source.size()) fail("unterminated string " + source.substr(i));
      token.kind = Token::Kind::kString;
      token.text = std::move(text);
      i = end + 1;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t end = i;
      while (std::isalnum(static_cast<unsigned char>(at(end))) || at(end) == '_') ++end;
      token.kind = Token::Kind::kName;
      token.text = source.substr(i, end - i);
      i = end;
    } else {
      static const char* const kOperators[] = {"**", "//", "==", "!=", "<=", ">=", "+", "-",
                                               "*",  "/",  "%",  "<",  ">",  "(",  ")", "[",
                                               "]",  ",",  ".",  ":",  "{",  "}"};
      for (const char* op : kOperators) {
        if (source.compare(i, std::char_traits<char>::length(op), op) == 0) {
          token.text = op;
          break;
        }
      }
      if (token.text.empty()) fail("unexpected character '" + std::string(1, c) + "'");
      token.kind = Token::Kind::kOperator;
      i += token.text.size();
    }
    tokens.push_back(std::move(token));
  }
  tokens.push_back(Token{});
  return tokens;
}

// ---- Syntax tree ----

struct Node {
  enum class Kind {
    kLiteral,
    kName,
    kList,
    kDict,
    kNegate,
    kPlus,
    kNot,
    kBinary,
    kCompare,
    kAnd,
    kOr,
    kConditional,  // children: value, condition, alternative
    kCall,         // children: callee, arguments
    kSubscript,
    kAttribute
  };
  Kind kind;
  XacroValue literal;
  std::string text;              // a name, attribute or binary operator
  std::vector<std::string> ops;  // a comparison chain's operators
  std::vector<std::unique_ptr<Node>> children;
};
using NodePtr = std::unique_ptr<Node>;

NodePtr make(Node::Kind kind, std::vector<NodePtr> children = {}, std::string text = "") {
  auto node = std::make_unique<Node>();
  node->kind = kind;
  node->children = std::move(children);
  node->text = std::move(text);
  return node;
}

std::vector<NodePtr> pair(NodePtr a, NodePtr b) {
  std::vector<NodePtr> out;
  out.push_back(std::move(a));
  out.push_back(std::move(b));
  return out;
}

/// Recursive descent over Python's grammar, from `test` down to `atom`.
class Parser {
 public:
  explicit Parser(std::vector<Token> tokens) : tokens_(std::move(tokens)) {}

  NodePtr parse() {
    NodePtr node = test();
    if (peek().kind != Token::Kind::kEnd) unexpected();
    return node;
  }

 private:
  const Token& peek() const { return tokens_[position_]; }
  bool is_operator(const char* op) const {
    return peek().kind == Token::Kind::kOperator && peek().text == op;
  }
  bool is_keyword(const char* word) const {
    return peek().kind == Token::Kind::kName && peek().text == word;
  }
  bool accept_operator(const char* op) {
    if (!is_operator(op)) return false;
    ++position_;
    return true;
  }
  bool accept_keyword(const char* word) {
    if (!is_keyword(word)) return false;
    ++position_;
    return true;
  }
  void expect(const char* op) {
    if (!accept_operator(op)) {
      if (peek().kind == Token::Kind::kEnd) fail(std::string("expected '") + op + "' at the end");
      fail(std::string("expected '") + op + "' before '" + peek().text + "'");
    }
  }
  [[noreturn]] void unexpected() const {
    if (peek().kind == Token::Kind::kEnd) fail("syntax error: unexpected end");
    fail("syntax error at '" +
         (peek().kind == Token::Kind::kString ? quote(peek().text) : peek().text) + "'");
  }

  /// Counts the nesting of the rule being parsed.
  class Depth {
   public:
    explicit Depth(int& depth) : depth_(depth) {
      if (++depth_ > kMaxXacroExpressionDepth) {
        fail("nested deeper than " + std::to_string(kMaxXacroExpressionDepth) + " levels");
      }
    }
    ~Depth() { --depth_; }
    Depth(const Depth&) = delete;
    Depth& operator=(const Depth&) = delete;

   private:
    int& depth_;
  };

  NodePtr test() {
    Depth depth(depth_);
    NodePtr value = or_test();
    if (!accept_keyword("if")) return value;
    NodePtr condition = or_test();
    if (!accept_keyword("else")) {
      fail("'" + std::string("if") + "' without 'else'");
    }
    NodePtr alternative = test();
    std::vector<NodePtr> parts = pair(std::move(value), std::move(condition));
    parts.push_back(std::move(alternative));
    return make(Node::Kind::kConditional, std::move(parts));
  }
  NodePtr or_test() {
    NodePtr left = and_test();
    while (accept_keyword("or")) left = make(Node::Kind::kOr, pair(std::move(left), and_test()));
    return left;
  }
  NodePtr and_test() {
    NodePtr left = not_test();
    while (accept_keyword("and")) {
      left = make(Node::Kind::kAnd, pair(std::move(left), not_test()));
    }
    return left;
  }
  NodePtr not_test() {
    Depth depth(depth_);
    if (accept_keyword("not")) {
      std::vector<NodePtr> operand;
      operand.push_back(not_test());
      return make(Node::Kind::kNot, std::move(operand));
    }
    return comparison();
  }
  NodePtr comparison() {
    NodePtr first = arithmetic();
    std::vector<NodePtr> operands;
    std::vector<std::string> ops;
    while (true) {
      std::string op;
      for (const char* candidate : {"<", ">", "==", "!=", "<=", ">="}) {
        if (accept_operator(candidate)) op = candidate;
      }
      if (op.empty() && accept_keyword("in")) op = "in";
      if (op.empty() && is_keyword("not") && tokens_[position_ + 1].kind == Token::Kind::kName &&
          tokens_[position_ + 1].text == "in") {
        position_ += 2;
        op = "not in";
      }
      if (op.empty()) break;
      if (operands.empty()) operands.push_back(std::move(first));
      operands.push_back(arithmetic());
      ops.push_back(op);
    }
    if (operands.empty()) return first;
    NodePtr node = make(Node::Kind::kCompare, std::move(operands));
    node->ops = std::move(ops);
    return node;
  }
  NodePtr arithmetic() {
    NodePtr left = term();
    while (is_operator("+") || is_operator("-")) {
      const std::string op = tokens_[position_++].text;
      left = make(Node::Kind::kBinary, pair(std::move(left), term()), op);
    }
    return left;
  }
  NodePtr term() {
    NodePtr left = factor();
    while (is_operator("*") || is_operator("/") || is_operator("//") || is_operator("%")) {
      const std::string op = tokens_[position_++].text;
      left = make(Node::Kind::kBinary, pair(std::move(left), factor()), op);
    }
    return left;
  }
  NodePtr factor() {
    Depth depth(depth_);
    for (const auto& [op, kind] :
         {std::pair{"-", Node::Kind::kNegate}, std::pair{"+", Node::Kind::kPlus}}) {
      if (accept_operator(op)) {
        std::vector<NodePtr> operand;
        operand.push_back(factor());
        return make(kind, std::move(operand));
      }
    }
    return power();
  }
  NodePtr power() {
    NodePtr base = primary();
    if (accept_operator("**"))
      return make(Node::Kind::kBinary, pair(std::move(base), factor()), "**");
    return base;
  }
  NodePtr primary() {
    NodePtr node = atom();
    while (true) {
      if (accept_operator("(")) {
        std::vector<NodePtr> parts;
        parts.push_back(std::move(node));
        if (!accept_operator(")")) {
          do {
            if (is_operator(")")) break;  // a trailing comma
            parts.push_back(test());
          } while (accept_operator(","));
          expect(")");
        }
        node = make(Node::Kind::kCall, std::move(parts));
      } else if (accept_operator("[")) {
        NodePtr index = test();
        if (is_operator(":")) fail("slices (x[a:b]) are not supported");
        expect("]");
        node = make(Node::Kind::kSubscript, pair(std::move(node), std::move(index)));
      } else if (accept_operator(".")) {
        if (peek().kind != Token::Kind::kName) unexpected();
        std::vector<NodePtr> object;
        object.push_back(std::move(node));
        node = make(Node::Kind::kAttribute, std::move(object), tokens_[position_++].text);
      } else {
        return node;
      }
    }
  }
  NodePtr atom() {
    Depth depth(depth_);
    const Token& token = peek();
    switch (token.kind) {
      case Token::Kind::kNumber: {
        NodePtr node = make(Node::Kind::kLiteral);
        node->literal = token.number;
        ++position_;
        return node;
      }
      case Token::Kind::kString: {
        std::string text;
        while (peek().kind == Token::Kind::kString) text += tokens_[position_++].text;  // 'a' 'b'
        NodePtr node = make(Node::Kind::kLiteral);
        node->literal = XacroValue::text(std::move(text));
        return node;
      }
      case Token::Kind::kName: {
        for (const char* keyword : {"if", "else", "and", "or", "not", "in", "lambda"}) {
          if (token.text == keyword) unexpected();
        }
        return make(Node::Kind::kName, {}, tokens_[position_++].text);
      }
      case Token::Kind::kEnd:
        unexpected();
      case Token::Kind::kOperator:
        break;
    }
    if (accept_operator("(")) {
      NodePtr inner = test();
      if (is_operator(",")) fail("tuples are not supported");
      expect(")");
      return inner;
    }
    if (accept_operator("[")) {
      std::vector<NodePtr> items;
      if (!accept_operator("]")) {
        do {
          if (is_operator("]")) break;
          items.push_back(test());
        } while (accept_operator(","));
        expect("]");
      }
      return make(Node::Kind::kList, std::move(items));
    }
    if (accept_operator("{")) {
      std::vector<NodePtr> items;  // key, value, key, value, ...
      if (!accept_operator("}")) {
        do {
          if (is_operator("}")) break;
          items.push_back(test());
          expect(":");
          items.push_back(test());
        } while (accept_operator(","));
        expect("}");
      }
      return make(Node::Kind::kDict, std::move(items));
    }
    unexpected();
  }

  std::vector<Token> tokens_;
  std::size_t position_{0};
  int depth_{0};
};

// ---- Evaluation ----

std::string type_pair(const char* op, const XacroValue& a, const XacroValue& b) {
  return std::string("unsupported operand types for ") + op + ": '" + a.type_name() + "' and '" +
         b.type_name() + "'";
}

std::int64_t int_of(const XacroValue& v) {
  return v.is_bool() ? (v.as_bool() ? 1 : 0) : v.as_int();
}
bool integral(const XacroValue& v) { return v.is_bool() || v.is_int(); }

std::string repeated(const std::string& text, std::int64_t times) {
  if (times <= 0) return "";
  if (text.size() * static_cast<std::size_t>(times) > kMaxXacroValueSize) {
    fail("string longer than " + std::to_string(kMaxXacroValueSize) + " characters");
  }
  std::string out;
  for (std::int64_t i = 0; i < times; ++i) out += text;
  return out;
}

XacroValue arithmetic(const std::string& op, const XacroValue& a, const XacroValue& b) {
  if (op == "+") {
    if (a.is_string() && b.is_string()) {
      if (a.as_string().size() + b.as_string().size() > kMaxXacroValueSize) {
        fail("string longer than " + std::to_string(kMaxXacroValueSize) + " characters");
      }
      return XacroValue::text(a.as_string() + b.as_string());
    }
    if (a.is_list() && b.is_list()) {
      List joined = a.as_list();
      joined.insert(joined.end(), b.as_list().begin(), b.as_list().end());
      if (joined.size() > kMaxXacroValueSize) fail("list too long");
      return XacroValue::list(std::move(joined));
    }
  }
  if (op == "*") {
    if (a.is_string() && integral(b)) return XacroValue::text(repeated(a.as_string(), int_of(b)));
    if (integral(a) && b.is_string()) return XacroValue::text(repeated(b.as_string(), int_of(a)));
  }
  if (op == "%" && a.is_string()) fail("'%' string formatting is not supported");
  if (!a.is_number() || !b.is_number()) fail(type_pair(op.c_str(), a, b));

  if (integral(a) && integral(b) && op != "/") {
    const std::int64_t x = int_of(a), y = int_of(b);
    std::int64_t result = 0;
    if (op == "+" && !__builtin_add_overflow(x, y, &result)) return XacroValue::integer(result);
    if (op == "-" && !__builtin_sub_overflow(x, y, &result)) return XacroValue::integer(result);
    if (op == "*" && !__builtin_mul_overflow(x, y, &result)) return XacroValue::integer(result);
    if (op == "//" || op == "%") {
      if (y == 0) fail("integer division or modulo by zero");
      if (x == INT64_MIN && y == -1) return XacroValue::real(-static_cast<double>(x));
      std::int64_t quotient = x / y, remainder = x % y;
      if (remainder != 0 && ((remainder < 0) != (y < 0))) {  // Python floors
        --quotient;
        remainder += y;
      }
      return XacroValue::integer(op == "//" ? quotient : remainder);
    }
    if (op == "**" && y >= 0) {
      std::int64_t power = 1;
      bool overflow = false;
      for (std::int64_t i = 0; i < y && !overflow; ++i) {
        overflow = __builtin_mul_overflow(power, x, &power);
        if (power == 0 || power == 1) break;  // 0**n, 1**n
        if (power == -1) {                    // (-1)**n
          power = (y % 2 == 0) ? 1 : -1;
          break;
        }
      }
      if (!overflow) return XacroValue::integer(power);
    }
    // Past 64 bits Python still counts exactly; here the result becomes a float.
  }
  const double x = a.as_double(), y = b.as_double();
  if (op == "+") return XacroValue::real(x + y);
  if (op == "-") return XacroValue::real(x - y);
  if (op == "*") return XacroValue::real(x * y);
  if (op == "/") {
    if (y == 0.0) fail("division by zero");
    return XacroValue::real(x / y);
  }
  if (op == "//" || op == "%") {
    if (y == 0.0) fail("float division or modulo by zero");
    double remainder = std::fmod(x, y);
    if (remainder != 0.0 && ((remainder < 0) != (y < 0))) remainder += y;
    if (op == "%") return XacroValue::real(remainder);
    return XacroValue::real(std::floor((x - remainder) / y + 0.5));
  }
  // "**"
  if (x == 0.0 && y < 0.0) fail("0.0 cannot be raised to a negative power");
  if (x < 0.0 && y != std::floor(y)) fail("a negative number raised to a fractional power");
  return XacroValue::real(std::pow(x, y));
}

bool equal(const XacroValue& a, const XacroValue& b) {
  if (a.is_number() && b.is_number()) {
    if (integral(a) && integral(b)) return int_of(a) == int_of(b);
    return a.as_double() == b.as_double();
  }
  if (a.is_string() && b.is_string()) return a.as_string() == b.as_string();
  if (a.is_none() && b.is_none()) return true;
  if (a.is_list() && b.is_list()) {
    const List &x = a.as_list(), &y = b.as_list();
    return x.size() == y.size() && std::equal(x.begin(), x.end(), y.begin(), equal);
  }
  if (a.is_dict() && b.is_dict()) {
    const Dict &x = a.as_dict(), &y = b.as_dict();
    if (x.size() != y.size()) return false;
    for (const auto& [key, value] : x) {
      const auto other = y.find(key);
      if (other == y.end() || !equal(value, other->second)) return false;
    }
    return true;
  }
  return false;
}

bool compare(const std::string& op, const XacroValue& a, const XacroValue& b) {
  if (op == "==") return equal(a, b);
  if (op == "!=") return !equal(a, b);
  if (op == "in" || op == "not in") {
    bool found = false;
    if (b.is_string()) {
      if (!a.is_string()) fail("'in <string>' requires a string (got '" + a.type_name() + "')");
      found = b.as_string().find(a.as_string()) != std::string::npos;
    } else if (b.is_list()) {
      found = std::any_of(b.as_list().begin(), b.as_list().end(),
                          [&](const XacroValue& item) { return equal(a, item); });
    } else if (b.is_dict()) {
      found = b.as_dict().count(a.str()) > 0;
    } else {
      fail("argument of type '" + b.type_name() + "' is not iterable");
    }
    return op == "in" ? found : !found;
  }
  int order = 0;
  if (a.is_number() && b.is_number()) {
    if (integral(a) && integral(b)) {
      order = int_of(a) < int_of(b) ? -1 : int_of(a) > int_of(b) ? 1 : 0;
    } else {
      const double x = a.as_double(), y = b.as_double();
      if (std::isnan(x) || std::isnan(y)) return false;
      order = x < y ? -1 : x > y ? 1 : 0;
    }
  } else if (a.is_string() && b.is_string()) {
    order = a.as_string().compare(b.as_string());
  } else {
    fail("'" + op + "' not supported between '" + a.type_name() + "' and '" + b.type_name() + "'");
  }
  if (op == "<") return order < 0;
  if (op == ">") return order > 0;
  if (op == "<=") return order <= 0;
  return order >= 0;
}

std::size_t code_points(const std::string& text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

XacroValue call(const std::string& name, const std::vector<XacroValue>& args, XacroNames& names) {
  const auto count = [&](std::size_t least, std::size_t most) {
    if (args.size() < least || args.size() > most) {
      const std::string wanted = least == most
                                     ? std::to_string(least)
                                     : std::to_string(least) + " to " + std::to_string(most);
      fail(name + "() takes " + wanted + " argument" + (most == 1 ? "" : "s") + " (got " +
           std::to_string(args.size()) + ")");
    }
  };
  const auto number = [&](std::size_t i) {
    if (!args[i].is_number()) {
      fail(name + "(): expected a number (got '" + args[i].type_name() + "' " + args[i].repr() +
           ")");
    }
    return args[i].as_double();
  };
  using Unary = double (*)(double);
  static const std::pair<const char*, Unary> kUnary[] = {
      {"sin", [](double x) { return std::sin(x); }},
      {"cos", [](double x) { return std::cos(x); }},
      {"tan", [](double x) { return std::tan(x); }},
      {"asin", [](double x) { return std::asin(x); }},
      {"acos", [](double x) { return std::acos(x); }},
      {"atan", [](double x) { return std::atan(x); }},
      {"sqrt", [](double x) { return std::sqrt(x); }},
      {"exp", [](double x) { return std::exp(x); }},
      {"fabs", [](double x) { return std::fabs(x); }},
      {"radians", [](double x) { return x * std::numbers::pi / 180.0; }},
      {"degrees", [](double x) { return x * 180.0 / std::numbers::pi; }}};
  for (const auto& [function, apply] : kUnary) {
    if (name != function) continue;
    count(1, 1);
    const double x = number(0);
    if (std::isinf(x) && name != "fabs" && name != "exp" && name != "atan" && name != "radians" &&
        name != "degrees" && name != "sqrt") {
      fail(name + "(): math domain error");
    }
    if ((name == "sqrt" && x < 0) || ((name == "asin" || name == "acos") && std::fabs(x) > 1)) {
      fail(name + "(): math domain error");
    }
    return XacroValue::real(apply(x));
  }
  if (name == "atan2" || name == "pow" || name == "hypot") {
    count(2, 2);
    const double y = number(0), x = number(1);
    if (name == "atan2") return XacroValue::real(std::atan2(y, x));
    if (name == "hypot") return XacroValue::real(std::hypot(y, x));
    if (y < 0.0 && x != std::floor(x)) fail("pow(): math domain error");
    if (y == 0.0 && x < 0.0) fail("pow(): math domain error");
    return XacroValue::real(std::pow(y, x));
  }
  if (name == "log") {
    count(1, 2);
    const double x = number(0);
    if (!(x > 0.0)) fail("log(): math domain error");
    if (args.size() == 1) return XacroValue::real(std::log(x));
    const double base = number(1);
    if (!(base > 0.0) || base == 1.0) fail("log(): math domain error");
    return XacroValue::real(std::log(x) / std::log(base));
  }
  if (name == "abs") {
    count(1, 1);
    number(0);
    if (integral(args[0])) {
      const std::int64_t i = int_of(args[0]);
      if (i == INT64_MIN) return XacroValue::real(-static_cast<double>(i));
      return XacroValue::integer(i < 0 ? -i : i);
    }
    return XacroValue::real(std::fabs(args[0].as_double()));
  }
  if (name == "floor" || name == "ceil" || name == "int" || name == "round") {
    if (name == "int" && args.size() == 1 && args[0].is_string()) {
      const std::optional<std::int64_t> parsed = parse_int(args[0].as_string());
      if (!parsed) fail("int(): invalid literal " + args[0].repr());
      return XacroValue::integer(*parsed);
    }
    count(1, name == "round" ? 2 : 1);
    if (integral(args[0]) && args.size() == 1) return XacroValue::integer(int_of(args[0]));
    const double x = number(0);
    if (name == "round" && args.size() == 2) {
      if (!integral(args[1])) fail("round(): ndigits must be an int");
      const double scale = std::pow(10.0, static_cast<double>(int_of(args[1])));
      return XacroValue::real(std::nearbyint(x * scale) / scale);
    }
    if (!std::isfinite(x)) fail(name + "(): cannot convert " + float_repr(x) + " to an int");
    const double whole = name == "floor"  ? std::floor(x)
                         : name == "ceil" ? std::ceil(x)
                         : name == "int"  ? std::trunc(x)
                                          : std::nearbyint(x);  // half to even, as Python
    if (std::fabs(whole) >= 9.2e18) return XacroValue::real(whole);
    return XacroValue::integer(static_cast<std::int64_t>(whole));
  }
  if (name == "float") {
    count(1, 1);
    if (args[0].is_string()) {
      const std::optional<double> parsed = parse_float(args[0].as_string());
      if (!parsed) fail("float(): could not convert " + args[0].repr());
      return XacroValue::real(*parsed);
    }
    return XacroValue::real(number(0));
  }
  if (name == "str") {
    count(1, 1);
    return XacroValue::text(args[0].str());
  }
  if (name == "bool") {
    count(1, 1);
    return XacroValue::boolean(args[0].truthy());
  }
  if (name == "len") {
    count(1, 1);
    const XacroValue& x = args[0];
    if (x.is_string())
      return XacroValue::integer(static_cast<std::int64_t>(code_points(x.as_string())));
    if (x.is_list()) return XacroValue::integer(static_cast<std::int64_t>(x.as_list().size()));
    if (x.is_dict()) return XacroValue::integer(static_cast<std::int64_t>(x.as_dict().size()));
    fail("len(): '" + x.type_name() + "' has no length");
  }
  if (name == "min" || name == "max") {
    if (args.empty()) fail(name + "() expects at least 1 argument");
    const List& items = args.size() == 1 && args[0].is_list() ? args[0].as_list() : args;
    if (items.empty()) fail(name + "(): empty list");
    const XacroValue* best = &items[0];
    for (const XacroValue& item : items) {
      if (compare(name == "min" ? "<" : ">", item, *best)) best = &item;
    }
    return *best;
  }
  if (name == "load_yaml") {
    count(1, 1);
    if (!args[0].is_string())
      fail("load_yaml(): expected a file name (got " + args[0].repr() + ")");
    return names.load_yaml(args[0].as_string());
  }
  fail("'" + name + "' is not a function");
}

class Evaluator {
 public:
  explicit Evaluator(XacroNames& names) : names_(names) {}

  XacroValue evaluate(const Node& node) {
    switch (node.kind) {
      case Node::Kind::kLiteral:
        return node.literal;
      case Node::Kind::kName:
        return name(node.text);
      case Node::Kind::kList: {
        List items;
        for (const NodePtr& child : node.children) items.push_back(evaluate(*child));
        return XacroValue::list(std::move(items));
      }
      case Node::Kind::kDict: {
        Dict items;
        for (std::size_t i = 0; i + 1 < node.children.size(); i += 2) {
          items[evaluate(*node.children[i]).str()] = evaluate(*node.children[i + 1]);
        }
        return XacroValue::dict(std::move(items));
      }
      case Node::Kind::kNegate:
      case Node::Kind::kPlus: {
        const XacroValue x = evaluate(*node.children[0]);
        if (!x.is_number()) {
          fail(std::string("bad operand type for unary ") +
               (node.kind == Node::Kind::kNegate ? "-" : "+") + ": '" + x.type_name() + "'");
        }
        if (node.kind == Node::Kind::kPlus) return integral(x) ? XacroValue::integer(int_of(x)) : x;
        return arithmetic("-", XacroValue::integer(0), x);
      }
      case Node::Kind::kNot:
        return XacroValue::boolean(!evaluate(*node.children[0]).truthy());
      case Node::Kind::kBinary:
        return arithmetic(node.text, evaluate(*node.children[0]), evaluate(*node.children[1]));
      case Node::Kind::kCompare: {
        XacroValue left = evaluate(*node.children[0]);
        for (std::size_t i = 0; i < node.ops.size(); ++i) {
          XacroValue right = evaluate(*node.children[i + 1]);
          if (!compare(node.ops[i], left, right)) return XacroValue::boolean(false);
          left = std::move(right);
        }
        return XacroValue::boolean(true);
      }
      case Node::Kind::kAnd: {
        XacroValue left = evaluate(*node.children[0]);
        return left.truthy() ? evaluate(*node.children[1]) : left;
      }
      case Node::Kind::kOr: {
        XacroValue left = evaluate(*node.children[0]);
        return left.truthy() ? left : evaluate(*node.children[1]);
      }
      case Node::Kind::kConditional:
        return evaluate(*node.children[1]).truthy() ? evaluate(*node.children[0])
                                                    : evaluate(*node.children[2]);
      case Node::Kind::kCall: {
        const XacroValue callee = evaluate(*node.children[0]);
        if (!callee.is_function()) fail("'" + callee.type_name() + "' is not callable");
        std::vector<XacroValue> args;
        for (std::size_t i = 1; i < node.children.size(); ++i) {
          args.push_back(evaluate(*node.children[i]));
        }
        return call(callee.function_name(), args, names_);
      }
      case Node::Kind::kSubscript:
        return subscript(evaluate(*node.children[0]), evaluate(*node.children[1]));
      case Node::Kind::kAttribute:
        return attribute(evaluate(*node.children[0]), node.text);
    }
    fail("internal: unknown expression node");
  }

 private:
  XacroValue name(const std::string& text) {
    if (std::optional<XacroValue> value = names_.lookup(text)) return *value;
    if (text == "True") return XacroValue::boolean(true);
    if (text == "False") return XacroValue::boolean(false);
    if (text == "None") return XacroValue();
    if (text == "math" || text == "xacro") return XacroValue::name_space(builtins());
    if (std::optional<XacroValue> value = builtins()->lookup(text)) return *value;
    fail("no property '" + text + "'");
  }

  static XacroValue subscript(const XacroValue& object, const XacroValue& key) {
    if (object.is_dict()) {
      const auto found = object.as_dict().find(key.str());
      if (found == object.as_dict().end()) fail("no key " + key.repr() + " in the dict");
      return found->second;
    }
    if (object.is_list() || object.is_string()) {
      if (!integral(key)) fail("indices must be ints (got '" + key.type_name() + "')");
      const auto size = static_cast<std::int64_t>(object.is_list() ? object.as_list().size()
                                                                   : object.as_string().size());
      std::int64_t index = int_of(key);
      if (index < 0) index += size;
      if (index < 0 || index >= size)
        fail("index " + key.str() + " out of range (size " + std::to_string(size) + ")");
      const auto at = static_cast<std::size_t>(index);
      return object.is_list() ? object.as_list()[at]
                              : XacroValue::text(object.as_string().substr(at, 1));
    }
    fail("'" + object.type_name() + "' is not subscriptable");
  }

  static XacroValue attribute(const XacroValue& object, const std::string& name) {
    if (object.is_dict()) {
      const auto found = object.as_dict().find(name);
      if (found == object.as_dict().end()) fail("no key '" + name + "' in the dict");
      return found->second;
    }
    if (object.is_namespace()) {
      if (std::optional<XacroValue> value = object.names().lookup(name)) return *value;
      fail("no property '" + name + "' in the name space");
    }
    fail("'" + object.type_name() + "' has no attribute '" + name + "'");
  }

  XacroNames& names_;
};

}  // namespace

XacroValue XacroNames::load_yaml(const std::string& file) {
  fail("load_yaml('" + file + "'): no files can be read here");
}

double XacroValue::as_double() const {
  if (is_bool()) return as_bool() ? 1.0 : 0.0;
  if (is_int()) return static_cast<double>(as_int());
  return std::get<double>(value_);
}

bool XacroValue::truthy() const {
  if (is_none()) return false;
  if (is_bool()) return as_bool();
  if (is_int()) return as_int() != 0;
  if (is_float()) return as_double() != 0.0;
  if (is_string()) return !as_string().empty();
  if (is_list()) return !as_list().empty();
  if (is_dict()) return !as_dict().empty();
  return true;
}

std::string XacroValue::str() const {
  if (is_string()) return as_string();
  return repr();
}

std::string XacroValue::repr() const {
  if (is_none()) return "None";
  if (is_bool()) return as_bool() ? "True" : "False";
  if (is_int()) return std::to_string(as_int());
  if (is_float()) return float_repr(as_double());
  if (is_string()) return quote(as_string());
  if (is_list()) {
    std::string out = "[";
    for (const XacroValue& item : as_list()) out += (out.size() > 1 ? ", " : "") + item.repr();
    return out + "]";
  }
  if (is_dict()) {
    std::string out = "{";
    for (const auto& [key, value] : as_dict()) {
      out += (out.size() > 1 ? ", " : "") + quote(key) + ": " + value.repr();
    }
    return out + "}";
  }
  if (is_function()) return "<function " + function_name() + ">";
  return "<name space>";
}

std::string XacroValue::type_name() const {
  if (is_none()) return "NoneType";
  if (is_bool()) return "bool";
  if (is_int()) return "int";
  if (is_float()) return "float";
  if (is_string()) return "str";
  if (is_list()) return "list";
  if (is_dict()) return "dict";
  if (is_function()) return "function";
  return "name space";
}

XacroValue evaluate_xacro_expression(const std::string& expression, XacroNames& names) {
  if (expression.size() > kMaxXacroExpressionLength) {
    fail("expression longer than " + std::to_string(kMaxXacroExpressionLength) + " characters");
  }
  Parser parser(tokenize(expression));
  const NodePtr tree = parser.parse();
  return Evaluator(names).evaluate(*tree);
}

XacroValue xacro_literal(const std::string& text) {
  if (text.size() >= 2 && text.front() == '\'' && text.back() == '\'') {
    return XacroValue::text(text.substr(1, text.size() - 2));
  }
  // Python 3 reads "1_000" as a number (PEP 515); xacro keeps such text as text.
  if (text.find('_') != std::string::npos) return XacroValue::text(text);
  if (const std::optional<std::int64_t> i = parse_int(text)) return XacroValue::integer(*i);
  if (const std::optional<double> d = parse_float(text)) return XacroValue::real(*d);
  if (text == "true" || text == "True") return XacroValue::boolean(true);
  if (text == "false" || text == "False") return XacroValue::boolean(false);
  return XacroValue::text(text);
}

}  // namespace wmr
