// The rastrum program as a user runs it: exit statuses, one-line messages, files written
// or left alone, '-' for standard input and output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/scene/showcase.hpp"

namespace {

namespace fs = std::filesystem;

using namespace rastrum_cli_test;

constexpr const char* kScene = R"({"canvas": {"width": 8, "height": 4, "background": "#000000"},
  "shapes": [{"type": "line", "from": [0, 0], "to": [7, 0], "color": "#ff0000"}]})";
constexpr const char* kBadScene = R"({"canvas": {"width": 8, "height": 4},
  "shapes": [{"type": "line", "from": [0, 0], "to": [7, 0], "colour": "#ff0000"}]})";

class Cli : public rastrum_cli_test::CliTest {
 protected:
  Outcome run(const std::string& args, const std::string& redirect = "") {
    return run_program(args, redirect);
  }
};

std::size_t count_lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

rastrum::Image decode(const std::string& bytes) {
  std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
  auto image = rastrum::io::decode_png(data);
  EXPECT_TRUE(image.ok()) << (image ? "" : image.error().message);
  return image ? std::move(*image) : rastrum::Image{};
}

// The 8 x 4 test scene: a red line along the bottom row, black elsewhere.
void expect_test_scene(const rastrum::Image& image) {
  ASSERT_EQ(image.width(), 8);
  ASSERT_EQ(image.height(), 4);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(image.at(i, 0), (rastrum::Rgba8{255, 0, 0, 255})) << i;
    EXPECT_EQ(image.at(i, 3), (rastrum::Rgba8{0, 0, 0, 255})) << i;
  }
}

TEST_F(Cli, ProgramHelp) {
  const Outcome r = run("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("render"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");
}

