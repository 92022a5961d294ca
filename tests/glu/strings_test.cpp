// gluErrorString, gluGetString, gluCheckExtension, and the quadric object's own state:
// enum checks through the error callback, null objects ignored.
#include <GL/glu.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <string>

namespace {

std::string str(const GLubyte* s) {
  return s ? reinterpret_cast<const char*>(s) : "<null>";
}
const GLubyte* bytes(const char* s) {
  return reinterpret_cast<const GLubyte*>(s);
}

TEST(GluStrings, ErrorStringsCoverGlAndGluErrors) {
  EXPECT_EQ(str(gluErrorString(GL_NO_ERROR)), "no error");
  EXPECT_EQ(str(gluErrorString(GL_INVALID_ENUM)), "invalid enumerant");
  EXPECT_EQ(str(gluErrorString(GL_INVALID_VALUE)), "invalid value");
  EXPECT_EQ(str(gluErrorString(GL_INVALID_OPERATION)), "invalid operation");
  EXPECT_EQ(str(gluErrorString(GL_STACK_OVERFLOW)), "stack overflow");
  EXPECT_EQ(str(gluErrorString(GL_STACK_UNDERFLOW)), "stack underflow");
  EXPECT_EQ(str(gluErrorString(GL_OUT_OF_MEMORY)), "out of memory");
  EXPECT_EQ(str(gluErrorString(GLU_INVALID_ENUM)), "invalid enumerant");
  EXPECT_EQ(str(gluErrorString(GLU_INVALID_VALUE)), "invalid value");
  EXPECT_EQ(str(gluErrorString(GLU_OUT_OF_MEMORY)), "out of memory");
  EXPECT_EQ(str(gluErrorString(GLU_INCOMPATIBLE_GL_VERSION)), "incompatible gl version");
  EXPECT_EQ(str(gluErrorString(GLU_INVALID_OPERATION)), "invalid operation");
  EXPECT_EQ(gluErrorString(12345), nullptr);
  EXPECT_EQ(gluErrorString(0xFFFFFFFFu), nullptr);
}

TEST(GluStrings, VersionAndExtensions) {
  const std::string version = str(gluGetString(GLU_VERSION));
  EXPECT_EQ(version.rfind("1.3 rastrum", 0), 0u) << version;
  EXPECT_EQ(str(gluGetString(GLU_EXTENSIONS)), "");
  EXPECT_EQ(gluGetString(GL_VERSION), nullptr);
  EXPECT_EQ(gluGetString(0), nullptr);
}

TEST(GluStrings, CheckExtensionMatchesWholeNamesOnly) {
  const GLubyte* list = bytes("GL_ARB_multitexture  GL_EXT_abgr GL_EXT_abgr_more GL_last");
  EXPECT_TRUE(gluCheckExtension(bytes("GL_ARB_multitexture"), list));
  EXPECT_TRUE(gluCheckExtension(bytes("GL_EXT_abgr"), list));
  EXPECT_TRUE(gluCheckExtension(bytes("GL_EXT_abgr_more"), list));
  EXPECT_TRUE(gluCheckExtension(bytes("GL_last"), list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_ARB"), list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_EXT_ab"), list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_las"), list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_lastt"), list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_EXT_abgr GL_EXT_abgr_more"), list));
  EXPECT_FALSE(gluCheckExtension(bytes(""), list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_x"), bytes("")));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_x"), bytes("   ")));
  EXPECT_TRUE(gluCheckExtension(bytes("GL_x"), bytes(" GL_x ")));
  EXPECT_FALSE(gluCheckExtension(nullptr, list));
  EXPECT_FALSE(gluCheckExtension(bytes("GL_x"), nullptr));
}

int g_errors = 0;
GLenum g_last_error = 0;
void GLAPIENTRY count_error(GLenum error) {
  ++g_errors;
  g_last_error = error;
}

TEST(GluQuadricState, BadEnumsReportInvalidEnumAndKeepTheMode) {
  GLUquadric* quadric = gluNewQuadric();
  ASSERT_NE(quadric, nullptr);
  g_errors = 0;
  gluQuadricCallback(quadric, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&count_error));
  gluQuadricDrawStyle(quadric, GLU_SMOOTH);
  EXPECT_EQ(g_errors, 1);
  EXPECT_EQ(g_last_error, GLenum(GLU_INVALID_ENUM));
  gluQuadricNormals(quadric, GLU_FILL);
  gluQuadricOrientation(quadric, GLU_NONE);
  gluQuadricCallback(quadric, GLU_TESS_BEGIN, reinterpret_cast<_GLUfuncptr>(&count_error));
  EXPECT_EQ(g_errors, 4);
  EXPECT_EQ(g_last_error, GLenum(GLU_INVALID_ENUM));
  gluSphere(quadric, -1.0, 8, 8);
  EXPECT_EQ(g_errors, 5);
  EXPECT_EQ(g_last_error, GLenum(GLU_INVALID_VALUE));
  // A null callback stops the reports.
  gluQuadricCallback(quadric, GLU_ERROR, nullptr);
  gluSphere(quadric, -1.0, 8, 8);
  EXPECT_EQ(g_errors, 5);
  gluDeleteQuadric(quadric);
}

TEST(GluQuadricState, NullQuadricsAndNotANumberAreIgnoredWithoutCrashing) {
  gluQuadricDrawStyle(nullptr, GLU_LINE);
  gluQuadricNormals(nullptr, GLU_FLAT);
  gluQuadricOrientation(nullptr, GLU_INSIDE);
  gluQuadricTexture(nullptr, GL_TRUE);
  gluQuadricCallback(nullptr, GLU_ERROR, nullptr);
  gluSphere(nullptr, 1.0, 8, 8);
  gluCylinder(nullptr, 1.0, 1.0, 1.0, 8, 8);
  gluDisk(nullptr, 0.0, 1.0, 8, 8);
  gluPartialDisk(nullptr, 0.0, 1.0, 8, 8, 0.0, 90.0);
  gluDeleteQuadric(nullptr);
  GLUquadric* quadric = gluNewQuadric();
  ASSERT_NE(quadric, nullptr);
  g_errors = 0;
  gluQuadricCallback(quadric, GLU_ERROR, reinterpret_cast<_GLUfuncptr>(&count_error));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  gluSphere(quadric, nan, 8, 8);
  gluCylinder(quadric, nan, 1.0, 1.0, 8, 8);
  gluCylinder(quadric, 1.0, 1.0, nan, 8, 8);
  gluPartialDisk(quadric, 0.0, nan, 8, 8, 0.0, 90.0);
  gluPartialDisk(quadric, 0.0, 1.0, 8, 8, 0.0, nan);
  EXPECT_EQ(g_errors, 5);
  gluDeleteQuadric(quadric);
}

}  // namespace
