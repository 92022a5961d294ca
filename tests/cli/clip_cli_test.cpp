// `rastrum clip` as a user runs it: WKT in and out, @FILE and '-' arguments, exit statuses
// and one-line messages naming the option at fault.
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_runner.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/wkt.hpp"

namespace {

using namespace rastrum_cli_test;

class ClipCli : public CliTest {
 protected:
  // Runs `rastrum clip ARGS`.
  Outcome run(const std::string& args, const std::string& redirect = "") {
    return run_program("clip " + args, redirect);
  }
  void write(const std::string& name, const std::string& text) { write_text(path(name), text); }
};

constexpr const char* kSquare = "POLYGON ((0 0, 10 0, 10 10, 0 10, 0 0))";
constexpr const char* kU = "POLYGON ((2 -1, 8 -1, 8 6, 6 6, 6 2, 4 2, 4 6, 2 6, 2 -1))";

TEST_F(ClipCli, SutherlandHodgmanIsTheDefault) {
  const std::string args = std::string("--subject ") + shell_quote(kU) + " --window " +
                           shell_quote("POLYGON ((0 3, 10 3, 10 10, 0 10, 0 3))");
  const Outcome r = run(args);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  // One ring, the two arms joined by a zero-width edge along y = 3.
  EXPECT_EQ(r.out, "POLYGON ((6 3, 4 3, 4 6, 2 6, 2 3, 8 3, 8 6, 6 6, 6 3))\n");
  EXPECT_EQ(run("--algorithm sutherland-hodgman " + args).out, r.out);
}

TEST_F(ClipCli, PrintsWhatTheLibraryComputesAtFullPrecision) {
  const std::string subject =
      "POLYGON ((-6 16, 4.5714285714285712 -5.1428571428571432, 12.5 "
      "6.75, -6 16))";
  const Outcome r = run("--subject " + shell_quote(subject) + " --window " + shell_quote(kSquare));
  ASSERT_EQ(r.status, 0) << r.err;
  auto s = rastrum::geometry::parse_wkt(subject);
  auto w = rastrum::geometry::parse_wkt(kSquare);
  ASSERT_TRUE(s.ok() && w.ok());
  auto expected = rastrum::geometry::clip_sutherland_hodgman(*s, (*w)[0].shell);
  ASSERT_TRUE(expected.ok());
  EXPECT_EQ(r.out, rastrum::geometry::to_wkt(*expected) + "\n");
  auto printed = rastrum::geometry::parse_wkt(r.out);
  ASSERT_TRUE(printed.ok()) << printed.error().message;
  EXPECT_EQ(*printed, *expected);  // %.17g round-trips
  EXPECT_EQ((*printed)[0].shell.size(), 7u);
}

TEST_F(ClipCli, EmptyResults) {
  const Outcome r = run("--subject " + shell_quote("POLYGON ((20 20, 30 20, 30 30, 20 20))") +
                        " --window " + shell_quote(kSquare));
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out, "POLYGON EMPTY\n");
  const Outcome empty = run("--subject 'MULTIPOLYGON EMPTY' --window " + shell_quote(kSquare));
  EXPECT_EQ(empty.status, 0);
  EXPECT_EQ(empty.out, "POLYGON EMPTY\n");
}

TEST_F(ClipCli, SeveralSubjectPolygonsGiveAMultiPolygon) {
  const Outcome r =
      run("--subject " +
          shell_quote("MULTIPOLYGON (((-1 -1, 2 -1, 2 2, -1 -1)), ((8 8, 12 8, 12 12, 8 8)))") +
          " --window " + shell_quote(kSquare));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("MULTIPOLYGON (((", 0), 0u) << r.out;
}

