// rastrum clip-line as a user runs it: output format, direction, rejection, the two
// algorithms, and one-line errors with exit status 2.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.hpp"

namespace {

using namespace rastrum_cli_test;

// Runs `rastrum clip-line ARGS` (ARGS are passed through the shell unquoted: tests use
// only plain words).
class ClipLineCli : public CliTest {
 protected:
  Outcome clip_line(const std::string& args) { return run_program("clip-line " + args); }
};

bool one_line(const std::string& s) {
  return !s.empty() && s.find('\n') == s.size() - 1;
}

TEST_F(ClipLineCli, PrintsTheVisiblePartInTheSegmentsDirection) {
  for (const char* algorithm : {"cohen-sutherland", "liang-barsky"}) {
    const std::string a = std::string("--algorithm ") + algorithm + " ";
    Outcome r = clip_line(a + "--window 0,0,10,10 -5,5,15,5");
    EXPECT_EQ(r.status, 0);
    EXPECT_EQ(r.out, "0 5 10 5\n");
    EXPECT_EQ(r.err, "");
    EXPECT_EQ(clip_line(a + "--window 0,0,10,10 15,5,-5,5").out, "10 5 0 5\n");
    // %.17g round-trips every double.
    EXPECT_EQ(clip_line(a + "--window 0,0,1,1 0.1,0.2,0.3,0.7").out,
              "0.10000000000000001 0.20000000000000001 0.29999999999999999 "
              "0.69999999999999996\n");
    EXPECT_EQ(clip_line(a + "--window 0,0,10,10 11,0,20,20").out, "rejected\n");
    // Touching a corner, and a point on the boundary: visible, one point twice.
    EXPECT_EQ(clip_line(a + "--window 0,0,10,10 -1,9,1,11").out, "0 10 0 10\n");
    EXPECT_EQ(clip_line(a + "--window 0,0,10,10 10,3,10,3").out, "10 3 10 3\n");
    EXPECT_EQ(clip_line(a + "--window 0,0,10,10 10.5,3,10.5,3").out, "rejected\n");
    EXPECT_EQ(clip_line(a + "--window=-2,-2,-1,-1 -- -3,-3,0,0").out, "-2 -2 -1 -1\n");
  }
}

TEST_F(ClipLineCli, DefaultsToCohenSutherland) {
  const Outcome r = clip_line("--window 0,0,10,10 -2,14,5,5");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, clip_line("--algorithm cohen-sutherland --window 0,0,10,10 -2,14,5,5").out);
}

TEST_F(ClipLineCli, InvalidInputIsOneLineAndStatusTwo) {
  for (const char* args :
       {"--window 0,0,10,10 nan,0,1,1", "--window 0,0,10,10 inf,0,1,1", "--window 0,0,10,10 1,2,3",
        "--window 0,0,10,10 1,2,3,4,5", "--window 0,0,10,10 1,2,x,4", "--window 0,0,10 1,2,3,4",
        "--window 5,0,1,10 1,2,3,4", "--window 0,5,10,1 1,2,3,4", "--window 0,0,1e999,1 1,2,3,4",
        "--algorithm cyrus-beck --window 0,0,1,1 1,2,3,4", "--window 0,0,1,1", "1,2,3,4",
        "--window 0,0,1,1 1,2,3,4 5,6,7,8"}) {
    const Outcome r = clip_line(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_TRUE(one_line(r.err)) << args << ": " << r.err;
  }
}

TEST_F(ClipLineCli, Help) {
  const Outcome r = clip_line("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("liang-barsky"), std::string::npos);
  EXPECT_NE(r.out.find("rejected"), std::string::npos);
}

}  // namespace
