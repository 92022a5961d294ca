// rastrum's GLU against Mesa's, call by call: both draw the same quadrics and matrices
// into the GL call recorder (Mesa's in the reference program), and the recorded calls,
// arguments included, must be identical.
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "gl_recorder.hpp"
#include "quadric_case.hpp"
#include "reference_process.hpp"
#include "support/splitmix.hpp"

namespace {

using glu_test::QuadricCase;
using glu_test::Shape;

// Splits the reference output into one block of text per input line.
std::vector<std::string> split_cases(const std::string& output) {
  std::vector<std::string> blocks;
  std::istringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    if (line == "case") {
      blocks.emplace_back();
      continue;
    }
    if (!blocks.empty()) blocks.back() += line + "\n";
  }
  return blocks;
}

std::string first_difference(const std::string& expected, const std::string& actual) {
  std::istringstream a(expected), b(actual);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "";
    if (!more_a || !more_b || la != lb)
      return "line " + std::to_string(line) + ": Mesa '" + (more_a ? la : "<end>") +
             "', rastrum '" + (more_b ? lb : "<end>") + "'";
  }
}

std::string without_normals(const std::string& block) {
  std::istringstream lines(block);
  std::string line, kept;
  while (std::getline(lines, line))
    if (line.rfind("normal", 0) != 0) kept += line + "\n";
  return kept;
}

std::string own_block(const QuadricCase& q) {
  const int error = glu_test::draw_quadric(q);
  return glu_test::to_text(glu_test::take_calls()) + "error " + std::to_string(error) + "\n";
}

void expect_same_as_mesa(const std::vector<QuadricCase>& cases) {
  std::string input;
  for (const QuadricCase& q : cases)
    input += glu_test::to_line(q) + "\n";
  std::string error;
  const std::string output = glu_test::run_reference(GLU_REFERENCE_STREAM, input, error);
  ASSERT_TRUE(error.empty()) << error;
  const std::vector<std::string> expected = split_cases(output);
  ASSERT_EQ(expected.size(), cases.size());
  int failures = 0;
  for (std::size_t k = 0; k < cases.size() && failures < 10; ++k) {
    std::string mesa = expected[k], own = own_block(cases[k]);
    if (glu_test::mesa_normals_undefined(cases[k])) {
      mesa = without_normals(mesa);
      own = without_normals(own);
    }
    const std::string difference = first_difference(mesa, own);
    if (!difference.empty()) {
      ++failures;
      ADD_FAILURE() << "case " << glu_test::to_line(cases[k]) << ": " << difference;
    }
  }
}

TEST(GluQuadricStream, EveryStyleNormalModeOrientationAndTextureMatchesMesa) {
  expect_same_as_mesa(glu_test::all_mode_cases());
}

TEST(GluQuadricStream, RefusedArgumentsMatchMesa) {
  expect_same_as_mesa(glu_test::invalid_cases());
}

TEST(GluQuadricStream, RefusedModesReportInvalidEnumAndKeepTheDefaultLikeMesa) {
  const std::vector<QuadricCase> cases = glu_test::invalid_enum_cases();
  ASSERT_GT(cases.size(), 50u);
  for (const QuadricCase& q : cases) {
    EXPECT_EQ(glu_test::draw_quadric(q), GLU_INVALID_ENUM) << glu_test::to_line(q);
    glu_test::take_calls();
  }
  expect_same_as_mesa(cases);
}

