// The context API of GL/rastrum.h: sizes, the current context per thread, resizing, the
// colour buffer's layout and thread counts.
#include <GL/gl.h>
#include <GL/rastrum.h>

#include <gtest/gtest.h>

#include <cstring>
#include <thread>
#include <vector>

namespace {

TEST(ContextApi, SizesOutOfRangeGiveNull) {
  const int bad[][2] = {
      {0, 1}, {1, 0}, {-1, 5}, {5, -1}, {16385, 1}, {1, 16385}, {-2147483647 - 1, 1}};
  for (const auto& size : bad)
    EXPECT_EQ(rastrumCreateContext(size[0], size[1]), nullptr);
  RastrumContext* smallest = rastrumCreateContext(1, 1);
  ASSERT_NE(smallest, nullptr);
  rastrumDestroyContext(smallest);
  RastrumContext* widest = rastrumCreateContext(16384, 1);
  ASSERT_NE(widest, nullptr);
  int width = 0, height = 0;
  EXPECT_NE(rastrumGetColorBuffer(widest, &width, &height), nullptr);
  EXPECT_EQ(width, 16384);
  EXPECT_EQ(height, 1);
  rastrumDestroyContext(widest);
}

TEST(ContextApi, MakeCurrentAndGetCurrent) {
  EXPECT_EQ(rastrumGetCurrentContext(), nullptr);
  RastrumContext* a = rastrumCreateContext(4, 4);
  RastrumContext* b = rastrumCreateContext(8, 8);
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(rastrumMakeCurrent(a), 1);
  EXPECT_EQ(rastrumGetCurrentContext(), a);
  // Each context keeps its own state.
  glClearColor(1, 0, 0, 1);
  EXPECT_EQ(rastrumMakeCurrent(b), 1);
  EXPECT_EQ(rastrumGetCurrentContext(), b);
  float clear[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  EXPECT_EQ(clear[0], 0.0f);
  rastrumMakeCurrent(a);
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  EXPECT_EQ(clear[0], 1.0f);
  // Another thread starts with no current context and may make its own current.
  RastrumContext* seen_on_thread = a;
  float thread_clear = -1;
  std::thread other([&] {
    seen_on_thread = rastrumGetCurrentContext();
    rastrumMakeCurrent(b);
    float value[4] = {};
    glGetFloatv(GL_COLOR_CLEAR_VALUE, value);
    thread_clear = value[0];
    rastrumMakeCurrent(nullptr);
  });
  other.join();
  EXPECT_EQ(seen_on_thread, nullptr);
  EXPECT_EQ(thread_clear, 0.0f);
  EXPECT_EQ(rastrumGetCurrentContext(), a);
  EXPECT_EQ(rastrumMakeCurrent(nullptr), 1);
  EXPECT_EQ(rastrumGetCurrentContext(), nullptr);
  // Destroying the current context leaves none current.
  rastrumMakeCurrent(b);
  rastrumDestroyContext(b);
  EXPECT_EQ(rastrumGetCurrentContext(), nullptr);
  rastrumDestroyContext(a);
  rastrumDestroyContext(nullptr);
}

TEST(ContextApi, NullArgumentsAreRefused) {
  EXPECT_EQ(rastrumResizeContext(nullptr, 4, 4), 0);
  EXPECT_EQ(rastrumSetThreads(nullptr, 1), 0);
  int width = 7;
  EXPECT_EQ(rastrumGetColorBuffer(nullptr, &width, nullptr), nullptr);
  EXPECT_EQ(width, 7);
}

// The buffer is RGBA8, rows bottom to top: a point drawn at window pixel (i, j) is at byte
// (j * width + i) * 4.
TEST(ContextApi, ColourBufferIsRgbaRowsBottomUp) {
  const int width = 7, height = 5;
  RastrumContext* context = rastrumCreateContext(width, height);
  ASSERT_NE(context, nullptr);
  rastrumMakeCurrent(context);
  glViewport(0, 0, width, height);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(-0.5, width - 0.5, -0.5, height - 0.5, -1, 1);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glBegin(GL_POINTS);
  glColor4ub(10, 20, 30, 40);
  glVertex2i(1, 0);  // bottom row
  glColor4ub(50, 60, 70, 80);
  glVertex2i(5, 4);  // top row
  glEnd();
  int w = 0, h = 0;
  const unsigned char* buffer = rastrumGetColorBuffer(context, &w, &h);
  ASSERT_NE(buffer, nullptr);
  ASSERT_EQ(w, width);
  ASSERT_EQ(h, height);
  const unsigned char* bottom = buffer + (0 * width + 1) * 4;
  const unsigned char* top = buffer + (4 * width + 5) * 4;
  EXPECT_EQ(bottom[0], 10);
  EXPECT_EQ(bottom[1], 20);
  EXPECT_EQ(bottom[2], 30);
  EXPECT_EQ(bottom[3], 40);
  EXPECT_EQ(top[0], 50);
  EXPECT_EQ(top[3], 80);
  int others = 0;
  for (int k = 0; k < width * height * 4; ++k)
    others += buffer[k] != 0 ? 1 : 0;
  EXPECT_EQ(others, 8);
  rastrumMakeCurrent(nullptr);
  rastrumDestroyContext(context);
}

TEST(ContextApi, ResizeKeepsStateAndChangesTheBuffer) {
  RastrumContext* context = rastrumCreateContext(4, 4);
  ASSERT_NE(context, nullptr);
  rastrumMakeCurrent(context);
  glClearColor(0, 1, 0, 1);
  EXPECT_EQ(rastrumResizeContext(context, 0, 4), 0);
  EXPECT_EQ(rastrumResizeContext(context, 4, 16385), 0);
  int w = 0, h = 0;
  rastrumGetColorBuffer(context, &w, &h);
  EXPECT_EQ(w, 4);  // a refused resize changes nothing
  ASSERT_EQ(rastrumResizeContext(context, 9, 3), 1);
  const unsigned char* buffer = rastrumGetColorBuffer(context, &w, &h);
  EXPECT_EQ(w, 9);
  EXPECT_EQ(h, 3);
  float clear[4] = {};
  glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
  EXPECT_EQ(clear[1], 1.0f);
  glViewport(0, 0, 9, 3);
  glScissor(0, 0, 9, 3);
  glClear(GL_COLOR_BUFFER_BIT);
  buffer = rastrumGetColorBuffer(context, &w, &h);
  EXPECT_EQ(buffer[(2 * 9 + 8) * 4 + 1], 255);
  EXPECT_EQ(buffer[(2 * 9 + 8) * 4 + 0], 0);
  rastrumMakeCurrent(nullptr);
  rastrumDestroyContext(context);
}

// The same triangles give the same bytes on one thread and on four.
TEST(ContextApi, ThreadCountDoesNotChangeTheOutput) {
  std::vector<std::vector<unsigned char>> images;
  for (int threads : {1, 4, 0}) {
    RastrumContext* context = rastrumCreateContext(97, 61);
    ASSERT_NE(context, nullptr);
    ASSERT_EQ(rastrumSetThreads(context, threads), 1);
    rastrumMakeCurrent(context);
    glViewport(0, 0, 97, 61);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    for (int k = 0; k < 40; ++k) {
      const float t = float(k) / 40.0f;
      glColor3f(t, 1 - t, 0.5f);
      glVertex2f(-1 + t, -1);
      glColor3f(1, t, 0);
      glVertex2f(1, -1 + 1.5f * t);
      glColor3f(0, 0, 1);
      glVertex2f(-0.5f + t, 1 - t);
    }
    glEnd();
    int w = 0, h = 0;
    const unsigned char* buffer = rastrumGetColorBuffer(context, &w, &h);
    images.emplace_back(buffer, buffer + std::size_t(w) * std::size_t(h) * 4);
    rastrumMakeCurrent(nullptr);
    rastrumDestroyContext(context);
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_EQ(images[0], images[2]);
  RastrumContext* context = rastrumCreateContext(2, 2);
  EXPECT_EQ(rastrumSetThreads(context, -1), 0);
  rastrumDestroyContext(context);
}

}  // namespace
