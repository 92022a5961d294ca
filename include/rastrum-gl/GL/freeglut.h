/* rastrum GLUT: GLUT 3.7 and the freeglut extensions. */
#ifndef RASTRUM_GL_FREEGLUT_H
#define RASTRUM_GL_FREEGLUT_H

#define FREEGLUT 1
#define FREEGLUT_VERSION_2_0 1

#include <GL/freeglut_ext.h>
#include <GL/glut.h>

#endif /* RASTRUM_GL_FREEGLUT_H */
