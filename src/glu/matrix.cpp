// GLU's matrix helpers and the mapping between object and window coordinates.
//
// The matrices reach GL the way classic GLU sends them (gluPerspective as one double
// matrix, gluLookAt as a single-precision rotation and a translation, gluPickMatrix as a
// translation and a scale), so that programs get the same current matrix to the bit.
#include <GL/glu.h>

#include <array>
#include <cmath>
#include <utility>

#include "glu/glu_p.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

// Column-major 4 x 4, as GL stores matrices.
using Matrix = std::array<double, 16>;
using Vector = std::array<double, 4>;

Vector multiply(const double* m, const Vector& v) {
  Vector out{};
  for (int row = 0; row < 4; ++row)
    out[row] = m[row] * v[0] + m[4 + row] * v[1] + m[8 + row] * v[2] + m[12 + row] * v[3];
  return out;
}

Matrix multiply(const double* a, const double* b) {
  Matrix out{};
  for (int column = 0; column < 4; ++column)
    for (int row = 0; row < 4; ++row) {
      double sum = 0;
      for (int k = 0; k < 4; ++k)
        sum += a[4 * k + row] * b[4 * column + k];
      out[4 * column + row] = sum;
    }
  return out;
}

// Gauss-Jordan elimination with partial pivoting; false when a pivot is zero.
bool invert(const Matrix& m, Matrix& inverse) {
  double work[4][8];
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column) {
      work[row][column] = m[4 * column + row];
      work[row][4 + column] = row == column ? 1.0 : 0.0;
    }
  for (int column = 0; column < 4; ++column) {
    int pivot = column;
    for (int row = column + 1; row < 4; ++row)
      if (std::fabs(work[row][column]) > std::fabs(work[pivot][column])) pivot = row;
    if (!(work[pivot][column] != 0.0) || !std::isfinite(work[pivot][column])) return false;
    if (pivot != column) std::swap(work[pivot], work[column]);
    const double scale = 1.0 / work[column][column];
    for (double& value : work[column])
      value *= scale;
    for (int row = 0; row < 4; ++row) {
      if (row == column) continue;
      const double factor = work[row][column];
      if (factor == 0.0) continue;
      for (int k = 0; k < 8; ++k)
        work[row][k] -= factor * work[column][k];
    }
  }
  for (int row = 0; row < 4; ++row)
    for (int column = 0; column < 4; ++column)
      inverse[4 * column + row] = work[row][4 + column];
  return true;
}

void normalize(float v[3]) {
  const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (length == 0.0f) return;
  v[0] /= length;
  v[1] /= length;
  v[2] /= length;
}

void cross(const float a[3], const float b[3], float out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// The inverse of proj * model, or false when it is singular or the viewport is empty.
bool inverse_transform(const GLdouble* model, const GLdouble* proj, const GLint* view,
                       Matrix& inverse) {
  if (!model || !proj || !view || view[2] == 0 || view[3] == 0) return false;
  return invert(multiply(proj, model), inverse);
}

}  // namespace

