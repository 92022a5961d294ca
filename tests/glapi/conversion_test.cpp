// glColor and glNormal in every integer type: the value read back with glGetFloatv is the
// float nearest to GL's exact mapping (GL 1.5, table 2.9), computed here with GMP.
// Exhaustive for 8- and 16-bit types, seeded random values and the extremes for 32-bit.
#include <gmpxx.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "glapi/gl_fixture.hpp"
#include "support/splitmix.hpp"

namespace rastrum::glapi_test {
namespace {

// The exact value of an integer component: c / (2^b - 1) unsigned, (2c + 1) / (2^b - 1)
// signed.
template <class T>
mpq_class exact_component(T c) {
  constexpr int bits = std::numeric_limits<T>::digits + (std::numeric_limits<T>::is_signed ? 1 : 0);
  mpz_class divisor = 1;
  divisor <<= bits;
  divisor -= 1;
  mpq_class value;
  if constexpr (std::numeric_limits<T>::is_signed) {
    value = mpq_class(mpz_class(2) * mpz_class(static_cast<long>(c)) + 1, divisor);
  } else {
    value = mpq_class(mpz_class(static_cast<unsigned long>(c)), divisor);
  }
  value.canonicalize();
  return value;
}

mpq_class distance(float f, const mpq_class& q) {
  return abs(mpq_class(double(f)) - q);
}

// No float is nearer to q than f.
bool is_nearest(float f, const mpq_class& q) {
  const mpq_class d = distance(f, q);
  return d <= distance(std::nextafter(f, INFINITY), q) &&
         d <= distance(std::nextafter(f, -INFINITY), q);
}

// f is one of the two floats around q (faithful rounding): enough for 32-bit inputs, whose
// mapping is computed in double before rounding to float.
bool is_faithful(float f, const mpq_class& q) {
  return mpq_class(double(std::nextafter(f, -INFINITY))) < q &&
         q < mpq_class(double(std::nextafter(f, INFINITY)));
}

template <class T>
bool converts_well(float f, T c) {
  const mpq_class q = exact_component(c);
  if constexpr (sizeof(T) >= 4) return is_faithful(f, q) || mpq_class(double(f)) == q;
  return is_nearest(f, q);
}

std::array<float, 4> current_color() {
  std::array<float, 4> rgba{};
  glGetFloatv(GL_CURRENT_COLOR, rgba.data());
  return rgba;
}
std::array<float, 3> current_normal() {
  std::array<float, 3> n{};
  glGetFloatv(GL_CURRENT_NORMAL, n.data());
  return n;
}

// Four different components built from one sweep value, so that a swapped channel shows.
template <class T>
std::array<T, 4> spread(T c) {
  using U = std::make_unsigned_t<T>;
  const U u = static_cast<U>(c);
  return {c, static_cast<T>(static_cast<U>(u + 37u)), static_cast<T>(static_cast<U>(u ^ 0x55u)),
          static_cast<T>(static_cast<U>(~u))};
}

// Calls every glColor and glNormal variant of type T with components built from `c` and
// checks what glGetFloatv reads back.
template <class T>
struct Variants;

#define RASTRUM_TEST_VARIANTS(T, suffix)                                         \
  template <>                                                                    \
  struct Variants<T> {                                                           \
    static void color3(const T* v) { glColor3##suffix(v[0], v[1], v[2]); }       \
    static void color3v(const T* v) { glColor3##suffix##v(v); }                  \
    static void color4(const T* v) { glColor4##suffix(v[0], v[1], v[2], v[3]); } \
    static void color4v(const T* v) { glColor4##suffix##v(v); }                  \
  };

RASTRUM_TEST_VARIANTS(GLbyte, b)
RASTRUM_TEST_VARIANTS(GLubyte, ub)
RASTRUM_TEST_VARIANTS(GLshort, s)
RASTRUM_TEST_VARIANTS(GLushort, us)
RASTRUM_TEST_VARIANTS(GLint, i)
RASTRUM_TEST_VARIANTS(GLuint, ui)
#undef RASTRUM_TEST_VARIANTS

template <class T>
void check_colors(T c) {
  const std::array<T, 4> v = spread(c);
  using Call = void (*)(const T*);
  const std::array<Call, 4> calls = {Variants<T>::color3, Variants<T>::color3v, Variants<T>::color4,
                                     Variants<T>::color4v};
  for (std::size_t k = 0; k < calls.size(); ++k) {
    glColor4f(-7, -7, -7, -7);  // a value no conversion gives
    calls[k](v.data());
    const std::array<float, 4> got = current_color();
    for (int channel = 0; channel < 3; ++channel)
      ASSERT_TRUE(converts_well(got[channel], v[channel]))
          << "variant " << k << " channel " << channel << " of " << +v[channel] << " gave "
          << got[channel];
    if (k < 2)
      ASSERT_EQ(got[3], 1.0f) << "glColor3 keeps alpha at 1";
    else
      ASSERT_TRUE(converts_well(got[3], v[3])) << "alpha of " << +v[3] << " gave " << got[3];
  }
}

class ColorConversion : public CurrentContext {};

TEST_F(ColorConversion, SignedBytesExhaustive) {
  for (int c = -128; c <= 127; ++c)
    check_colors(static_cast<GLbyte>(c));
}
TEST_F(ColorConversion, UnsignedBytesExhaustive) {
  for (int c = 0; c <= 255; ++c)
    check_colors(static_cast<GLubyte>(c));
}
TEST_F(ColorConversion, SignedShortsExhaustive) {
  for (int c = -32768; c <= 32767; ++c)
    check_colors(static_cast<GLshort>(c));
}
TEST_F(ColorConversion, UnsignedShortsExhaustive) {
  for (int c = 0; c <= 65535; ++c)
    check_colors(static_cast<GLushort>(c));
}
TEST_F(ColorConversion, IntsSeededAndExtremes) {
  test_support::Rng rng{0x5eed0001};
  std::vector<GLint> values = {std::numeric_limits<GLint>::min(), -1, 0, 1,
                               std::numeric_limits<GLint>::max()};
  for (int k = 0; k < 20000; ++k)
    values.push_back(static_cast<GLint>(rng.next()));
  for (GLint c : values)
    check_colors(c);
}
TEST_F(ColorConversion, UnsignedIntsSeededAndExtremes) {
  test_support::Rng rng{0x5eed0002};
  std::vector<GLuint> values = {0u, 1u, 0x80000000u, std::numeric_limits<GLuint>::max()};
  for (int k = 0; k < 20000; ++k)
    values.push_back(static_cast<GLuint>(rng.next()));
  for (GLuint c : values)
    check_colors(c);
}

TEST_F(ColorConversion, TheSpecificationsLandmarks) {
  glColor4b(-128, 127, 0, -1);
  std::array<float, 4> got = current_color();
  EXPECT_EQ(got[0], -1.0f);
  EXPECT_EQ(got[1], 1.0f);
  EXPECT_EQ(got[2], 1.0f / 255.0f);
  EXPECT_EQ(got[3], -1.0f / 255.0f);
  glColor4ub(0, 255, 51, 102);
  got = current_color();
  EXPECT_EQ(got[0], 0.0f);
  EXPECT_EQ(got[1], 1.0f);
  EXPECT_EQ(got[2], 0.2f);
  EXPECT_EQ(got[3], 0.4f);
  glColor4ui(0u, 0xffffffffu, 0u, 0xffffffffu);
  got = current_color();
  EXPECT_EQ(got[1], 1.0f);
  EXPECT_EQ(got[3], 1.0f);
  glColor4i(std::numeric_limits<GLint>::min(), std::numeric_limits<GLint>::max(), 0, 0);
  got = current_color();
  EXPECT_EQ(got[0], -1.0f);
  EXPECT_EQ(got[1], 1.0f);
}

TEST_F(ColorConversion, FloatAndDoubleAreTakenAsGiven) {
  test_support::Rng rng{0x5eed0003};
  for (int k = 0; k < 5000; ++k) {
    const std::array<double, 4> d = {rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4),
                                     rng.uniform(-4, 4)};
    const std::array<float, 4> f = {float(d[0]), float(d[1]), float(d[2]), float(d[3])};
    glColor4d(d[0], d[1], d[2], d[3]);
    ASSERT_EQ(current_color(), f);
    glColor4dv(d.data());
    ASSERT_EQ(current_color(), f);
    glColor3dv(d.data());
    ASSERT_EQ(current_color(), (std::array<float, 4>{f[0], f[1], f[2], 1.0f}));
    glColor3d(d[0], d[1], d[2]);
    ASSERT_EQ(current_color(), (std::array<float, 4>{f[0], f[1], f[2], 1.0f}));
    glColor4fv(f.data());
    ASSERT_EQ(current_color(), f);
    glColor4f(f[3], f[2], f[1], f[0]);
    ASSERT_EQ(current_color(), (std::array<float, 4>{f[3], f[2], f[1], f[0]}));
    glColor3f(f[1], f[2], f[3]);
    ASSERT_EQ(current_color(), (std::array<float, 4>{f[1], f[2], f[3], 1.0f}));
    glColor3fv(f.data());
    ASSERT_EQ(current_color(), (std::array<float, 4>{f[0], f[1], f[2], 1.0f}));
  }
}

// glNormal3 maps integers like signed colours.
template <class T>
void check_normals(T c, void (*three)(T, T, T), void (*vector)(const T*)) {
  const std::array<T, 4> v = spread(c);
  for (int k = 0; k < 2; ++k) {
    glNormal3f(-7, -7, -7);
    if (k == 0)
      three(v[0], v[1], v[2]);
    else
      vector(v.data());
    const std::array<float, 3> got = current_normal();
    for (int axis = 0; axis < 3; ++axis)
      ASSERT_TRUE(converts_well(got[axis], v[axis]))
          << "variant " << k << " axis " << axis << " of " << +v[axis] << " gave " << got[axis];
  }
}

class NormalConversion : public CurrentContext {};

TEST_F(NormalConversion, BytesExhaustive) {
  for (int c = -128; c <= 127; ++c)
    check_normals(static_cast<GLbyte>(c), glNormal3b, glNormal3bv);
}
TEST_F(NormalConversion, ShortsExhaustive) {
  for (int c = -32768; c <= 32767; ++c)
    check_normals(static_cast<GLshort>(c), glNormal3s, glNormal3sv);
}
TEST_F(NormalConversion, IntsSeededAndExtremes) {
  test_support::Rng rng{0x5eed0004};
  std::vector<GLint> values = {std::numeric_limits<GLint>::min(), -1, 0,
                               std::numeric_limits<GLint>::max()};
  for (int k = 0; k < 20000; ++k)
    values.push_back(static_cast<GLint>(rng.next()));
  for (GLint c : values)
    check_normals(c, glNormal3i, glNormal3iv);
}
TEST_F(NormalConversion, FloatAndDoubleAreTakenAsGiven) {
  glNormal3d(0.1, -2.5, 1e10);
  EXPECT_EQ(current_normal(), (std::array<float, 3>{0.1f, -2.5f, 1e10f}));
  const std::array<double, 3> d = {-0.3, 0.7, 3.0};
  glNormal3dv(d.data());
  EXPECT_EQ(current_normal(), (std::array<float, 3>{-0.3f, 0.7f, 3.0f}));
  glNormal3f(1.5f, 2.5f, -3.5f);
  EXPECT_EQ(current_normal(), (std::array<float, 3>{1.5f, 2.5f, -3.5f}));
  const std::array<float, 3> f = {0.25f, -0.5f, 0.75f};
  glNormal3fv(f.data());
  EXPECT_EQ(current_normal(), f);
}

}  // namespace
}  // namespace rastrum::glapi_test
