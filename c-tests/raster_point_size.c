/*
 * raster_point_size.c - glPointSize > 1 and lit points.  Rows of points
 * of size 1, 2, 3, 4, 5, 6, 8 and 10 with per-vertex colours (unlit, top
 * half), then a 9 x 9 grid of size-5 points lit by a directional light,
 * each with its own normal (a hemisphere's normals), so lighting applies
 * to points as to any vertex.  Point centres avoid pixel-boundary ties.
 * OpenGL 1.5 section 3.3 (points) and 2.14.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat sizes[8] = { 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 8.0f, 10.0f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i, j;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT);
    common_ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    for (j = 0; j < 8; j++) {
        glPointSize(sizes[j]);
        glBegin(GL_POINTS);
        for (i = 0; i < 12; i++) {
            color_index(i + j);
            glVertex2f(12.3f + 21.0f * (GLfloat)i, 245.2f - 15.0f * (GLfloat)j);
        }
        glEnd();
    }

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.7f, 0.3f, 1.0f);
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (j = 0; j < 9; j++) {
        for (i = 0; i < 9; i++) {
            GLfloat nx = ((GLfloat)i - 4.0f) / 4.5f, ny = ((GLfloat)j - 4.0f) / 4.5f;
            GLfloat nz = 1.0f - nx * nx - ny * ny;
            nz = nz > 0.0f ? (GLfloat)sqrt(nz) : 0.0f;
            glNormal3f(nx, ny, nz);
            glVertex2f(48.3f + 20.0f * (GLfloat)i, 12.2f + 12.0f * (GLfloat)j);
        }
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glPointSize(1.0f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
