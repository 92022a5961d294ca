// rastrum run-gl: the GLUT variables come from the options, the loader finds rastrum's
// libraries, the frames the program wrote are listed, and the exit status is the
// program's. The program here is a small C one linked against librastrum-gl without a run
// path (RASTRUM_FRAME_WRITER_PATH).
#include <cstdlib>
#include <string>

#include "cli/cli_runner.hpp"

namespace rastrum_cli_test {
namespace {

const std::string kFrameWriter = RASTRUM_FRAME_WRITER_PATH;

class RunGl : public CliTest {};

TEST_F(RunGl, OptionsBecomeTheGlutVariablesAndFramesAreListed) {
  fs::create_directories(path("out"));
  write_text(path("events.txt"), "frame 0 key w\n");
  const Outcome r = run_program("run-gl " + shell_quote(kFrameWriter) +
                                " 0 --frames 3 --write last --step-ms 10 --threads 2"
                                " --events events.txt -o out/f-%02d.png");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("RASTRUM_GLUT_FRAMES=3\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RASTRUM_GLUT_WRITE=last\n"), std::string::npos);
  EXPECT_NE(r.out.find("RASTRUM_GLUT_OUTPUT=out/f-%02d.png\n"), std::string::npos);
  EXPECT_NE(r.out.find("RASTRUM_GLUT_STEP_MS=10\n"), std::string::npos);
  EXPECT_NE(r.out.find("RASTRUM_GLUT_THREADS=2\n"), std::string::npos);
  EXPECT_NE(r.out.find("RASTRUM_GLUT_EVENTS_FILE=" + path("events.txt").string() + "\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("arg 1=0\n"), std::string::npos);
  const std::string list = "out/f-00.png\nout/f-01.png\nout/f-02.png\n";
  ASSERT_GE(r.out.size(), list.size());
  EXPECT_EQ(r.out.substr(r.out.size() - list.size()), list);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(RunGl, DefaultsLeaveGlutToItsOwnAndListOnlyNewFrames) {
  write_text(path("frame-0007.png"), "an older file");
  write_text(path("frame-notes.txt"), "not a frame");
  const Outcome r = run_program("run-gl " + shell_quote(kFrameWriter));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("RASTRUM_GLUT_FRAMES=(unset)\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RASTRUM_GLUT_OUTPUT=frame-%04d.png\n"), std::string::npos);
  EXPECT_EQ(r.out.substr(r.out.rfind("(unset)\n") + 8).find("frame-0007"), std::string::npos);
  const std::string tail = "frame-0000.png\n";
  EXPECT_EQ(r.out.substr(r.out.size() - tail.size()), tail) << r.out;
}

TEST_F(RunGl, ExitStatusIsTheProgramsOwn) {
  EXPECT_EQ(run_program("run-gl " + shell_quote(kFrameWriter) + " 7").status, 7);
  EXPECT_EQ(run_program("run-gl " + shell_quote(kFrameWriter) + " 1").status, 1);
}

TEST_F(RunGl, ArgumentsStartingWithADashFollowTheSeparator) {
  const Outcome r =
      run_program("run-gl --frames 2 " + shell_quote(kFrameWriter) + " -- 4 -x --frames");
  EXPECT_EQ(r.status, 4) << r.err;
  EXPECT_NE(r.out.find("arg 2=-x\narg 3=--frames\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("RASTRUM_GLUT_FRAMES=2\n"), std::string::npos);
}

// Without run-gl the program does not even start: the loader needs LD_LIBRARY_PATH.
TEST_F(RunGl, TheProgramNeedsTheLibraryFolderThatRunGlProvides) {
  const std::string direct =
      "env -u LD_LIBRARY_PATH " + shell_quote(kFrameWriter) + " >/dev/null 2>&1";
  const int raw = std::system(direct.c_str());
  EXPECT_NE(WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, 0);
  EXPECT_EQ(run_program("run-gl " + shell_quote(kFrameWriter), "").status, 0);
}

TEST_F(RunGl, AProgramThatCannotRunGivesStatusTwoAndOneLine) {
  write_text(path("not-executable"), "#!/bin/sh\n");
  for (const std::string program : {"./missing-program", "./not-executable", "no-such-command-x"}) {
    const Outcome r = run_program("run-gl " + program);
    EXPECT_EQ(r.status, 2) << program;
    EXPECT_NE(r.err.find("cannot run"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
}

TEST_F(RunGl, BadOptionsGiveStatusTwo) {
  const std::string program = shell_quote(kFrameWriter);
  EXPECT_EQ(run_program("run-gl " + program + " --frames 0").status, 2);
  EXPECT_EQ(run_program("run-gl " + program + " --step-ms -1").status, 2);
  EXPECT_EQ(run_program("run-gl " + program + " --threads -3").status, 2);
  const Outcome r = run_program("run-gl " + program + " --events missing.txt");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.txt"), std::string::npos) << r.err;
  EXPECT_EQ(run_program("run-gl").status, 2);
}

}  // namespace
}  // namespace rastrum_cli_test
