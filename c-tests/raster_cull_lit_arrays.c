/*
 * raster_cull_lit_arrays.c - culling of lit vertex arrays and every filled primitive type.
 * Four 128x128 panels of the same closed, lit sphere mesh (two lights, one positional with
 * attenuation, local viewer, separate specular), drawn with GL_CULL_FACE on, so that the
 * vertices only culled triangles use are never seen: glDrawElements(GL_TRIANGLES) with smooth
 * shading; glDrawArrays(GL_TRIANGLE_STRIP), one strip per stack; flat-shaded GL_QUADS
 * (the colour is the quad's last vertex, which its first triangle does not use) and a
 * GL_TRIANGLE_FAN cap with GL_POLYGON rings; and glFrontFace(GL_CW) with glCullFace(GL_FRONT)
 * and two-sided lighting, which keeps the same triangles lit with the back material.
 * OpenGL 1.5 sections 2.8, 2.14 and 3.5.1.
 */
#include "common.h"

#define SLICES 24
#define STACKS 16
#define NV ((SLICES + 1) * (STACKS + 1))

static GLfloat pos[NV * 3], nrm[NV * 3];
static GLuint tri[SLICES * STACKS * 6];
static GLfloat strip_pos[STACKS][(SLICES + 1) * 2 * 3], strip_nrm[STACKS][(SLICES + 1) * 2 * 3];

static int vid(int i, int j)
{
    return i * (SLICES + 1) + j;
}

/* A unit sphere: vertex (stack i, slice j), counter-clockwise seen from outside. */
static void build(void)
{
    int i, j, k = 0;
    for (i = 0; i <= STACKS; i++) {
        double lat = CT_PI * (double)i / STACKS - CT_PI / 2.0;
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * CT_PI * (double)j / SLICES;
            GLfloat *p = pos + 3 * vid(i, j), *n = nrm + 3 * vid(i, j);
            n[0] = (GLfloat)(cos(lat) * cos(lon));
            n[1] = (GLfloat)(cos(lat) * sin(lon));
            n[2] = (GLfloat)sin(lat);
            p[0] = n[0];
            p[1] = n[1];
            p[2] = n[2];
        }
    }
    for (i = 0; i < STACKS; i++) {
        for (j = 0; j < SLICES; j++) {
            tri[k++] = (GLuint)vid(i, j);
            tri[k++] = (GLuint)vid(i, j + 1);
            tri[k++] = (GLuint)vid(i + 1, j + 1);
            tri[k++] = (GLuint)vid(i, j);
            tri[k++] = (GLuint)vid(i + 1, j + 1);
            tri[k++] = (GLuint)vid(i + 1, j);
        }
        for (j = 0; j <= SLICES; j++) {
            int a = vid(i + 1, j), b = vid(i, j), c;
            for (c = 0; c < 3; c++) {
                strip_pos[i][6 * j + c] = pos[3 * a + c];
                strip_nrm[i][6 * j + c] = nrm[3 * a + c];
                strip_pos[i][6 * j + 3 + c] = pos[3 * b + c];
                strip_nrm[i][6 * j + 3 + c] = nrm[3 * b + c];
            }
        }
    }
}

static void vertex(int v)
{
    glNormal3fv(nrm + 3 * v);
    glVertex3fv(pos + 3 * v);
}

/* Quads between the stacks, except the polar ones: a fan and polygons there. */
static void quads_and_caps(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (i = 1; i < STACKS - 1; i++) {
        for (j = 0; j < SLICES; j++) {
            vertex(vid(i, j));
            vertex(vid(i, j + 1));
            vertex(vid(i + 1, j + 1));
            vertex(vid(i + 1, j));
        }
    }
    glEnd();
    /* North cap: a fan around the pole (its vertices are the pole's copies). */
    glBegin(GL_TRIANGLE_FAN);
    vertex(vid(STACKS, 0));
    for (j = 0; j <= SLICES; j++)
        vertex(vid(STACKS - 1, j));
    glEnd();
    /* South cap: one polygon per slice pair (each a triangle, counter-clockwise). */
    for (j = 0; j < SLICES; j += 2) {
        glBegin(GL_POLYGON);
        vertex(vid(0, j));
        vertex(vid(1, j + 2));
        vertex(vid(1, j + 1));
        vertex(vid(1, j));
        glEnd();
    }
}

static void panel(int q)
{
    int i;
    glViewport((q % 2) * 128, q < 2 ? 128 : 0, 128, 128);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(-60.0f + 25.0f * (GLfloat)q, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f * (GLfloat)q, 0.0f, 0.0f, 1.0f);
    switch (q) {
    case 0:
        glDrawElements(GL_TRIANGLES, SLICES * STACKS * 6, GL_UNSIGNED_INT, tri);
        break;
    case 1:
        for (i = 0; i < STACKS; i++) {
            glVertexPointer(3, GL_FLOAT, 0, strip_pos[i]);
            glNormalPointer(GL_FLOAT, 0, strip_nrm[i]);
            glDrawArrays(GL_TRIANGLE_STRIP, 0, (SLICES + 1) * 2);
        }
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glNormalPointer(GL_FLOAT, 0, nrm);
        break;
    case 2:
        glShadeModel(GL_FLAT);
        quads_and_caps();
        glShadeModel(GL_SMOOTH);
        break;
    default:
        glFrontFace(GL_CW);
        glCullFace(GL_FRONT);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
        glDrawElements(GL_TRIANGLES, SLICES * STACKS * 6, GL_UNSIGNED_INT, tri);
        glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
        glCullFace(GL_BACK);
        glFrontFace(GL_CCW);
        break;
    }
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int q;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    build();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    light4(GL_LIGHT0, GL_POSITION, 1.5f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.9f, 0.7f, 0.5f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT1, GL_POSITION, -0.5f, -0.3f, 1.0f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 0.7f, 1.0f);
    glEnable(GL_LIGHT1);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.6f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.8f, 0.4f, 1.0f);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);

    for (q = 0; q < 4; q++)
        panel(q);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
