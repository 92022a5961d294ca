// rastrum run-gl over a real GLUT program (RASTRUM_TEAPOT_PATH, built against rastrum's GL,
// GLU and GLUT): the frames it lists are PNG files of the window's size, a run is
// reproducible to the byte, and an event script reaches the program's keyboard callback.
#include <string>

#include "cli/cli_runner.hpp"
#include "rastrum/io/png.hpp"

namespace rastrum_cli_test {
namespace {

const std::string kTeapot = RASTRUM_TEAPOT_PATH;

class RunGlGlut : public CliTest {};

TEST_F(RunGlGlut, ListsTheFramesItWroteAsPngFiles) {
  const Outcome r = run_program("run-gl " + shell_quote(kTeapot) +
                                " --frames 3 --write 0,2 --step-ms 250 -o teapot-%02d.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "teapot-00.png\nteapot-02.png\n");
  for (const char* name : {"teapot-00.png", "teapot-02.png"}) {
    auto image = rastrum::io::read_png(path(name).string());
    ASSERT_TRUE(image.ok()) << name;
    EXPECT_EQ(image->width(), 320);
    EXPECT_EQ(image->height(), 240);
    // The background, the floor and the lit teapot: far more than one colour.
    const rastrum::Rgba8 corner = image->at(0, image->height() - 1);
    int differing = 0;
    for (const rastrum::Rgba8& p : image->pixels())
      differing += p == corner ? 0 : 1;
    EXPECT_GT(differing, 320 * 240 / 4) << name;
  }
  // The teapot turned between the frames.
  EXPECT_NE(read_text(path("teapot-00.png")), read_text(path("teapot-02.png")));
}

TEST_F(RunGlGlut, RunsAreReproducibleForAnyThreadCount) {
  ASSERT_EQ(run_program("run-gl " + shell_quote(kTeapot) +
                        " --frames 2 --write last --threads 1 -o one-%d.png")
                .status,
            0);
  ASSERT_EQ(run_program("run-gl " + shell_quote(kTeapot) +
                        " --frames 2 --write last --threads 3 -o three-%d.png")
                .status,
            0);
  EXPECT_EQ(read_text(path("one-1.png")), read_text(path("three-1.png")));
}

TEST_F(RunGlGlut, EventsReachTheProgram) {
  write_text(path("events.txt"), "frame 0 key w\n");
  ASSERT_EQ(
      run_program("run-gl " + shell_quote(kTeapot) + " --frames 2 --write last -o solid-%d.png")
          .status,
      0);
  const Outcome r = run_program("run-gl " + shell_quote(kTeapot) +
                                " --frames 2 --write last --events events.txt -o wire-%d.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "wire-1.png\n");
  EXPECT_NE(read_text(path("solid-1.png")), read_text(path("wire-1.png")));
}

}  // namespace
}  // namespace rastrum_cli_test
