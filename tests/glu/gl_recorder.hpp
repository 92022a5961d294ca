// A stand-in for the GL entry points that GLU calls: linked into a program instead of a GL
// library, it records every call (with its arguments widened to double, exactly) so that
// two GLU implementations can be compared call by call. Variants of one call that mean the
// same to GL (glVertex2f and glVertex3f with z = 0, the v forms) record the same entry.
#pragma once

#include <string>
#include <vector>

namespace glu_test {

struct GlCall {
  std::string name;  // "begin", "end", "vertex", "normal", "texcoord", "multmatrix", ...
  std::vector<double> args;
};

// The calls recorded since the last take_calls(), which empties the record.
std::vector<GlCall> take_calls();

// One call a line: the name and the arguments in hexadecimal floating point.
std::string to_text(const std::vector<GlCall>& calls);
std::vector<GlCall> calls_from_text(const std::string& text);

// What the recorder answers to glGetFloatv (GL_MODELVIEW_MATRIX, GL_PROJECTION_MATRIX; the
// GL_CURRENT_ values are GL's initial ones),
// glGetIntegerv (GL_VIEWPORT) and glIsEnabled (GL_AUTO_NORMAL); queries are not recorded.
// Identity matrices, a 100 x 100 viewport and automatic normals off until set.
void set_queries(const float* modelview, const float* projection, const int* viewport,
                 bool auto_normal);

}  // namespace glu_test
