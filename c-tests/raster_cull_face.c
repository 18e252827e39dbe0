/*
 * raster_cull_face.c - glCullFace.  Four viewports show the same scene, an
 * open lit cylinder (its inside is back faces) with two-sided lighting
 * (front orange, back green), a lit sphere, and a line loop and points that
 * culling must not affect:
 *   top left:     GL_CULL_FACE disabled;
 *   top right:    glCullFace(GL_BACK) - the cylinder's inside vanishes;
 *   bottom left:  glCullFace(GL_FRONT) - only the inside remains, the
 *                 sphere shows its far inner half;
 *   bottom right: glCullFace(GL_FRONT_AND_BACK) - no polygons, only the
 *                 line loop and the points.
 * OpenGL 1.5 section 3.5.1 (culling).
 */
#include "common.h"

static void scene(void)
{
    int i;
    glEnable(GL_LIGHTING);
    glPushMatrix();
    glTranslatef(-0.45f, 0.1f, 0.0f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    draw_cylinder(0.45f, 1.1f, 32, 4);
    glPopMatrix();
    draw_sphere_at(0.65f, 0.35f, 0.0f, 0.4f);
    glDisable(GL_LIGHTING);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 5; i++) {
        color_index(i);
        glVertex3f(-1.1f + 0.5f * (GLfloat)i, -0.9f - 0.15f * (GLfloat)(i % 2), 0.5f);
    }
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 6; i++) {
        color_index(i + 3);
        glVertex3f(-1.0f + 0.4f * (GLfloat)i, 1.05f, 0.5f);
    }
    glEnd();
    glPointSize(1.0f);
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
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 1.0f, 0.55f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);

    for (q = 0; q < 4; q++) {
        glViewport((q % 2) * 128, q < 2 ? 128 : 0, 128, 128);
        common_ortho(-1.25, 1.25, -1.25, 1.25, -10.0, 10.0);
        if (q == 0) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(q == 1 ? GL_BACK : (q == 2 ? GL_FRONT : GL_FRONT_AND_BACK));
        }
        scene();
    }
    glDisable(GL_CULL_FACE);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
