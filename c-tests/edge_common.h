/*
 * edge_common.h - helpers shared by the edge_*.c programs (issue 7: stability
 * where lighting and rasterization methods fail).  Builds on common.h.
 *
 *   edge_tile(cols, rows, i)   viewport = tile i (row-major from the top left)
 *                              of a cols x rows split of the 256 x 256 image;
 *   edge_lighting()            the material and light 0 every lighting case
 *                              starts from (same values as tests/stability);
 *   edge_check(ok) ... edge_draw_checks()
 *                              records pass/fail of an API check and finally
 *                              draws one 24 x 24 square per check (green pass,
 *                              red fail), 8 per row from the top left, so the
 *                              image comparison with Mesa compares them too;
 *   edge_error()               the pending error, with the queue drained.
 */
#ifndef GL_LITE_EDGE_COMMON_H
#define GL_LITE_EDGE_COMMON_H

#include "common.h"

#define EDGE_MAX_CHECKS 64

static int edge_results[EDGE_MAX_CHECKS];
static int edge_nchecks = 0;

static CT_UNUSED void edge_tile(int cols, int rows, int i)
{
    int w = CT_W / cols, h = CT_H / rows;
    int cx = i % cols, cy = i / cols;
    glViewport(cx * w, CT_H - (cy + 1) * h, w, h);
}

static CT_UNUSED void edge_lighting(void)
{
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.1f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.6f, 0.4f, 0.2f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.1f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
}

/* The pending error; any further queued errors are discarded. */
static CT_UNUSED GLenum edge_error(void)
{
    GLenum e = glGetError(), more;
    int n = 0;
    while ((more = glGetError()) != GL_NO_ERROR && n++ < 16)
        (void)more;
    return e;
}

static CT_UNUSED void edge_check(int ok)
{
    if (edge_nchecks < EDGE_MAX_CHECKS)
        edge_results[edge_nchecks++] = ok ? 1 : 0;
}

static CT_UNUSED void edge_draw_checks(void)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_FLAT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    for (i = 0; i < edge_nchecks; i++) {
        glViewport(8 + (i % 8) * 31, CT_H - 32 - (i / 8) * 31, 24, 24);
        if (edge_results[i])
            glColor3f(0.1f, 0.85f, 0.2f);
        else
            glColor3f(0.95f, 0.1f, 0.1f);
        glBegin(GL_QUADS);
        glVertex2f(-1.0f, -1.0f);
        glVertex2f(1.0f, -1.0f);
        glVertex2f(1.0f, 1.0f);
        glVertex2f(-1.0f, 1.0f);
        glEnd();
    }
    glViewport(0, 0, CT_W, CT_H);
}

/* The pyramid fan of the light-at-a-vertex cases: apex at the origin (listed
 * last in each triangle, its provoking vertex), a ring of 16 vertices of
 * radius 2 at z = -0.5, normal +z. */
static CT_UNUSED void edge_apex_fan(void)
{
    int i;
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 16; i++) {
        double a0 = 2.0 * CT_PI * i / 16.0, a1 = 2.0 * CT_PI * (i + 1) / 16.0;
        glVertex3f((GLfloat)(2.0 * cos(a0)), (GLfloat)(2.0 * sin(a0)), -0.5f);
        glVertex3f((GLfloat)(2.0 * cos(a1)), (GLfloat)(2.0 * sin(a1)), -0.5f);
        glVertex3f(0.0f, 0.0f, 0.0f);
    }
    glEnd();
}

/* [-1, 1]^2 in the plane z as n x n cells of triangle strips, normal +z. */
static CT_UNUSED void edge_grid(int n, GLfloat z)
{
    int i, j;
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (j = 0; j < n; j++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (i = 0; i <= n; i++) {
            GLfloat x = -1.0f + 2.0f * (GLfloat)i / (GLfloat)n;
            glVertex3f(x, -1.0f + 2.0f * (GLfloat)(j + 1) / (GLfloat)n, z);
            glVertex3f(x, -1.0f + 2.0f * (GLfloat)j / (GLfloat)n, z);
        }
        glEnd();
    }
}

#endif
