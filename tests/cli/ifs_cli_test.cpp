// rastrum ifs: presets and files render, options work, the bytes do not depend on the
// thread count, and invalid input fails with status 2 and one line.
#include <gtest/gtest.h>

#include "cli/cli_runner.hpp"
#include "rastrum/io/png.hpp"

namespace {

using rastrum_cli_test::CliTest;
using rastrum_cli_test::read_text;
using rastrum_cli_test::write_text;

int painted(const rastrum::Image& image) {
  int n = 0;
  for (rastrum::Rgba8 p : image.pixels())
    n += p.a > 0 ? 1 : 0;
  return n;
}

TEST_F(CliTest, PresetRendersToItsName) {
  const auto r = run_program("ifs fern --size 128x96 --points 50000");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto image = rastrum::io::read_png(path("fern.png").string());
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width(), 128);
  EXPECT_EQ(image->height(), 96);
  EXPECT_GT(painted(*image), 500);
}

TEST_F(CliTest, SameBytesForEveryThreadCount) {
  ASSERT_EQ(run_program("ifs dragon --size 200x200 --points 2500000 --threads 1 -o a.png").status,
            0);
  ASSERT_EQ(run_program("ifs dragon --size 200x200 --points 2500000 --threads 3 -o b.png").status,
            0);
  EXPECT_EQ(read_text(path("a.png")), read_text(path("b.png")));
  ASSERT_EQ(run_program("ifs dragon --size 200x200 --points 2500000 --seed 5 -o c.png").status, 0);
  EXPECT_NE(read_text(path("a.png")), read_text(path("c.png")));
}

TEST_F(CliTest, FileWithMapsAndDeterministicMethod) {
  write_text(path("tri.json"),
             R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0]}, {"matrix": [0.5,0,0.5,0,0.5,0]},
                 {"matrix": [0.5,0,0.25,0,0.5,0.5]}], "color": "#ff0000"})");
  const auto r = run_program("ifs tri.json --method deterministic --size 64x64");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto image = rastrum::io::read_png(path("tri.png").string());
  ASSERT_TRUE(image.ok());
  int red = 0;
  for (rastrum::Rgba8 p : image->pixels())
    red += p == rastrum::Rgba8{255, 0, 0, 255} ? 1 : 0;
  EXPECT_GT(red, 200);
  EXPECT_EQ(red, painted(*image));
}

TEST_F(CliTest, CondensationFilesDefaultToTheDeterministicMethod) {
  write_text(path("grow.json"),
             R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0]}],
                 "condensation": [{"type": "polygon", "points": [[0.5,0.5],[1,0.5],[1,1],[0.5,1]]}]})");
  const auto r = run_program("ifs grow.json --size 64x64 -o grow.png");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto image = rastrum::io::read_png(path("grow.png").string());
  ASSERT_TRUE(image.ok());
  EXPECT_GT(painted(*image), 900);
  const auto chaos = run_program("ifs grow.json --method chaos --size 64x64 -o chaos.png");
  EXPECT_EQ(chaos.status, 2);
  EXPECT_EQ(chaos.err, "rastrum ifs: condensation sets need the deterministic method\n");
}

TEST_F(CliTest, LogDensityAndSupersampleAndStdout) {
  const auto r = run_program("ifs sierpinski --size 64x64 --log-density --supersample 2 -o -");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto image = rastrum::io::decode_png(std::vector<std::uint8_t>(r.out.begin(), r.out.end()));
  ASSERT_TRUE(image.ok());
  bool partial = false;
  for (rastrum::Rgba8 p : image->pixels())
    partial = partial || (p.a > 0 && p.a < 255);
  EXPECT_TRUE(partial);
}

TEST_F(CliTest, InvalidInputIsOneLineAndStatusTwo) {
  write_text(path("bad.json"),
             R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0]}, {"matrix": [1.5,0,0,0,0.5,0]}]})");
  for (const std::string& args :
       {std::string("ifs bad.json"), std::string("ifs nonesuch"),
        std::string("ifs fern --size 0x10"), std::string("ifs fern --method magic"),
        std::string("ifs fern --supersample 5"), std::string("ifs"),
        std::string("ifs fern --method deterministic --log-density")}) {
    const auto r = run_program(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
  const auto r = run_program("ifs bad.json");
  EXPECT_EQ(r.err,
            "rastrum ifs: bad.json: maps[1].matrix: not contractive: it stretches distances by up "
            "to 1.5\n");
  EXPECT_EQ(files(), (std::vector<std::string>{"bad.json"}));
}

}  // namespace