TEST_F(ClipCli, FilesAndStandardInput) {
  write("subject.wkt", kU);
  write("window.wkt", "POLYGON ((0 3, 10 3, 10 10, 0 10, 0 3))\n");
  const Outcome files = run("--subject @subject.wkt --window @window.wkt");
  EXPECT_EQ(files.status, 0) << files.err;
  EXPECT_EQ(files.out, "POLYGON ((6 3, 4 3, 4 6, 2 6, 2 3, 8 3, 8 6, 6 6, 6 3))\n");
  const Outcome piped = run("--subject - --window @window.wkt", "< subject.wkt");
  EXPECT_EQ(piped.status, 0) << piped.err;
  EXPECT_EQ(piped.out, files.out);
  const Outcome both = run("--subject - --window -", "< subject.wkt");
  EXPECT_EQ(both.status, 2);
  EXPECT_EQ(both.err,
            "rastrum: clip: only one of --subject and --window can read standard input\n");
  const Outcome missing = run("--subject @nothing.wkt --window @window.wkt");
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(missing.err, "--subject: cannot read nothing.wkt\n");
}

TEST_F(ClipCli, InvalidInputExitsTwoWithOneLineNamingTheOption) {
  struct Case {
    std::string args, err;
  };
  const Case cases[] = {
      {"--subject 'POLYGON ((0 0, 1 0, 1 1 0 0))' --window " + shell_quote(kSquare),
       "--subject: WKT: expected ',' or ')' (x y only: Z and M coordinates are not supported) "
       "at offset 24\n"},
      {"--subject " + shell_quote(kSquare) + " --window 'POLYGON ((0 0, 1 0, 1 1, 0 0)'",
       "--window: WKT: expected ',' or ')', found the end of input at offset 29\n"},
      {"--subject " + shell_quote(kSquare) +
           " --window 'POLYGON ((0 0, 2 0, 2 1, 1 1, 1 2, 0 2, 0 0))'",
       "--window: not convex (it turns the other way at its vertex 3)\n"},
      {"--subject " + shell_quote(kSquare) + " --window 'POLYGON ((0 0, 1 1, 2 2, 0 0))'",
       "--window: has no area (fewer than 3 vertices off one line)\n"},
      {"--subject " + shell_quote(kSquare) + " --window 'POLYGON EMPTY'",
       "--window: Sutherland-Hodgman needs one convex polygon without holes (use --algorithm "
       "weiler-atherton for others)\n"},
      {"--subject " + shell_quote(kSquare) +
           " --window 'POLYGON ((0 0, 9 0, 9 9, 0 0), (1 0.5, 2 0.5, 2 1, 1 0.5))'",
       "--window: Sutherland-Hodgman needs one convex polygon without holes (use --algorithm "
       "weiler-atherton for others)\n"},
  };
  for (const Case& c : cases) {
    const Outcome r = run(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.err, c.err) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

TEST_F(ClipCli, UsageErrors) {
  for (const char* args : {"", "--subject 'POLYGON EMPTY'", "--window 'POLYGON EMPTY'",
                           "--algorithm cohen-sutherland --subject 'POLYGON EMPTY' --window "
                           "'POLYGON EMPTY'"}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(r.err.rfind("rastrum: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

TEST_F(ClipCli, Help) {
  const Outcome r = run("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* word :
       {"--algorithm", "sutherland-hodgman", "weiler-atherton", "--subject", "--window", "@FILE"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

// Weiler-Atherton's result (or its error) is passed through as it is.
TEST_F(ClipCli, WeilerAthertonIsPassedThrough) {
  const std::string window = "POLYGON ((0 0, 2 0, 2 1, 1 1, 1 2, 0 2, 0 0))";
  const std::string subject = "POLYGON ((0 0, 2 0, 2 2, 0 2, 0 0))";
  const Outcome r = run("--algorithm weiler-atherton --subject " + shell_quote(subject) +
                        " --window " + shell_quote(window));
  auto s = rastrum::geometry::parse_wkt(subject);
  auto w = rastrum::geometry::parse_wkt(window);
  ASSERT_TRUE(s.ok() && w.ok());
  auto expected = rastrum::geometry::clip_weiler_atherton(*s, *w);
  if (expected.ok()) {
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, rastrum::geometry::to_wkt(*expected) + "\n");
  } else {
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(expected.error().message), std::string::npos) << r.err;
  }
}

}  // namespace