TEST(GluQuadricStream, SeededRandomQuadricsMatchMesa) {
  rastrum::test_support::Rng rng{0x6c75u};
  const int styles[] = {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
  const int normal_modes[] = {GLU_NONE, GLU_FLAT, GLU_SMOOTH};
  std::vector<QuadricCase> cases;
  for (int k = 0; k < 3000; ++k) {
    QuadricCase q;
    q.shape = static_cast<Shape>(rng.below(4));
    q.draw_style = styles[rng.below(4)];
    q.normals = normal_modes[rng.below(3)];
    q.orientation = rng.below(2) ? GLU_INSIDE : GLU_OUTSIDE;
    q.texture = static_cast<int>(rng.below(2));
    q.slices = static_cast<int>(rng.below(20)) + (rng.below(50) == 0 ? 240 : 1);
    q.stacks = static_cast<int>(rng.below(8)) + (rng.below(50) == 0 ? 240 : 1);
    q.a = rng.below(8) == 0 ? 0.0 : rng.uniform(-0.1, 3.0);
    q.b = rng.below(8) == 0 ? 0.0 : rng.uniform(-0.1, 3.0);
    q.c = rng.uniform(-400.0, 400.0);
    q.d = rng.uniform(-500.0, 500.0);
    if (q.shape == Shape::cylinder) q.c = rng.below(8) == 0 ? 0.0 : rng.uniform(-0.1, 3.0);
    if (rng.below(10) == 0) q.d = rng.below(2) ? 360.0 : -360.0;
    cases.push_back(q);
  }
  expect_same_as_mesa(cases);
}

TEST(GluQuadricStream, HugeStackAndLoopCountsAreBounded) {
  QuadricCase q;
  q.shape = Shape::partial_disk;
  q.draw_style = GLU_POINT;
  q.normals = GLU_NONE;
  q.orientation = GLU_OUTSIDE;
  q.a = 0.0;
  q.b = 1.0;
  q.c = 0.0;
  q.d = 90.0;
  q.slices = 2;
  q.stacks = std::numeric_limits<int>::max();
  EXPECT_EQ(glu_test::draw_quadric(q), 0);
  std::size_t vertices = 0;
  for (const glu_test::GlCall& call : glu_test::take_calls())
    vertices += call.name == "vertex";
  EXPECT_EQ(vertices, 3u * ((1u << 16) + 1));  // three spokes of 2^16 + 1 loops' points
  q.shape = Shape::cylinder;
  q.draw_style = GLU_SILHOUETTE;
  q.a = q.b = q.c = 1.0;
  EXPECT_EQ(glu_test::draw_quadric(q), 0);
  vertices = 0;
  for (const glu_test::GlCall& call : glu_test::take_calls())
    vertices += call.name == "vertex";
  EXPECT_EQ(vertices, 2u * 3 + 2u * ((1u << 16) + 1));  // two rings, two side lines
}

TEST(GluMatrixStream, PerspectiveLookAtOrthoAndPickSendWhatMesaSends) {
  rastrum::test_support::Rng rng{0x4d41u};
  std::string input;
  std::vector<std::string> own;
  char line[512];
  for (int k = 0; k < 2000; ++k) {
    double v[9];
    for (double& x : v)
      x = rng.uniform(-10.0, 10.0);
    switch (k % 4) {
      case 0: {
        const double fovy = rng.below(20) == 0 ? 0.0 : rng.uniform(1.0, 179.0);
        const double aspect = rng.below(20) == 0 ? 0.0 : rng.uniform(0.1, 4.0);
        const double z_far = rng.below(20) == 0 ? v[2] : v[3];
        std::snprintf(line, sizeof line, "perspective %a %a %a %a", fovy, aspect, v[2], z_far);
        gluPerspective(fovy, aspect, v[2], z_far);
        break;
      }
      case 1:
        if (rng.below(20) == 0) v[3] = v[0], v[4] = v[1], v[5] = v[2];  // eye at centre
        if (rng.below(20) == 0) v[6] = v[3] - v[0], v[7] = v[4] - v[1], v[8] = v[5] - v[2];
        std::snprintf(line, sizeof line, "lookat %a %a %a %a %a %a %a %a %a", v[0], v[1], v[2],
                      v[3], v[4], v[5], v[6], v[7], v[8]);
        gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
        break;
      case 2:
        std::snprintf(line, sizeof line, "ortho2d %a %a %a %a", v[0], v[1], v[2], v[3]);
        gluOrtho2D(v[0], v[1], v[2], v[3]);
        break;
      default: {
        GLint viewport[4] = {static_cast<GLint>(rng.below(100)), static_cast<GLint>(rng.below(100)),
                             static_cast<GLint>(rng.below(500)) + 1,
                             static_cast<GLint>(rng.below(500)) + 1};
        const double del_x = rng.below(20) == 0 ? 0.0 : rng.uniform(0.5, 50.0);
        const double del_y = rng.below(20) == 0 ? -1.0 : rng.uniform(0.5, 50.0);
        const double x = rng.uniform(0.0, 600.0), y = rng.uniform(0.0, 600.0);
        std::snprintf(line, sizeof line, "pick %a %a %a %a %a %a %a %a", x, y, del_x, del_y,
                      double(viewport[0]), double(viewport[1]), double(viewport[2]),
                      double(viewport[3]));
        gluPickMatrix(x, y, del_x, del_y, viewport);
        break;
      }
    }
    input += std::string(line) + "\n";
    own.push_back(glu_test::to_text(glu_test::take_calls()) + "error 0\n");
  }
  std::string error;
  const std::string output = glu_test::run_reference(GLU_REFERENCE_STREAM, input, error);
  ASSERT_TRUE(error.empty()) << error;
  const std::vector<std::string> expected = split_cases(output);
  ASSERT_EQ(expected.size(), own.size());
  for (std::size_t k = 0; k < own.size(); ++k)
    ASSERT_EQ(first_difference(expected[k], own[k]), "") << "input " << k;
}

}  // namespace
