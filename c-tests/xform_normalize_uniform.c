/*
 * xform_normalize_uniform.c - GL_NORMALIZE and GL_RESCALE_NORMAL under a
 * uniform glScale.  Normals are transformed by the inverse transpose of
 * the modelview, so glScalef(s) divides their length by s.  Columns:
 * neither, GL_NORMALIZE, GL_RESCALE_NORMAL.  Top row: glScalef(0.5) on a
 * sphere of radius 1.8 (normals of length 2: too bright without a fix);
 * bottom row: glScalef(2) on a sphere of radius 0.45 (length 0.5: too
 * dark).  Both fixes restore unit normals for a uniform scale.
 * OpenGL 1.5 section 2.11.3.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int r, c;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.6f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    for (r = 0; r < 2; r++) {
        for (c = 0; c < 3; c++) {
            glDisable(GL_NORMALIZE);
            glDisable(GL_RESCALE_NORMAL);
            if (c == 1)
                glEnable(GL_NORMALIZE);
            else if (c == 2)
                glEnable(GL_RESCALE_NORMAL);
            glPushMatrix();
            glTranslatef(-2.0f + 2.0f * (GLfloat)c, r == 0 ? 1.1f : -1.1f, 0.0f);
            if (r == 0) {
                glScalef(0.5f, 0.5f, 0.5f);
                draw_sphere(1.8f, 48, 24);
            } else {
                glScalef(2.0f, 2.0f, 2.0f);
                draw_sphere(0.45f, 48, 24);
            }
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
