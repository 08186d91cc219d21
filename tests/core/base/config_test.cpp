#include "ssm/core/base/config.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace ssm::config {
namespace {

TEST(Config, CollectsEveryProblemWithItsKeyPath) {
  Errors errors;
  const YAML::Node root = YAML::Load(R"(
monitor:
  t_r_s: -1
  mode: fast
  lists: [1, x]
  typo_key: 3
)");
  Reader top(root, "", errors);
  Reader m = top.child("monitor");
  const double t_r = m.number("t_r_s");
  m.require_positive("t_r_s", t_r);
  m.number("a_m_s2");
  m.require_one_of("mode", m.text("mode"), {"static", "dynamic"});
  m.numbers("lists");
  m.reject_unknown({"t_r_s", "a_m_s2", "mode", "lists"});
  top.child("absent");

  ASSERT_EQ(errors.size(), 6u) << errors.to_string();
  EXPECT_EQ(errors.problems()[0].key, "monitor.t_r_s");
  EXPECT_NE(errors.problems()[0].what.find("> 0"), std::string::npos);
  EXPECT_EQ(errors.problems()[1].key, "monitor.a_m_s2");
  EXPECT_EQ(errors.problems()[1].what, "missing (required number)");
  EXPECT_EQ(errors.problems()[2].key, "monitor.mode");
  EXPECT_EQ(errors.problems()[3].key, "monitor.lists[1]");
  EXPECT_EQ(errors.problems()[4].key, "monitor.typo_key");
  EXPECT_EQ(errors.problems()[4].what, "unknown key");
  EXPECT_EQ(errors.problems()[5].key, "absent");
}

TEST(Config, OptionalValuesUseTheStatedDefaultButStillCheckType) {
  Errors errors;
  Reader r(YAML::Load("{a: 2, b: hello}"), "x", errors);
  EXPECT_EQ(r.number_or("a", 9.0), 2.0);
  EXPECT_EQ(r.number_or("missing", 9.0), 9.0);
  EXPECT_TRUE(errors.empty());
  r.number_or("b", 1.0);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors.problems()[0].key, "x.b");
}

TEST(Config, SyntaxErrorNamesLineAndColumn) {
  const std::string path = ::testing::TempDir() + "/bad_config.yaml";
  std::ofstream(path) << "a: 1\nb: [1, 2\n";
  Errors errors;
  EXPECT_FALSE(load_yaml_file(path, errors));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors.problems()[0].what.find("line"), std::string::npos);
}

TEST(Config, MissingFileIsAProblem) {
  Errors errors;
  EXPECT_FALSE(load_yaml_file("/nonexistent/x.yaml", errors));
  EXPECT_EQ(errors.size(), 1u);
}

TEST(Config, ConfigErrorListsEveryProblem) {
  Errors errors;
  errors.add("a.b", "missing");
  errors.add("c", "must be > 0");
  const ConfigError e("f.yaml", errors);
  const std::string what = e.what();
  EXPECT_NE(what.find("f.yaml: a.b: missing"), std::string::npos);
  EXPECT_NE(what.find("f.yaml: c: must be > 0"), std::string::npos);
  EXPECT_NE(what.find("2 problems"), std::string::npos);
}

}  // namespace
}  // namespace ssm::config
