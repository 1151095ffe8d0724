#include "exoservo/core/config_node.hpp"

#include <gtest/gtest.h>

#include <string>

#include "exoservo/core/error.hpp"

namespace exoservo::core {
namespace {

// Runs `f`, expects a ConfigError, returns its message.
template <typename F>
std::string config_error(F&& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError thrown";
  return "";
}

const char* const kDoc =
    "name: demo\n"
    "gain: 2.5\n"
    "count: 3\n"
    "flag: true\n"
    "list: [1, 2, 3]\n"
    "nested:\n"
    "  items:\n"
    "    - {x: 1}\n"
    "    - {x: oops}\n";

TEST(ConfigNode, ReadsScalarsListsAndNestedKeys) {
  const ConfigNode root = ConfigNode::parse(kDoc, "demo.yaml");
  EXPECT_EQ(root.at("name").as_string(), "demo");
  EXPECT_DOUBLE_EQ(root.at("gain").as_double_in(0, 10), 2.5);
  EXPECT_EQ(root.at("count").as_int_in(0, 10), 3);
  EXPECT_TRUE(root.at("flag").as_bool());
  EXPECT_EQ(root.at("list").as_vector3(), Vector3(1, 2, 3));
  EXPECT_EQ(root.at("nested").at("items")[0].at("x").as_double(), 1.0);
  EXPECT_TRUE(root.has("gain"));
  EXPECT_FALSE(root.has("missing"));
  EXPECT_FALSE(root.find("missing").has_value());
}

TEST(ConfigNode, WrongTypeNamesFileLineKeyAndValue) {
  const ConfigNode root = ConfigNode::parse(kDoc, "demo.yaml");
  EXPECT_EQ(config_error([&] { root.at("nested").at("items")[1].at("x").as_double(); }),
            "demo.yaml:9: nested.items[1].x: expected a number (value: oops)");
}

TEST(ConfigNode, MissingKeyNamesThePath) {
  const ConfigNode root = ConfigNode::parse(kDoc, "demo.yaml");
  EXPECT_EQ(config_error([&] { root.at("nested").at("size"); }), "demo.yaml:7: nested.size: missing key");
}

TEST(ConfigNode, UnknownKeyIsRejectedWithTheAllowedOnes) {
  const ConfigNode root = ConfigNode::parse(kDoc, "demo.yaml");
  const std::string message = config_error([&] { root.allow_only({"name", "gain", "count", "flag", "list"}); });
  EXPECT_EQ(message, "demo.yaml:6: nested: unknown key (allowed here: name, gain, count, flag, list)");
}

TEST(ConfigNode, DuplicateKeyIsRejected) {
  const ConfigNode root = ConfigNode::parse("a: 1\nb: 2\na: 3\n", "dup.yaml");
  EXPECT_EQ(config_error([&] { root.allow_only({"a", "b"}); }), "dup.yaml:3: a: duplicate key");
}

TEST(ConfigNode, OutOfRangeNamesTheRange) {
  const ConfigNode root = ConfigNode::parse(kDoc, "demo.yaml");
  EXPECT_EQ(config_error([&] { root.at("gain").as_double_in(0, 1); }),
            "demo.yaml:2: gain: out of range [0, 1] (value: 2.5)");
  EXPECT_EQ(config_error([&] { root.at("count").as_int_in(5, 9); }),
            "demo.yaml:3: count: out of range [5, 9] (value: 3)");
}

TEST(ConfigNode, NonFiniteNumbersAreRejected) {
  const ConfigNode root = ConfigNode::parse("a: .nan\nb: .inf\n", "nan.yaml");
  EXPECT_NE(config_error([&] { root.at("a").as_double(); }).find("finite"), std::string::npos);
  EXPECT_NE(config_error([&] { root.at("b").as_double(); }).find("finite"), std::string::npos);
}

TEST(ConfigNode, ListOfWrongLengthIsRejected) {
  const ConfigNode root = ConfigNode::parse("v: [1, 2]\n", "v.yaml");
  EXPECT_EQ(config_error([&] { root.at("v").as_vector3(); }),
            "v.yaml:1: v: expected a list of 3 items, found 2 (value: a list of 2 items)");
}

TEST(ConfigNode, SyntaxErrorReportsTheLine) {
  const std::string message = config_error([] { ConfigNode::parse("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_EQ(message.rfind("bad.yaml:", 0), 0u) << message;
  EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;
}

TEST(ConfigNode, EmptyAndMissingFilesAreRejected) {
  EXPECT_EQ(config_error([] { ConfigNode::parse("", "empty.yaml"); }), "empty.yaml: the file is empty");
  EXPECT_EQ(config_error([] { ConfigNode::load_file("/nonexistent/robot.yaml"); }),
            "/nonexistent/robot.yaml: cannot open the file for reading");
}

}  // namespace
}  // namespace exoservo::core
