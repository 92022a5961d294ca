// A context of a given size made current for one test, destroyed after it.
#pragma once

#include <GL/gl.h>
#include <GL/rastrum.h>

#include <gtest/gtest.h>

namespace rastrum::glapi_test {

class CurrentContext : public ::testing::Test {
 protected:
  static constexpr int kWidth = 32;
  static constexpr int kHeight = 24;

  void SetUp() override {
    context_ = rastrumCreateContext(kWidth, kHeight);
    ASSERT_NE(context_, nullptr);
    ASSERT_EQ(rastrumMakeCurrent(context_), 1);
  }
  void TearDown() override {
    rastrumMakeCurrent(nullptr);
    rastrumDestroyContext(context_);
  }

  // Window coordinates equal object coordinates and integer vertices hit pixel centres.
  static void pixel_aligned_projection() {
    glViewport(0, 0, kWidth, kHeight);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.5, kWidth - 0.5, -0.5, kHeight - 0.5, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
  }

  // Pixel (i, j) of the colour buffer, rows bottom to top.
  const unsigned char* pixel(int i, int j) const {
    int width = 0, height = 0;
    const unsigned char* buffer = rastrumGetColorBuffer(context_, &width, &height);
    return buffer + (static_cast<long>(j) * width + i) * 4;
  }
  bool lit(int i, int j) const { return pixel(i, j)[0] == 255; }
  int lit_count() const {
    int count = 0;
    for (int j = 0; j < kHeight; ++j)
      for (int i = 0; i < kWidth; ++i)
        count += lit(i, j) ? 1 : 0;
    return count;
  }
  static void clear_black_draw_white() {
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 1, 1);
  }

  RastrumContext* context_ = nullptr;
};

}  // namespace rastrum::glapi_test
