// Tests the xacro ${...} evaluator: Python's arithmetic, types, printing and errors, with
// each expected value worked out by hand in a comment.
#include "sim/robot/xacro_expression.h"

#include <gtest/gtest.h>

#include <map>
#include <string>

namespace wmr {
namespace {

/// Properties from a map of already evaluated values.
class MapNames final : public XacroNames {
 public:
  std::map<std::string, XacroValue> values;
  std::optional<XacroValue> lookup(const std::string& name) override {
    const auto found = values.find(name);
    if (found == values.end()) return std::nullopt;
    return found->second;
  }
};

/// str() of the value, as ${...} writes it into the document.
std::string eval(const std::string& expression, MapNames names = {}) {
  return evaluate_xacro_expression(expression, names).str();
}

std::string error_of(const std::string& expression, MapNames names = {}) {
  try {
    evaluate_xacro_expression(expression, names);
  } catch (const XacroExpressionError& e) {
    return e.what();
  }
  return "no error";
}

TEST(XacroExpression, ArithmeticKeepsPythonsIntsAndFloats) {
  EXPECT_EQ(eval("1 + 2 * 3"), "7");                    // * before +
  EXPECT_EQ(eval("(1 + 2) * 3"), "9");                  // parentheses first
  EXPECT_EQ(eval("7 / 2"), "3.5");                      // true division gives a float
  EXPECT_EQ(eval("4 / 2"), "2.0");                      // even when exact
  EXPECT_EQ(eval("7 // 2"), "3");                       // floor division of ints is an int
  EXPECT_EQ(eval("-7 // 2"), "-4");                     // floors: -3.5 -> -4
  EXPECT_EQ(eval("-7 % 3"), "2");                       // sign of the divisor: -7 = 3 * -3 + 2
  EXPECT_EQ(eval("7.5 // 2"), "3.0");                   // a float operand gives a float
  EXPECT_EQ(eval("2 ** 10"), "1024");                   // int power
  EXPECT_EQ(eval("2 ** -1"), "0.5");                    // negative exponent: float
  EXPECT_EQ(eval("-2 ** 2"), "-4");                     // ** binds tighter than unary minus
  EXPECT_EQ(eval("2 ** 3 ** 2"), "512");                // right-associative: 2 ** 9
  EXPECT_EQ(eval("- -3"), "3");                         // unary minus twice
  EXPECT_EQ(eval("0.1 + 0.2"), "0.30000000000000004");  // Python's repr, shortest digits
  EXPECT_EQ(eval("1e-5"), "1e-05");                     // repr switches to an exponent below 1e-4
  EXPECT_EQ(eval("1e16"), "1e+16");                     // and from 1e16 up
  EXPECT_EQ(eval("123456789.0 * 10"), "1234567890.0");
  EXPECT_EQ(eval("2 * 0.05"), "0.1");  // the wheel diameter of a 5 cm wheel
}

TEST(XacroExpression, PiAndTheMathFunctions) {
  EXPECT_EQ(eval("pi"), "3.141592653589793");
  EXPECT_EQ(eval("pi / 2"), "1.5707963267948966");
  EXPECT_EQ(eval("math.pi"), "3.141592653589793");  // xacro also offers math.*
  EXPECT_EQ(eval("sin(0)"), "0.0");
  EXPECT_EQ(eval("cos(pi)"), "-1.0");
  EXPECT_EQ(eval("atan2(1, 1) * 4"), "3.141592653589793");  // atan2(1, 1) = pi / 4
  EXPECT_EQ(eval("sqrt(16)"), "4.0");                       // a float, as math.sqrt
  EXPECT_EQ(eval("pow(2, 3)"), "8.0");                      // math.pow is a float
  EXPECT_EQ(eval("exp(0)"), "1.0");
  EXPECT_EQ(eval("log(exp(2))"), "2.0");
  EXPECT_EQ(eval("log(8, 2)"), "3.0");
  EXPECT_EQ(eval("fabs(-2)"), "2.0");
  EXPECT_EQ(eval("abs(-2)"), "2");     // abs keeps an int
  EXPECT_EQ(eval("floor(2.7)"), "2");  // Python 3: an int
  EXPECT_EQ(eval("ceil(2.1)"), "3");
  EXPECT_EQ(eval("floor(-2.5)"), "-3");
  EXPECT_EQ(eval("radians(180)"), "3.141592653589793");
  EXPECT_EQ(eval("degrees(pi)"), "180.0");
  EXPECT_EQ(eval("min(3, 1, 2)"), "1");
  EXPECT_EQ(eval("max([0.1, 0.3, 0.2])"), "0.3");
  EXPECT_EQ(eval("round(2.5)"), "2");  // half to even
  EXPECT_EQ(eval("round(3.5)"), "4");
  EXPECT_EQ(eval("round(0.1234, 2)"), "0.12");
  EXPECT_EQ(eval("int(3.9)"), "3");  // truncates
  EXPECT_EQ(eval("int('42')"), "42");
  EXPECT_EQ(eval("float('0.25') * 4"), "1.0");
  EXPECT_EQ(eval("float(3)"), "3.0");
  EXPECT_EQ(eval("str(0.5) + 'm'"), "0.5m");
  EXPECT_EQ(eval("len('wheel')"), "5");
  EXPECT_EQ(eval("len([1, 2, 3])"), "3");
  EXPECT_EQ(eval("asin(1) * 2"), "3.141592653589793");
  EXPECT_EQ(eval("acos(1)"), "0.0");
  EXPECT_EQ(eval("atan(0)"), "0.0");
  EXPECT_EQ(eval("tan(0)"), "0.0");
}

TEST(XacroExpression, StringsBooleansAndComparisons) {
  EXPECT_EQ(eval("'left' + \"_wheel\""), "left_wheel");
  EXPECT_EQ(eval("'ab' * 2"), "abab");
  EXPECT_EQ(eval("True"), "True");
  EXPECT_EQ(eval("1 < 2"), "True");
  EXPECT_EQ(eval("1 < 2 < 3"), "True");   // chained: 1 < 2 and 2 < 3
  EXPECT_EQ(eval("3 > 2 > 2"), "False");  // 2 > 2 is false
  EXPECT_EQ(eval("1 == 1.0"), "True");    // an int equals the same float
  EXPECT_EQ(eval("'a' == 'a'"), "True");
  EXPECT_EQ(eval("'a' != 1"), "True");  // different types are not equal
  EXPECT_EQ(eval("2 >= 2 and 1 <= 0"), "False");
  EXPECT_EQ(eval("0 or 'default'"), "default");  // or yields the first true operand
  EXPECT_EQ(eval("1 and 2"), "2");               // and the last when all are true
  EXPECT_EQ(eval("not 0"), "True");
  EXPECT_EQ(eval("not 1 == 2"), "True");  // not binds looser than ==
  EXPECT_EQ(eval("'x' in 'xyz'"), "True");
  EXPECT_EQ(eval("4 not in [1, 2]"), "True");
  EXPECT_EQ(eval("True + 1"), "2");  // a bool is an int
}

TEST(XacroExpression, ConditionalEvaluatesOnlyTheChosenBranch) {
  MapNames names;
  names.values["reflect"] = XacroValue::integer(-1);
  EXPECT_EQ(eval("'left' if reflect > 0 else 'right'", names), "right");
  EXPECT_EQ(eval("1 if True else 2 if True else 3"), "1");  // right-nested
  // The branch not taken names a property that does not exist: not an error.
  EXPECT_EQ(eval("0.1 if True else missing_radius"), "0.1");
  EXPECT_EQ(eval("1 or missing_radius"), "1");  // or stops at its first true operand
}

TEST(XacroExpression, PropertiesSubscriptsAndAttributes) {
  MapNames names;
  names.values["wheel_radius"] = XacroValue::real(0.05);
  names.values["wheel"] = XacroValue::dict(
      {{"mass", XacroValue::real(0.5)},
       {"names", XacroValue::list({XacroValue::text("l"), XacroValue::text("r")})}});
  EXPECT_EQ(eval("wheel_radius * 2", names), "0.1");  // 0.05 * 2
  EXPECT_EQ(eval("wheel['mass']", names), "0.5");
  EXPECT_EQ(eval("wheel.mass * 4", names), "2.0");  // attribute access on a dict
  EXPECT_EQ(eval("wheel.names[0]", names), "l");
  EXPECT_EQ(eval("wheel['names'][-1]", names), "r");  // Python's negative index
  EXPECT_EQ(eval("wheel", names), "{'mass': 0.5, 'names': ['l', 'r']}");
  // A property shadows a built-in: xacro looks in its tables first.
  names.values["pi"] = XacroValue::integer(3);
  EXPECT_EQ(eval("pi", names), "3");
}

TEST(XacroExpression, LiteralsAsXacroReadsPropertyText) {
  EXPECT_TRUE(xacro_literal("3").is_int());
  EXPECT_EQ(xacro_literal("3").str(), "3");
  EXPECT_EQ(xacro_literal("0.50").str(), "0.5");
  EXPECT_EQ(xacro_literal("-1e-3").str(), "-0.001");
  EXPECT_EQ(xacro_literal("true").str(), "True");
  EXPECT_TRUE(xacro_literal("1_000").is_string());  // xacro keeps underscores as text
  EXPECT_EQ(xacro_literal("'quoted'").str(), "quoted");
  EXPECT_EQ(xacro_literal("0 0 1").str(), "0 0 1");  // an xyz stays text
}

TEST(XacroExpression, ErrorsNameWhatIsWrong) {
  EXPECT_EQ(error_of("wheel_radius * 2"), "no property 'wheel_radius'");
  EXPECT_EQ(error_of("1 / 0"), "division by zero");
  EXPECT_EQ(error_of("5 // 0"), "integer division or modulo by zero");
  EXPECT_EQ(error_of("1 +"), "syntax error: unexpected end");
  EXPECT_EQ(error_of("1 * * 2"), "syntax error at '*'");
  EXPECT_EQ(error_of("(1 + 2"), "expected ')' at the end");
  EXPECT_EQ(error_of("1 if True"), "'if' without 'else'");
  EXPECT_EQ(error_of("sqrt(-1)"), "sqrt(): math domain error");
  EXPECT_EQ(error_of("log(0)"), "log(): math domain error");
  EXPECT_EQ(error_of("sin(1, 2)"), "sin() takes 1 argument (got 2)");
  EXPECT_EQ(error_of("'a' - 1"), "unsupported operand types for -: 'str' and 'int'");
  EXPECT_EQ(error_of("'a' < 1"), "'<' not supported between 'str' and 'int'");
  EXPECT_EQ(error_of("[1][3]"), "index 3 out of range (size 1)");
  EXPECT_EQ(error_of("{'a': 1}['b']"), "no key 'b' in the dict");
  EXPECT_EQ(error_of("{'a': 1}.b"), "no key 'b' in the dict");
  EXPECT_EQ(error_of("3(1)"), "'int' is not callable");
  EXPECT_EQ(error_of("1 @ 2"), "unexpected character '@'");
  EXPECT_EQ(error_of("'open"), "unterminated string 'open");
  EXPECT_EQ(error_of("load_yaml('x.yaml')"), "load_yaml('x.yaml'): no files can be read here");
  EXPECT_EQ(error_of("'x' * 2000000"), "string longer than 1048576 characters");
}

TEST(XacroExpression, DeepNestingIsAnErrorNotACrash) {
  const std::string deep = std::string(10000, '(') + "1" + std::string(10000, ')');
  EXPECT_EQ(error_of(deep), "nested deeper than 200 levels");
  EXPECT_EQ(error_of(std::string(10000, '-') + "1"), "nested deeper than 200 levels");
}

}  // namespace
}  // namespace wmr