extern "C" {

RASTRUM_GLU_EXPORT void GLAPIENTRY gluOrtho2D(GLdouble left, GLdouble right, GLdouble bottom,
                                              GLdouble top) {
  glOrtho(left, right, bottom, top, -1.0, 1.0);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluPerspective(GLdouble fovy, GLdouble aspect, GLdouble z_near,
                                                  GLdouble z_far) {
  const double half_angle = fovy / 2 * kPi / 180;
  const double depth = z_far - z_near;
  const double sine = std::sin(half_angle);
  // A degenerate frustum leaves the matrix as it was.
  if (depth == 0 || sine == 0 || aspect == 0) return;
  const double cotangent = std::cos(half_angle) / sine;
  Matrix m{};
  m[0] = cotangent / aspect;
  m[5] = cotangent;
  m[10] = -(z_far + z_near) / depth;
  m[11] = -1;
  m[14] = -2 * z_near * z_far / depth;
  glMultMatrixd(m.data());
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluLookAt(GLdouble eye_x, GLdouble eye_y, GLdouble eye_z,
                                             GLdouble center_x, GLdouble center_y,
                                             GLdouble center_z, GLdouble up_x, GLdouble up_y,
                                             GLdouble up_z) {
  float forward[3] = {static_cast<float>(center_x - eye_x), static_cast<float>(center_y - eye_y),
                      static_cast<float>(center_z - eye_z)};
  float up[3] = {static_cast<float>(up_x), static_cast<float>(up_y), static_cast<float>(up_z)};
  float side[3];
  normalize(forward);
  cross(forward, up, side);
  normalize(side);
  // The up vector made perpendicular to the view direction.
  cross(side, forward, up);
  float m[16] = {side[0], up[0], -forward[0], 0, side[1], up[1], -forward[1], 0,
                 side[2], up[2], -forward[2], 0, 0,       0,     0,           1};
  glMultMatrixf(m);
  glTranslated(-eye_x, -eye_y, -eye_z);
}

RASTRUM_GLU_EXPORT void GLAPIENTRY gluPickMatrix(GLdouble x, GLdouble y, GLdouble del_x,
                                                 GLdouble del_y, GLint* viewport) {
  if (!viewport || del_x <= 0 || del_y <= 0) return;
  glTranslatef(static_cast<GLfloat>((viewport[2] - 2 * (x - viewport[0])) / del_x),
               static_cast<GLfloat>((viewport[3] - 2 * (y - viewport[1])) / del_y), 0);
  glScalef(static_cast<GLfloat>(viewport[2] / del_x), static_cast<GLfloat>(viewport[3] / del_y),
           1.0f);
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluProject(GLdouble obj_x, GLdouble obj_y, GLdouble obj_z,
                                               const GLdouble* model, const GLdouble* proj,
                                               const GLint* view, GLdouble* win_x, GLdouble* win_y,
                                               GLdouble* win_z) {
  if (!model || !proj || !view || !win_x || !win_y || !win_z) return GL_FALSE;
  const Vector clip = multiply(proj, multiply(model, Vector{obj_x, obj_y, obj_z, 1.0}));
  if (clip[3] == 0.0) return GL_FALSE;
  const double ndc_x = clip[0] / clip[3];
  const double ndc_y = clip[1] / clip[3];
  const double ndc_z = clip[2] / clip[3];
  *win_x = view[0] + view[2] * (ndc_x * 0.5 + 0.5);
  *win_y = view[1] + view[3] * (ndc_y * 0.5 + 0.5);
  *win_z = ndc_z * 0.5 + 0.5;
  return GL_TRUE;
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluUnProject(GLdouble win_x, GLdouble win_y, GLdouble win_z,
                                                 const GLdouble* model, const GLdouble* proj,
                                                 const GLint* view, GLdouble* obj_x,
                                                 GLdouble* obj_y, GLdouble* obj_z) {
  Matrix inverse{};
  if (!obj_x || !obj_y || !obj_z || !inverse_transform(model, proj, view, inverse)) return GL_FALSE;
  const Vector ndc{(win_x - view[0]) / view[2] * 2 - 1, (win_y - view[1]) / view[3] * 2 - 1,
                   win_z * 2 - 1, 1.0};
  const Vector object = multiply(inverse.data(), ndc);
  if (object[3] == 0.0) return GL_FALSE;
  *obj_x = object[0] / object[3];
  *obj_y = object[1] / object[3];
  *obj_z = object[2] / object[3];
  return GL_TRUE;
}

RASTRUM_GLU_EXPORT GLint GLAPIENTRY gluUnProject4(GLdouble win_x, GLdouble win_y, GLdouble win_z,
                                                  GLdouble clip_w, const GLdouble* model,
                                                  const GLdouble* proj, const GLint* view,
                                                  GLdouble near_val, GLdouble far_val,
                                                  GLdouble* obj_x, GLdouble* obj_y, GLdouble* obj_z,
                                                  GLdouble* obj_w) {
  Matrix inverse{};
  if (!obj_x || !obj_y || !obj_z || !obj_w || far_val == near_val ||
      !inverse_transform(model, proj, view, inverse))
    return GL_FALSE;
  // GLU 1.3's formula: the normalized coordinates with clip_w as the fourth, unscaled.
  const Vector clip{(win_x - view[0]) / view[2] * 2 - 1, (win_y - view[1]) / view[3] * 2 - 1,
                    (win_z - near_val) / (far_val - near_val) * 2 - 1, clip_w};
  const Vector object = multiply(inverse.data(), clip);
  *obj_x = object[0];
  *obj_y = object[1];
  *obj_z = object[2];
  *obj_w = object[3];
  return GL_TRUE;
}

}  // extern "C"