TEST_F(Cli, RenderHelp) {
  const Outcome r = run("render --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--output"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("showcase"), std::string::npos) << r.out;
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(Cli, Version) {
  const Outcome r = run("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_FALSE(r.out.empty());
}

TEST_F(Cli, UsageErrorsExitTwoWithOneLine) {
  for (const char* args :
       {"", "frobnicate", "render --frobnicate", "render a.json b.json", "render -o"}) {
    const Outcome r = run(args);
    EXPECT_EQ(r.status, 2) << args;
    EXPECT_EQ(count_lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("rastrum: ", 0), 0u) << r.err;
    EXPECT_EQ(r.out, "") << args;
  }
}

TEST_F(Cli, RendersASceneFile) {
  write_text(path("scene.json"), kScene);
  const Outcome r = run("render scene.json -o out.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "");
  expect_test_scene(decode(read_text(path("out.png"))));
}

TEST_F(Cli, DefaultOutputReplacesTheJsonExtension) {
  fs::create_directories(path("sub"));
  write_text(path("sub/my.scene.json"), kScene);
  write_text(path("noext"), kScene);
  EXPECT_EQ(run("render sub/my.scene.json").status, 0);
  expect_test_scene(decode(read_text(path("sub/my.scene.png"))));
  EXPECT_EQ(run("render noext").status, 0);
  expect_test_scene(decode(read_text(path("noext.png"))));
  EXPECT_EQ(files(), (std::vector<std::string>{"noext", "noext.png", "sub"}));
}

TEST_F(Cli, ShowcaseWhenNoSceneIsGiven) {
  const Outcome r = run("render");
  EXPECT_EQ(r.status, 0) << r.err;
  const rastrum::Image image = decode(read_text(path("showcase.png")));
  EXPECT_EQ(image.width(), rastrum::scene::kShowcaseWidth);
  EXPECT_EQ(image.height(), rastrum::scene::kShowcaseHeight);
  EXPECT_EQ(run("render -o poster.png").status, 0);
  EXPECT_EQ(read_text(path("poster.png")), read_text(path("showcase.png")));
}

TEST_F(Cli, InvalidSceneExitsTwoAndLeavesTheOutputAlone) {
  write_text(path("bad.json"), kBadScene);
  write_text(path("bad.png"), "keep me");
  const Outcome r = run("render bad.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "bad.json: shapes[0]: unknown key \"colour\" (did you mean \"color\"?)\n");
  EXPECT_EQ(read_text(path("bad.png")), "keep me");
  const Outcome explicit_output = run("render bad.json -o bad.png");
  EXPECT_EQ(explicit_output.status, 2);
  EXPECT_EQ(read_text(path("bad.png")), "keep me");
  EXPECT_EQ(files(), (std::vector<std::string>{"bad.json", "bad.png"}));
}

TEST_F(Cli, HugeCanvasIsAnInputError) {
  write_text(path("huge.json"), R"({"canvas": {"width": 1000000, "height": 1000000}})");
  const Outcome r = run("render huge.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "huge.json: canvas.width: 1000000 is out of range (1..16384)\n");
  EXPECT_EQ(files(), std::vector<std::string>{"huge.json"});
}

TEST_F(Cli, TruncatedJsonIsAnInputError) {
  write_text(path("cut.json"), std::string(kScene).substr(0, 40));
  const Outcome r = run("render cut.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("cut.json: line 1, column ", 0), 0u) << r.err;
}

TEST_F(Cli, MissingSceneFileIsAnInputError) {
  const Outcome r = run("render nothere.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "nothere.json: no such file\n");
  EXPECT_EQ(files(), std::vector<std::string>{});
}

TEST_F(Cli, UnwritableOutputExitsOne) {
  write_text(path("scene.json"), kScene);
  const Outcome r = run("render scene.json -o no/such/dir/out.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(count_lines(r.err), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("rastrum: cannot write no/such/dir/out.png", 0), 0u) << r.err;
}

TEST_F(Cli, SceneFromStandardInput) {
  write_text(path("scene.json"), kScene);
  const Outcome r = run("render - -o out.png", "< scene.json");
  EXPECT_EQ(r.status, 0) << r.err;
  expect_test_scene(decode(read_text(path("out.png"))));
}

TEST_F(Cli, StandardInputToStandardOutputByDefault) {
  write_text(path("scene.json"), kScene);
  const Outcome r = run("render -", "< scene.json");
  EXPECT_EQ(r.status, 0) << r.err;
  expect_test_scene(decode(r.out));
  EXPECT_EQ(files(), std::vector<std::string>{"scene.json"});
}

TEST_F(Cli, ImageToStandardOutput) {
  write_text(path("scene.json"), kScene);
  const Outcome r = run("render scene.json -o -");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, 4), "\x89PNG");
  expect_test_scene(decode(r.out));
  EXPECT_EQ(files(), std::vector<std::string>{"scene.json"});
}

TEST_F(Cli, RefusesToWritePngToATerminal) {
  // util-linux `script` (Debian's bsdutils, installed by scripts/install-deps.sh) gives
  // the program a terminal as standard output.
  ASSERT_EQ(std::system("command -v script >/dev/null 2>&1"), 0) << "script(1) is missing";
  write_text(path("scene.json"), kScene);
  const std::string inner = shell_quote(kBinary) + " render scene.json -o -";
  const std::string cmd = "cd " + shell_quote(dir_.string()) + " && script -qec " +
                          shell_quote(inner) + " /dev/null >/dev/null 2>&1";
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  EXPECT_EQ(files(), std::vector<std::string>{"scene.json"});
}

TEST_F(Cli, ErrorsFromStandardInputNameIt) {
  write_text(path("bad.json"), kBadScene);
  const Outcome r = run("render - -o out.png", "< bad.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "<stdin>: shapes[0]: unknown key \"colour\" (did you mean \"color\"?)\n");
  EXPECT_EQ(r.out, "");
  EXPECT_FALSE(fs::exists(path("out.png")));
}

TEST_F(Cli, EmptyStandardInputIsAnInputError) {
  const Outcome r = run("render - -o out.png", "< /dev/null");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "<stdin>: empty input: expected a JSON scene object\n");
}

}  // namespace

TEST_F(Cli, ThreeDSceneIsTheSameBytesForAnyThreadCount) {
  write_text(path("lit.json"), R"({"canvas": {"width": 96, "height": 64},
    "shapes": [{"type": "scene3d", "camera": {"eye": [0, 1, 4]},
                "nodes": [{"mesh": {"shape": "teapot", "size": 1}}]}]})");
  std::vector<std::string> bytes;
  for (const char* n : {"1", "2", "3"}) {
    const std::string out = std::string("lit-") + n + ".png";
    const Outcome r = run_program("render lit.json -o " + out + " --threads " + n);
    ASSERT_EQ(r.status, 0) << r.err;
    bytes.push_back(read_text(path(out)));
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[0], bytes[2]);
  const Outcome bad = run_program("render lit.json --threads -2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--threads"), std::string::npos) << bad.err;
}
