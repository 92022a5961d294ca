// rastrum render --frames / --time: numbered PNGs, animated images, frame independence and
// the usage errors.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli/cli_runner.hpp"
#include "rastrum/io/animation.hpp"
#include "rastrum/io/png.hpp"

namespace {

using rastrum_cli_test::read_text;
using rastrum_cli_test::write_text;

class RenderFrames : public rastrum_cli_test::CliTest {
 protected:
  void SetUp() override {
    CliTest::SetUp();
    // A cube that slides from x = -1 to x = 1 in one second, at 4 frames a second.
    write_text(path("slide.json"), R"({
      "canvas": {"width": 32, "height": 24, "background": "#000000"},
      "animation": {"fps": 4},
      "shapes": [{"type": "scene3d", "lights": [],
        "camera": {"projection": "orthographic", "left": -2, "right": 2, "bottom": -1.5,
                   "top": 1.5},
        "nodes": [{"name": "box", "color": "#ffcc00", "mesh": {"shape": "cube"}}],
        "animations": [{"channels": [{"node": "box", "path": "translation",
          "keys": [{"time": 0, "value": [-1, 0, 0]}, {"time": 1, "value": [1, 0, 0]}]}]}]}]})");
  }
  rastrum_cli_test::Outcome run(const std::string& args) { return run_program(args); }
  rastrum::Image png(const std::string& name) {
    const std::string bytes = read_text(path(name));
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    auto image = rastrum::io::decode_png(data);
    EXPECT_TRUE(image.ok()) << name;
    return image ? std::move(*image) : rastrum::Image{};
  }
};

TEST_F(RenderFrames, FrameCount) {
  auto r = run("render slide.json --frame-count");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "4\n");
  r = run("render slide.json --frame-count --fps 10");
  EXPECT_EQ(r.out, "10\n");
}

// Frames of a range equal the same frames rendered one by one, and they differ.
TEST_F(RenderFrames, NumberedFramesAreIndependent) {
  auto r = run("render slide.json --frames all -o f_%03d.png --threads 3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"f_000.png", "f_001.png", "f_002.png", "f_003.png",
                                               "slide.json"}));
  for (int k = 0; k < 4; ++k) {
    const std::string alone = "alone_" + std::to_string(k) + ".png";
    r = run("render slide.json --threads 1 --frames " + std::to_string(k) + " -o " + alone);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(read_text(path(alone)), read_text(path("f_00" + std::to_string(k) + ".png"))) << k;
  }
  EXPECT_FALSE(png("f_000.png") == png("f_002.png"));
  // --time picks the frames whose times lie in the range: 0.25 and 0.5 s are frames 1, 2.
  r = run("render slide.json --time 0.2-0.6 -o t_%d.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(path("t_1.png")), read_text(path("f_001.png")));
  EXPECT_EQ(read_text(path("t_2.png")), read_text(path("f_002.png")));
  // One time, on a frame: the frame.
  r = run("render slide.json --time 0.5 -o half.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_text(path("half.png")), read_text(path("f_002.png")));
}

TEST_F(RenderFrames, DefaultNamesSitBesideTheScene) {
  auto r = run("render slide.json --frames 1-2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(files(), (std::vector<std::string>{"slide.json", "slide_0001.png", "slide_0002.png"}));
}

// An animated WebP holds the frames exactly (lossless); a GIF holds them too when they
// have few colours, as these do.
TEST_F(RenderFrames, AnimatedImages) {
  ASSERT_EQ(run("render slide.json --frames all -o f_%d.png").status, 0);
  for (const char* name : {"film.webp", "film.gif"}) {
    auto r = run(std::string("render slide.json --frames all -o ") + name);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string bytes = read_text(path(name));
    std::vector<std::uint8_t> data(bytes.begin(), bytes.end());
    auto frames = rastrum::io::decode_animation(data);
    ASSERT_TRUE(frames.ok()) << frames.error().message;
    ASSERT_EQ(frames->size(), 4u) << name;
    for (int k = 0; k < 4; ++k)
      EXPECT_TRUE((*frames)[std::size_t(k)] == png("f_" + std::to_string(k) + ".png"))
          << name << " frame " << k;
  }
}

TEST_F(RenderFrames, UsageErrors) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--frames 3-1", "rastrum: --frames 3-1: expected A-B with 0 <= A <= B, A, or all"},
      {"--frames x", "rastrum: --frames x: expected A-B with 0 <= A <= B, A, or all"},
      {"--frames 0-2 -o frame.png",
       "rastrum: frame.png: a frame name needs exactly one %d (e.g. frame_%04d.png)"},
      {"--frames 0-2 -o f_%s.png",
       "rastrum: f_%s.png: expected %d or %0Nd (N at most 2 digits) in a frame name"},
      {"--time 2-1", "rastrum: --time 2-1: expected T0-T1 with 0 <= T0 <= T1, or T"},
      {"--time 0.3-0.4", "rastrum: --time 0.3-0.4: no frame in that range"},
      {"--frames 0-1 -o -", "rastrum: frames cannot go to standard output"},
  };
  for (const Case& c : cases) {
    auto r = run("render slide.json " + c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.err, c.message + "\n") << c.args;
  }
  auto r = run("render slide.json --frames 1 --time 1");
  EXPECT_EQ(r.status, 2);
  r = run("render --frames 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "rastrum: --frames and --time need a SCENE (the showcase is still)\n");
  EXPECT_EQ(files(), (std::vector<std::string>{"slide.json"}));  // nothing written
}

}  // namespace
