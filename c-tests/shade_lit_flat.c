/*
 * shade_lit_flat.c - lit flat shading.  Left half glShadeModel(GL_FLAT),
 * right half GL_SMOOTH: a coarse lit sphere (16 x 8, GL_TRIANGLE_STRIP,
 * per-vertex normals) and a torus (GL_QUAD_STRIP) under a positional light
 * with a specular highlight.  With flat shading every triangle or quad
 * takes the lit colour computed at its provoking vertex (the last vertex
 * of each strip triangle, vertex 2i+2 of each quad-strip quad), so facets
 * show, the highlight lands on whole facets.  OpenGL 1.5 section 2.14.7.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int half;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 2.0f, 4.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 0, 128, 256);
        common_ortho(-1.2, 1.2, -2.4, 2.4, -10.0, 10.0);
        glShadeModel(half == 0 ? GL_FLAT : GL_SMOOTH);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
        glPushMatrix();
        glTranslatef(0.0f, 1.15f, 0.0f);
        glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
        draw_sphere(1.0f, 16, 8);
        glPopMatrix();
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.6f, 0.9f, 1.0f);
        glPushMatrix();
        glTranslatef(0.0f, -1.2f, 0.0f);
        glRotatef(-50.0f, 1.0f, 0.0f, 0.0f);
        draw_torus(0.3f, 0.75f, 10, 20);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
