/*
 * lit_two_side_flat_clip.c - two-sided lighting, flat shading, geometry cut by the view volume.
 * Four panels, each a 128x128 viewport whose geometry reaches well past its edges, lit by a
 * spotlight with a distinct back material, GL_LIGHT_MODEL_TWO_SIDE on, glShadeModel(GL_FLAT),
 * depth test off: a sphere squashed by glScalef(2, 0.5, 1) with GL_NORMALIZE (triangle strips),
 * close up; the same sphere cut open and seen from inside; and long slanted bands, front and
 * back facing, as a triangle strip and as a quad strip (see draw_bands). Two-sided lighting
 * sends every triangle through Mesa's primitive pipeline, whose clipper cuts x and y at the view
 * volume itself (no guard band): the cut moves the shared edge of two neighbouring triangles by
 * rounding, and with flat shading the pixels on it show which triangle owns them.
 * OpenGL 1.5 sections 2.14.1, 2.14.7, 2.14.8 and 2.12.
 */
#include "common.h"

static void spotlight(void)
{
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.6f, 2.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPOT_DIRECTION, -0.1f, -0.2f, -1.0f, 0.0f);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 60.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    glEnable(GL_LIGHT0);
}

/*
 * Long slanted bands in pixel units (glOrtho(0, 128, 0, 128)): vertex A_k at the pixel centre
 * (x0 + 2k + 0.5, 0.5) just inside the bottom edge, B_k 700 rows higher and 100 columns to the
 * right, far above the top edge. Every edge A_k B_k passes through a pixel centre every 7 rows,
 * so the owner of those pixels is decided by the tie rule until the edge is cut at the top edge,
 * where the cut point is not on the 1/256 sub-pixel grid. Drawn as one GL_TRIANGLE_STRIP
 * (A0 B0 A1 B1 ...), or as GL_QUAD_STRIP; `back` reverses the winding so that the back material
 * shows. A and B get different normals, so neighbouring flat-shaded triangles differ in colour.
 * Drawn under glScalef(2, 0.5, 1) with the coordinates divided back out (exact in binary).
 */
static void draw_bands(GLfloat x0, int n, GLenum mode, int back)
{
    int k;
    glPushMatrix();
    glScalef(2.0f, 0.5f, 1.0f);
    glBegin(mode);
    for (k = 0; k < n; k++) {
        GLfloat ax = x0 + 2.0f * (GLfloat)k + 0.5f, bx = ax + 100.0f;
        GLfloat ay = 0.5f, by = 700.5f;
        if (back) {
            glNormal3f(0.5f, 0.2f, -1.0f);
            glVertex3f(bx * 0.5f, by * 2.0f, 0.0f);
            glNormal3f(0.0f, -0.3f, 1.0f);
            glVertex3f(ax * 0.5f, ay * 2.0f, 0.0f);
        } else {
            glNormal3f(0.0f, -0.3f, 1.0f);
            glVertex3f(ax * 0.5f, ay * 2.0f, 0.0f);
            glNormal3f(0.5f, 0.2f, -1.0f);
            glVertex3f(bx * 0.5f, by * 2.0f, 0.0f);
        }
    }
    glEnd();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int panel;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glShadeModel(GL_FLAT);
    spotlight();
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.7f, 0.9f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);

    for (panel = 0; panel < 4; panel++) {
        glViewport((panel % 2) * 128, (panel / 2) * 128, 128, 128);
        common_perspective(40.0, 1.0, 0.5, 20.0);
        glPushMatrix();
        switch (panel) {
        case 0: /* the squashed sphere, close up, cut by all four sides */
            glTranslatef(0.1f, -0.05f, -2.2f);
            glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
            glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
            glScalef(2.0f, 0.5f, 1.0f);
            draw_sphere(1.0f, 24, 12);
            break;
        case 1: /* the same sphere, its far half cut open, seen from inside */
            glTranslatef(-0.3f, 0.2f, -1.3f);
            glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
            glScalef(2.0f, 0.5f, 1.0f);
            draw_sphere_band(1.0f, 24, 12, -90.0f, 40.0f);
            break;
        case 2: /* bands as a triangle strip, front and back faces */
        case 3: /* bands as a quad strip */
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glOrtho(0.0, 128.0, 0.0, 128.0, -200.0, 200.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            light4(GL_LIGHT0, GL_POSITION, 64.0f, 40.0f, 150.0f, 1.0f);
            if (panel == 2) {
                draw_bands(-20.0f, 36, GL_TRIANGLE_STRIP, 0);
                draw_bands(52.0f, 38, GL_TRIANGLE_STRIP, 1);
            } else {
                draw_bands(-20.0f, 36, GL_QUAD_STRIP, 1);
                draw_bands(52.0f, 38, GL_QUAD_STRIP, 0);
            }
            break;
        }
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
