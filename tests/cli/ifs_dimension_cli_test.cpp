// rastrum ifs dimension, run as a user would: the similarity dimension against closed
// forms, the box-counting estimate near it, "none" for maps that are not similarities,
// the same output for any thread count, and invalid input refused with status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "cli/cli_runner.hpp"

namespace {

using rastrum_cli_test::CliTest;
using rastrum_cli_test::write_text;

struct Estimate {
  double dimension = -1;
  int min_box = 0, max_box = 0;
};

// The number after the "box-counting dimension:" label and the fitted sizes.
Estimate box_estimate(const std::string& out) {
  Estimate e;
  const auto at = out.find("box-counting dimension: ");
  if (at == std::string::npos) return e;
  std::sscanf(out.c_str() + at, "box-counting dimension: %lf (fit over box sizes %d to %d",
              &e.dimension, &e.min_box, &e.max_box);
  return e;
}

double similarity_value(const std::string& out) {
  double d = -1;
  std::sscanf(out.c_str(), "similarity dimension: %lf", &d);
  return d;
}

class IfsDimensionCli : public CliTest {};

TEST_F(IfsDimensionCli, SierpinskiPreset) {
  const auto r = run_program("ifs dimension sierpinski --size 512");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "similarity dimension: 1.58496250072116");
  const Estimate e = box_estimate(r.out);
  const double expected = std::log(3.0) / std::log(2.0);
  EXPECT_NEAR(e.dimension, expected, 0.03 * expected) << r.out;
  EXPECT_GE(e.min_box, 2);
  EXPECT_GT(e.max_box, e.min_box);
  EXPECT_LE(e.max_box, 512 / 4);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(IfsDimensionCli, KochPresetAndTheSameOutputForAnyThreadCount) {
  const auto one = run_program("ifs dimension koch --size 512 --threads 1");
  const auto many = run_program("ifs dimension koch --size 512 --threads 3");
  ASSERT_EQ(one.status, 0) << one.err;
  EXPECT_EQ(one.out, many.out);
  EXPECT_NEAR(similarity_value(one.out), std::log(4.0) / std::log(3.0), 1e-13);
  EXPECT_NEAR(box_estimate(one.out).dimension, std::log(4.0) / std::log(3.0), 0.1) << one.out;
}

TEST_F(IfsDimensionCli, UnequalRatiosFromAFile) {
  // Ratios 1/2, 1/4, 1/4: x = 2^-D solves x + 2 x^2 = 1, so D = 1.
  write_text(path("unequal.json"), R"({"maps": [
      {"matrix": [0.5, 0, 0, 0, 0.5, 0]},
      {"matrix": [0, -0.25, 0.75, 0.25, 0, 0]},
      {"matrix": [0.25, 0, 0.75, 0, -0.25, 1]}]})");
  const auto r = run_program("ifs dimension unequal.json --size 256");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(similarity_value(r.out), 1.0, 1e-12) << r.out;
  EXPECT_NE(r.out.find("box-counting dimension: "), std::string::npos);
}

TEST_F(IfsDimensionCli, MapsThatAreNotSimilarities) {
  const auto r = run_program("ifs dimension fern --size 256");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')),
            "similarity dimension: none (map 0 is not a similarity)");
  const Estimate e = box_estimate(r.out);
  EXPECT_GT(e.dimension, 1.0);
  EXPECT_LT(e.dimension, 2.0);
}

TEST_F(IfsDimensionCli, RefusesInvalidInput) {
  for (const char* args :
       {"ifs dimension", "ifs dimension no-such-preset", "ifs dimension koch --size 10",
        "ifs dimension koch --method nonsense", "ifs dimension missing.json"}) {
    const auto r = run_program(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_TRUE(r.out.empty()) << args << ": " << r.out;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": " << r.err;
  }
  write_text(path("expanding.json"), R"({"maps": [{"matrix": [2, 0, 0, 0, 2, 0]}]})");
  EXPECT_EQ(run_program("ifs dimension expanding.json").status, 2);
  const auto help = run_program("ifs dimension --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("similarity dimension"), std::string::npos);
}

}  // namespace
