/*
 * lit_material_faces.c - glMaterial with GL_FRONT, GL_BACK and
 * GL_FRONT_AND_BACK under two-sided lighting.  Nine cut-open spheres (the
 * top cap removed and tilted toward the viewer so the inside, made of back
 * faces, shows).  Every cell starts from a grey front / darker grey back
 * material; column 1 changes the parameter for GL_FRONT (outside), column 2
 * for GL_BACK (inside), column 3 for GL_FRONT_AND_BACK.  Rows:
 * GL_AMBIENT_AND_DIFFUSE (orange), GL_SPECULAR + GL_SHININESS (yellow,
 * 20), GL_EMISSION (blue).  OpenGL 1.5 sections 2.14.1 and 2.14.2.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLenum faces[3] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int r, c;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.15f, 0.15f, 0.15f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);

    for (r = 0; r < 3; r++) {
        for (c = 0; c < 3; c++) {
            GLenum f = faces[c];
            mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
            mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.35f, 0.35f, 0.35f, 1.0f);
            mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
            mat4(GL_FRONT_AND_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
            glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);
            if (r == 0) {
                mat4(f, GL_AMBIENT_AND_DIFFUSE, 1.0f, 0.5f, 0.1f, 1.0f);
            } else if (r == 1) {
                mat4(f, GL_SPECULAR, 1.0f, 1.0f, 0.3f, 1.0f);
                glMaterialf(f, GL_SHININESS, 20.0f);
            } else {
                mat4(f, GL_EMISSION, 0.0f, 0.2f, 0.6f, 1.0f);
            }
            glPushMatrix();
            glTranslatef(-2.0f + 2.0f * (GLfloat)c, 2.0f - 2.0f * (GLfloat)r, 0.0f);
            glRotatef(55.0f, 1.0f, 0.0f, 0.0f);
            draw_sphere_band(0.85f, 40, 20, -90.0f, 35.0f);
            glPopMatrix();
        }
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
