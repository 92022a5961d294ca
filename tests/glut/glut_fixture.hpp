// A fresh GLUT for every test: its own output folder, no RASTRUM_GLUT_* variables left
// from another test, and glutExit afterwards.
#pragma once

#include <GL/freeglut.h>
#include <gtest/gtest.h>
#ifdef RASTRUM_GLUT_TEST_OVER_RASTRUM
#include <GL/rastrum.h>
#endif

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace rastrum_glut_test {

inline void clear_glut_environment() {
  for (const char* name :
       {"RASTRUM_GLUT_FRAMES", "RASTRUM_GLUT_WRITE", "RASTRUM_GLUT_OUTPUT", "RASTRUM_GLUT_STEP_MS",
        "RASTRUM_GLUT_EVENTS", "RASTRUM_GLUT_EVENTS_FILE", "RASTRUM_GLUT_THREADS"}) {
    unsetenv(name);
  }
}

// The current window's colour buffer, RGBA8 rows bottom to top.
inline std::vector<unsigned char> read_color_buffer(int width, int height) {
  glFinish();
  std::vector<unsigned char> rgba(std::size_t(width) * std::size_t(height) * 4);
#ifdef RASTRUM_GLUT_TEST_OVER_RASTRUM
  int buffer_width = 0, buffer_height = 0;
  const unsigned char* pixels =
      rastrumGetColorBuffer(rastrumGetCurrentContext(), &buffer_width, &buffer_height);
  EXPECT_EQ(buffer_width, width);
  EXPECT_EQ(buffer_height, height);
  if (pixels && buffer_width == width && buffer_height == height) {
    std::copy(pixels, pixels + rgba.size(), rgba.begin());
  }
#else
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
#endif
  return rgba;
}

class GlutTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // Mesa's rasterizer threads make forking unsafe: death tests run the binary afresh.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    clear_glut_environment();
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("rastrum-glut-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
            std::to_string(getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    output_pattern_ = (dir_ / "frame-%04d.png").string();
    setenv("RASTRUM_GLUT_OUTPUT", output_pattern_.c_str(), 1);
    setenv("RASTRUM_GLUT_WRITE", "none", 1);
  }
  void TearDown() override {
    glutExit();
    clear_glut_environment();
    std::filesystem::remove_all(dir_);
  }
  // glutInit with no arguments, then the main loop returns instead of exiting.
  void init() {
    int argc = 1;
    char name[] = "glut_tests";
    char* argv[] = {name, nullptr};
    glutInit(&argc, argv);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
  }
  std::string frame_path(int frame) const {
    char name[32];
    std::snprintf(name, sizeof name, "frame-%04d.png", frame);
    return (dir_ / name).string();
  }
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  std::filesystem::path dir_;
  std::string output_pattern_;
};

}  // namespace rastrum_glut_test
