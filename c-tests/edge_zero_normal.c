/*
 * edge_zero_normal.c - zero-length normals (issue 7).  A zero normal gives
 * N.L = 0 with or without GL_NORMALIZE (a zero vector normalizes to zero, not
 * to NaN), so only the emission and ambient terms light the vertex.
 * Tiles: sphere with zero normals (top left), the same under scale 2 with
 * GL_NORMALIZE (top right) and GL_RESCALE_NORMAL (bottom left), and a sphere
 * under GL_NORMALIZE whose every third vertex has a zero normal (bottom right).
 */
#include "edge_common.h"

/* A sphere of radius r whose every third vertex has a zero normal. */
static void holey_sphere(GLfloat r)
{
    int i, j, k, count = 0;
    for (i = 0; i < 16; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= 32; j++) {
            double t = 2.0 * CT_PI * (double)(j % 32) / 32.0;
            for (k = 1; k >= 0; k--) {
                double p = CT_PI * ((double)(i + k) / 16.0 - 0.5);
                double nx = cos(p) * sin(t), ny = sin(p), nz = cos(p) * cos(t);
                if (++count % 3 == 0)
                    glNormal3f(0.0f, 0.0f, 0.0f);
                else
                    glNormal3f((GLfloat)nx, (GLfloat)ny, (GLfloat)nz);
                glVertex3f((GLfloat)(r * nx), (GLfloat)(r * ny), (GLfloat)(r * nz));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int t;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    edge_lighting();
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 1.0f);
        glDisable(GL_NORMALIZE);
        glDisable(GL_RESCALE_NORMAL);
        if (t == 1 || t == 3)
            glEnable(GL_NORMALIZE);
        if (t == 2)
            glEnable(GL_RESCALE_NORMAL);
        if (t == 1 || t == 2)
            glScalef(2.0f, 2.0f, 2.0f);
        if (t == 3)
            holey_sphere(0.9f);
        else
            ct_sphere(t == 0 ? 0.9f : 0.45f, 32, 16, -90.0f, 90.0f, 0.0f, 0);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
