// Mesa's GLU over the call recorder: reads quadric cases, one a line, from standard input
// and writes, for each, the GL calls Mesa's GLU made ("case" then the calls, then "error"
// and the error the quadric reported). Matrix utilities are recorded the same way for
// lines that start with "matrix".
#include <GL/glu.h>

#include <cstdio>
#include <iostream>
#include <string>

#include "gl_recorder.hpp"
#include "quadric_case.hpp"

int main() {
  std::string line;
  while (std::getline(std::cin, line)) {
    double v[9] = {};
    if (line.rfind("perspective", 0) == 0 &&
        std::sscanf(line.c_str() + 11, "%la %la %la %la", &v[0], &v[1], &v[2], &v[3]) == 4) {
      gluPerspective(v[0], v[1], v[2], v[3]);
    } else if (line.rfind("lookat", 0) == 0 &&
               std::sscanf(line.c_str() + 6, "%la %la %la %la %la %la %la %la %la", &v[0], &v[1],
                           &v[2], &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]) == 9) {
      gluLookAt(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]);
    } else if (line.rfind("ortho2d", 0) == 0 &&
               std::sscanf(line.c_str() + 7, "%la %la %la %la", &v[0], &v[1], &v[2], &v[3]) == 4) {
      gluOrtho2D(v[0], v[1], v[2], v[3]);
    } else if (line.rfind("pick", 0) == 0 &&
               std::sscanf(line.c_str() + 4, "%la %la %la %la %la %la %la %la", &v[0], &v[1], &v[2],
                           &v[3], &v[4], &v[5], &v[6], &v[7]) == 8) {
      GLint viewport[4] = {GLint(v[4]), GLint(v[5]), GLint(v[6]), GLint(v[7])};
      gluPickMatrix(v[0], v[1], v[2], v[3], viewport);
    } else {
      glu_test::QuadricCase q;
      if (!glu_test::from_line(line, q)) return 2;
      const int error = glu_test::draw_quadric(q);
      std::cout << "case\n"
                << glu_test::to_text(glu_test::take_calls()) << "error " << error << '\n';
      continue;
    }
    std::cout << "case\n" << glu_test::to_text(glu_test::take_calls()) << "error 0\n";
  }
  return 0;
}
