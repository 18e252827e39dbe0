/*
 * lit_half_vector.c - the half-vector (Blinn) specular model (lecture
 * "Halfway Vector": H = (L + V) / |L + V|).  With an infinite viewer
 * V = (0,0,1) and a directional light at angle a from the view axis, the
 * highlight sits where N is halfway, at a/2, while the diffuse peak is at a.
 * Top row: light swung around the y axis by 0, 30, 60, 90, 120 degrees;
 * bottom row: the same elevations around the x axis.  At 120 degrees only a
 * thin lit crescent remains.  OpenGL 1.5 section 2.14.1 (h_i = VP + (0,0,1)).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i, row;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-5.0, 5.0, -5.0, 5.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.8f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);

    for (row = 0; row < 2; row++) {
        for (i = 0; i < 5; i++) {
            double a = (30.0 * i) * CT_PI / 180.0;
            if (row == 0)
                light4(GL_LIGHT0, GL_POSITION, (GLfloat)sin(a), 0.0f, (GLfloat)cos(a), 0.0f);
            else
                light4(GL_LIGHT0, GL_POSITION, 0.0f, (GLfloat)sin(a), (GLfloat)cos(a), 0.0f);
            glPushMatrix();
            glTranslatef(-4.0f + 2.0f * (GLfloat)i, row == 0 ? 1.5f : -1.5f, 0.0f);
            draw_sphere(0.9f, 64, 32);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
