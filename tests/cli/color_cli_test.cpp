// rastrum color convert as a user runs it: values in and out (%.9g), the four-channel CMYK,
// blank lines, and one-line errors naming the line, with exit status 2.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.hpp"

namespace {

using namespace rastrum_cli_test;

class ColorCli : public CliTest {
 protected:
  // Runs `rastrum color convert --from FROM --to TO` with INPUT on standard input.
  Outcome convert(const std::string& from, const std::string& to, const std::string& input) {
    write_text(path("input.txt"), input);
    return run_program("color convert --from " + from + " --to " + to, "< input.txt");
  }
};

bool one_line(const std::string& s) {
  return !s.empty() && s.find('\n') == s.size() - 1;
}

TEST_F(ColorCli, ConvertsEachLine) {
  Outcome r = convert("srgb", "hsv", "0.2 0.4 0.6\n1 0 0\n");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "210 0.666666667 0.6\n0 1 1\n");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(convert("srgb", "cmyk", "0.8 0.5 0.2\n0 0 0\n").out, "0 0.3 0.6 0.2\n0 0 0 1\n");
  EXPECT_EQ(convert("cmyk", "srgb", "0 0.3 0.6 0.2\n").out, "0.8 0.5 0.2\n");
  EXPECT_EQ(convert("srgb", "yuv", "1 1 1\n").out, "1 0 0\n");
  // Lab of sRGB red with this library's D65 white; ~4e-3 from tables using 0.95047, 1.08883.
  EXPECT_EQ(convert("srgb", "lab", "1 0 0\n").out.substr(0, 6), "53.237");
  EXPECT_EQ(convert("lab", "xyz", "0 0 0\n").out, "0 0 0\n");
  // Blank lines are skipped; tabs and repeated blanks separate numbers.
  EXPECT_EQ(convert("srgb", "cmy", "\n  0.25\t0.5   1  \n\n").out, "0.75 0.5 0\n");
  EXPECT_EQ(convert("srgb", "cmy", "").out, "");
  // Extended range: srgb 1.2 is allowed.
  EXPECT_EQ(convert("srgb", "srgb", "1.2 -0.1 0.5\n").out, "1.2 -0.1 0.5\n");
  // Values below 1e-12 print as 0 (the hub's round-off), others as they are.
  EXPECT_EQ(convert("linear-rgb", "linear-rgb", "1e-13 -0 1e-11\n").out, "0 0 1e-11\n");
}

TEST_F(ColorCli, RoundTripsAtNineDigits) {
  const Outcome lab = convert("srgb", "lab", "0.1 0.7 0.3\n");
  ASSERT_EQ(lab.status, 0);
  const Outcome back = convert("lab", "srgb", lab.out);
  EXPECT_EQ(back.out, "0.1 0.7 0.3\n");
}

TEST_F(ColorCli, BadInputNamesTheLineAndExitsTwo) {
  struct Case {
    const char* from;
    const char* input;
    const char* line;
  };
  for (const Case& c :
       {Case{"srgb", "0 0\n", "line 1"}, Case{"srgb", "1 1 1\n0 0 0 0\n", "line 2"},
        Case{"srgb", "0.1 0.2 x\n", "line 1"}, Case{"srgb", "1 1 1\n\nnan 0 0\n", "line 3"},
        Case{"srgb", "inf 0 0\n", "line 1"}, Case{"srgb", "1e999 0 0\n", "line 1"},
        Case{"cmyk", "0 0 0\n", "line 1"}, Case{"srgb", "1,2,3\n", "line 1"}}) {
    const Outcome r = convert(c.from, "lab", c.input);
    EXPECT_EQ(r.status, 2) << c.input;
    EXPECT_TRUE(one_line(r.err)) << r.err;
    EXPECT_NE(r.err.find(c.line), std::string::npos) << r.err;
  }
  // Overlong lines are refused rather than buffered.
  const Outcome r = convert("srgb", "lab", "0.5 0.5 0.5\n" + std::string(5000, ' ') + "1 1 1\n");
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(one_line(r.err));
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
}

TEST_F(ColorCli, UnknownModelsAndMissingOptionsAreUsageErrors) {
  for (const char* args : {"color convert --from rgb --to lab", "color convert --from srgb",
                           "color convert --to lab", "color", "color frobnicate"}) {
    const Outcome r = run_program(args, "< /dev/null");
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_TRUE(one_line(r.err)) << args << ": " << r.err;
  }
  EXPECT_EQ(run_program("color convert --help").status, 0);
}

}  // namespace
