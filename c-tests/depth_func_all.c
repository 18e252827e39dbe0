/*
 * depth_func_all.c - all eight glDepthFunc values, one per cell (4 x 2
 * viewports of 64 x 128): GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL (top row),
 * GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS (bottom row).  In each cell:
 *   1. with GL_LESS, a blue rectangle A at depth 0.5;
 *   2. with the cell's function, a smooth red/yellow rectangle B whose
 *      depth slopes from 0.8 (bottom) to 0.2 (top), overlapping A's left;
 *   3. with the cell's function, a green rectangle G at exactly A's depth
 *      0.5, overlapping A's right (same plane, so EQUAL can pass).
 * The depth buffer is cleared to 1.0.  OpenGL 1.5 section 4.1.6.
 */
#include "common.h"

static void rect(GLfloat x0, GLfloat y0, GLfloat x1, GLfloat y1, GLfloat z0, GLfloat z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0);
    glVertex3f(x1, y0, z0);
    glVertex3f(x1, y1, z1);
    glVertex3f(x0, y1, z1);
    glEnd();
}

int main(int argc, char **argv)
{
    static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                     GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 8; i++) {
        glViewport((i % 4) * 64, i < 4 ? 128 : 0, 64, 128);
        /* window depth = (1 - z) / 2 for this ortho */
        common_ortho(-1.0, 1.0, -2.0, 2.0, -1.0, 1.0);

        glDepthFunc(GL_LESS);
        glColor3f(0.2f, 0.3f, 1.0f);
        rect(-0.7f, -1.6f, 0.45f, 1.6f, 0.0f, 0.0f);

        glDepthFunc(funcs[i]);
        glBegin(GL_QUADS);
        glColor3f(1.0f, 0.1f, 0.1f);
        glVertex3f(-0.95f, -1.9f, -0.6f);
        glVertex3f(0.1f, -1.9f, -0.6f);
        glColor3f(1.0f, 0.9f, 0.1f);
        glVertex3f(0.1f, 1.9f, 0.6f);
        glVertex3f(-0.95f, 1.9f, 0.6f);
        glEnd();

        glColor3f(0.1f, 0.9f, 0.3f);
        rect(-0.3f, -1.2f, 0.95f, 1.2f, 0.0f, 0.0f);
    }
    glDepthFunc(GL_LESS);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
