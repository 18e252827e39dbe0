/*
 * edge_many_vertices.c - ten million vertices in one glBegin/glEnd (issue 7):
 * 3,333,333 lit GL_TRIANGLES, each a fraction of a pixel, sweeping the image
 * once, drawn in a single batch.  The implementation must neither crash nor
 * run out of memory; the image is the sparse pattern of pixel centres the tiny
 * triangles happen to cover.
 */
#include "edge_common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    long i, n = 10000000L / 3;
    const long cols = 1825;
    GLfloat d = 2.0f / (GLfloat)cols * 0.9f;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    edge_lighting();
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.4f, 1.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < n; i++) {
        GLfloat x = -1.0f + 2.0f * (GLfloat)(i % cols) / (GLfloat)cols;
        GLfloat y = -1.0f + 2.0f * (GLfloat)((i / cols) % cols) / (GLfloat)cols;
        glVertex2f(x, y);
        glVertex2f(x + d, y);
        glVertex2f(x, y + d);
    }
    glEnd();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
