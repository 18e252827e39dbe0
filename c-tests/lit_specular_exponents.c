/*
 * lit_specular_exponents.c - specular highlights for shininess 20, 50 and
 * 80 (lecture "Specular Reflection", figure 9.3), top row; bottom row the
 * extremes 0, 5 and 128.  Shininess 0 makes the specular factor 1
 * wherever N.L > 0 (0^0 = 1), so that sphere's lit half is evenly bright.
 *
 * A positional white light up and to the right, blue diffuse material,
 * white specular, infinite viewer: the Blinn term (N.H)^n of OpenGL 1.5
 * section 2.14.1.
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat shin[6] = { 20.0f, 50.0f, 80.0f, 0.0f, 5.0f, 128.0f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 2.0f, 3.0f, 6.0f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.3f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);

    for (i = 0; i < 6; i++) {
        glMaterialf(GL_FRONT, GL_SHININESS, shin[i]);
        glPushMatrix();
        glTranslatef(-2.0f + 2.0f * (GLfloat)(i % 3), i < 3 ? 1.1f : -1.1f, 0.0f);
        draw_sphere(0.9f, 64, 32);
        glPopMatrix();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
