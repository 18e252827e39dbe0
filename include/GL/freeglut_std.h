/*
 * freeglut_std.h -- the standard GLUT API, as freeglut splits its headers:
 * gl_lite keeps it in <GL/glut.h>.
 */
#ifndef __FREEGLUT_STD_H__
#define __FREEGLUT_STD_H__
#include <GL/glut.h>
#endif
