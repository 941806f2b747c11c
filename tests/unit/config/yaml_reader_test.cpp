#include "fahv/config/yaml_reader.hpp"

#include <gtest/gtest.h>

namespace fahv::config {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsTypedValuesAndNestedSections) {
  const auto s = Section::from_string(
      "a: 1.5\nb: {c: 3, d: true, e: hello}\nv: [1, 2, 3]\n"
      "m: [[1, 2], [3, 4]]\n",
      "t.yaml");
  EXPECT_EQ(s.number("a"), 1.5);
  const auto b = s.section("b");
  EXPECT_EQ(b.integer("c"), 3);
  EXPECT_TRUE(b.boolean("d"));
  EXPECT_EQ(b.string("e"), "hello");
  EXPECT_EQ(b.path("e"), "b.e");
  EXPECT_EQ(s.numbers("v", 3), (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(s.matrix("m", 2, 2)(1, 0), 3.0);
  EXPECT_NO_THROW(b.finish());
  EXPECT_NO_THROW(s.finish());
}

TEST(YamlReader, ErrorsNameFileKeyValueAndExpectation) {
  const auto s = Section::from_string("a: x\nb: -2\nc: .inf\nv: [1, q]\nk: maybe\n", "t.yaml");
  EXPECT_EQ(error_of([&] { s.number("a"); }), "t.yaml: key 'a' = 'x': expected a finite number");
  EXPECT_EQ(error_of([&] { s.positive("b"); }),
            "t.yaml: key 'b' = '-2': expected a positive finite number");
  EXPECT_NE(error_of([&] { s.number("c"); }).find("not finite"), std::string::npos);
  EXPECT_EQ(error_of([&] { s.numbers("v"); }),
            "t.yaml: key 'v[1]' = 'q': expected a finite number");
  EXPECT_EQ(error_of([&] { s.number("zz"); }),
            "t.yaml: missing key 'zz' (expected a finite number)");
  EXPECT_EQ(error_of([&] {
              s.choice("k", {"yes", "no"});
            }),
            "t.yaml: key 'k' = 'maybe': expected one of: yes, no");
  EXPECT_EQ(error_of([&] { s.numbers("v", 3); }),
            "t.yaml: key 'v' = '<sequence of 2>': expected a sequence of 3 finite numbers");
}

TEST(YamlReader, UnreadKeysAreUnknown) {
  const auto s = Section::from_string("a: 1\ntypo: 2\n", "t.yaml");
  s.number("a");
  EXPECT_NE(error_of([&] { s.finish(); }).find("t.yaml: unknown key 'typo'"), std::string::npos);
}

TEST(YamlReader, SyntaxErrorNamesLine) {
  const auto msg = error_of([] { Section::from_string("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_NE(msg.find("bad.yaml: not valid YAML at line"), std::string::npos) << msg;
}

TEST(YamlReader, TopLevelMustBeAMapping) {
  EXPECT_NE(error_of([] { Section::from_string("- 1\n- 2\n", "l.yaml"); }).find("mapping"),
            std::string::npos);
}

TEST(YamlReader, DuplicateKeysAreErrorsNamingPathAndLines) {
  EXPECT_EQ(error_of([] { Section::from_string("a: 1\nb: 2\na: 3\n", "d.yaml"); }),
            "d.yaml: key 'a' appears twice (lines 1 and 3): expected each key once");
  EXPECT_EQ(
      error_of([] { Section::from_string("loop:\n  horizon_s: 1\n  horizon_s: 2\n", "d.yaml"); }),
      "d.yaml: key 'loop.horizon_s' appears twice (lines 2 and 3): expected each key once");
  EXPECT_EQ(error_of([] { Section::from_string("l:\n  - {x: 1, x: 2}\n", "d.yaml"); }),
            "d.yaml: key 'l[0].x' appears twice (lines 2 and 2): expected each key once");
  // The same key in different sections is fine.
  EXPECT_EQ(error_of([] { Section::from_string("a: {x: 1}\nb: {x: 2}\n", "d.yaml"); }), "");
}

}  // namespace
}  // namespace fahv::config
