/*
 * varray_formats.c - vertex arrays (OpenGL 1.5 section 2.8): glDrawArrays,
 * glDrawElements with unsigned byte/short/int indices, glArrayElement inside
 * Begin/End, strided and tightly packed arrays of byte/short/int/float/double
 * components, glInterleavedArrays formats, and arrays compiled into a display
 * list (values taken at compile time), all lit.
 */
#include "common.h"

#define N 16 /* ring segments */

static GLfloat vf[(N + 1) * 2][3], nf[(N + 1) * 2][3];
static GLdouble vd[(N + 1) * 2][3];
static GLshort vs[(N + 1) * 2][2];
static GLbyte nb[(N + 1) * 2][3];
static GLubyte cub[(N + 1) * 2][4];
static GLfloat inter[(N + 1) * 2][10]; /* T2F_C4F? no: C4F_N3F_V3F = 10 floats */

static void build(void)
{
    int i, k;
    for (i = 0; i <= N; i++) {
        double a = 2.0 * 3.14159265358979 * i / N;
        for (k = 0; k < 2; k++) {
            int j = 2 * i + k;
            double r = k ? 0.6 : 1.0;
            vf[j][0] = (GLfloat)(r * cos(a));
            vf[j][1] = (GLfloat)(r * sin(a));
            vf[j][2] = (GLfloat)(k ? 0.25 : -0.25);
            nf[j][0] = (GLfloat)(0.6 * cos(a));
            nf[j][1] = (GLfloat)(0.6 * sin(a));
            nf[j][2] = 0.8f;
            vd[j][0] = vf[j][0];
            vd[j][1] = vf[j][1];
            vd[j][2] = vf[j][2];
            vs[j][0] = (GLshort)(vf[j][0] * 3.0f);
            vs[j][1] = (GLshort)(vf[j][1] * 3.0f);
            nb[j][0] = (GLbyte)(nf[j][0] * 127.0f);
            nb[j][1] = (GLbyte)(nf[j][1] * 127.0f);
            nb[j][2] = (GLbyte)(nf[j][2] * 127.0f);
            cub[j][0] = (GLubyte)(128 + 127 * cos(a));
            cub[j][1] = (GLubyte)(128 + 127 * sin(a));
            cub[j][2] = (GLubyte)(k ? 255 : 60);
            cub[j][3] = 255;
            inter[j][0] = cub[j][0] / 255.0f;
            inter[j][1] = cub[j][1] / 255.0f;
            inter[j][2] = 0.3f;
            inter[j][3] = 1.0f;
            inter[j][4] = nf[j][0];
            inter[j][5] = nf[j][1];
            inter[j][6] = nf[j][2];
            inter[j][7] = vf[j][0];
            inter[j][8] = vf[j][1];
            inter[j][9] = vf[j][2];
        }
    }
}

static void at(float x, float y)
{
    glPopMatrix();
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glScalef(0.55f, 0.55f, 0.55f);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLubyte ib[(N + 1) * 2];
    GLushort is[(N + 1) * 2];
    GLuint iu[(N + 1) * 2];
    GLuint list;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    build();
    for (i = 0; i < (N + 1) * 2; i++) {
        ib[i] = (GLubyte)i;
        is[i] = (GLushort)i;
        iu[i] = (GLuint)i;
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-2.0, 2.0, -2.0, 2.0, -2.0, 2.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.5f, 1.0f, 0.0f);
    glPushMatrix();

    /* 1: float vertices + float normals, DrawArrays as a quad strip. */
    at(-1.3f, 1.3f);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, vf);
    glNormalPointer(GL_FLOAT, 0, nf);
    glDrawArrays(GL_QUAD_STRIP, 0, (N + 1) * 2);

    /* 2: double vertices, byte normals, ubyte colours via colour material, ubyte indices. */
    at(0.0f, 1.3f);
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_DOUBLE, 0, vd);
    glNormalPointer(GL_BYTE, 0, nb);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cub);
    glDrawElements(GL_TRIANGLE_STRIP, (N + 1) * 2, GL_UNSIGNED_BYTE, ib);

    /* 3: short 2D vertices (scaled), ushort indices, GL_POINTS then lines. */
    at(1.3f, 1.3f);
    glScalef(0.33f, 0.33f, 0.33f);
    glVertexPointer(2, GL_SHORT, 0, vs);
    glDisableClientState(GL_NORMAL_ARRAY);
    glPointSize(3.0f);
    glDrawElements(GL_POINTS, (N + 1) * 2, GL_UNSIGNED_SHORT, is);
    glDrawElements(GL_LINE_STRIP, (N + 1) * 2, GL_UNSIGNED_SHORT, is);
    glEnableClientState(GL_NORMAL_ARRAY);

    /* 4: interleaved C4F_N3F_V3F with uint indices. */
    at(-1.3f, 0.0f);
    glInterleavedArrays(GL_C4F_N3F_V3F, 0, inter);
    glDrawElements(GL_QUAD_STRIP, (N + 1) * 2, GL_UNSIGNED_INT, iu);

    /* 5: strided: vertices and normals from the interleaved block with explicit stride. */
    at(0.0f, 0.0f);
    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.9f, 0.8f, 0.2f);
    glVertexPointer(3, GL_FLOAT, 10 * sizeof(GLfloat), &inter[0][7]);
    glNormalPointer(GL_FLOAT, 10 * sizeof(GLfloat), &inter[0][4]);
    glDrawArrays(GL_TRIANGLE_STRIP, 2, N * 2 - 2);

    /* 6: glArrayElement inside Begin/End. */
    at(1.3f, 0.0f);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, cub);
    glVertexPointer(3, GL_FLOAT, 0, vf);
    glNormalPointer(GL_FLOAT, 0, nf);
    glBegin(GL_TRIANGLES);
    for (i = 0; i + 2 < (N + 1) * 2; i += 2) {
        glArrayElement(i);
        glArrayElement(i + 1);
        glArrayElement(i + 2);
    }
    glEnd();

    /* 7: arrays compiled into a list; the arrays change afterwards, the list keeps its values. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_QUAD_STRIP, 0, (N + 1) * 2);
    glEndList();
    for (i = 0; i < (N + 1) * 2; i++)
        cub[i][0] = cub[i][1] = cub[i][2] = 0;
    at(-0.65f, -1.3f);
    glCallList(list);
    at(0.65f, -1.3f);
    glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
    glCallList(list);
    glPopMatrix();
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
