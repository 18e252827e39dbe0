/*
 * freeglut.h -- gl_lite's <GL/freeglut.h>: the standard GLUT API and the
 * freeglut extensions gl_lite exports, as freeglut's header of the same name.
 */
#ifndef __FREEGLUT_H__
#define __FREEGLUT_H__
#include <GL/freeglut_std.h>
#include <GL/freeglut_ext.h>
#endif
