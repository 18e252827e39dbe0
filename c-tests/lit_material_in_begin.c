/*
 * lit_material_in_begin.c - glMaterial between glBegin and glEnd.
 * Left: a tessellated quad whose GL_DIFFUSE changes at every vertex
 * column inside each GL_TRIANGLE_STRIP (a red-to-blue ramp), lit smoothly.
 * Right: a sphere drawn stack by stack where GL_SPECULAR and GL_SHININESS
 * change at each vertex pair inside glBegin/glEnd (shininess 5 at the
 * bottom up to 100 at the top, specular white to yellow), plus a per-stack
 * GL_EMISSION change for GL_BACK that must not affect the (front) faces.
 * OpenGL 1.5 sections 2.6.3 and 2.14.2 (glMaterial allowed in Begin/End).
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int i, j, k, n = 24;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_ortho(-3.0, 3.0, -3.0, 3.0, -10.0, 10.0);

    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 3.0f, 1.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);

    /* left: per-vertex diffuse ramp on a quad from (-2.8,-2.5) to (-0.2,2.5) */
    for (i = 0; i < n; i++) {
        GLfloat y0 = -2.5f + 5.0f * (GLfloat)i / (GLfloat)n;
        GLfloat y1 = -2.5f + 5.0f * (GLfloat)(i + 1) / (GLfloat)n;
        glBegin(GL_TRIANGLE_STRIP);
        glNormal3f(0.0f, 0.0f, 1.0f);
        for (j = 0; j <= n; j++) {
            GLfloat t = (GLfloat)j / (GLfloat)n;
            GLfloat x = -2.8f + 2.6f * t;
            mat4(GL_FRONT, GL_DIFFUSE, 1.0f - t, 0.3f + 0.4f * (GLfloat)i / (GLfloat)n, t, 1.0f);
            glVertex3f(x, y1, 0.0f);
            glVertex3f(x, y0, 0.0f);
        }
        glEnd();
    }

    /* right: sphere at (1.5, 0) radius 1.3 with material changes inside Begin/End */
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.3f, 0.6f, 1.0f);
    glPushMatrix();
    glTranslatef(1.5f, 0.0f, 0.0f);
    for (i = 0; i < 32; i++) {
        double p[2];
        p[0] = (-90.0 + 180.0 * (i + 1) / 32.0) * CT_PI / 180.0;
        p[1] = (-90.0 + 180.0 * i / 32.0) * CT_PI / 180.0;
        glBegin(GL_TRIANGLE_STRIP);
        mat4(GL_BACK, GL_EMISSION, 1.0f, 0.0f, 0.0f, 1.0f);
        for (j = 0; j <= 48; j++) {
            double t = 2.0 * CT_PI * (double)(j % 48) / 48.0;
            for (k = 0; k < 2; k++) {
                double cp = cos(p[k]), sp = sin(p[k]);
                GLfloat u = (GLfloat)((sp + 1.0) * 0.5);
                mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f - u, 1.0f);
                glMaterialf(GL_FRONT, GL_SHININESS, 5.0f + 95.0f * u);
                glNormal3f((GLfloat)(cp * sin(t)), (GLfloat)sp, (GLfloat)(cp * cos(t)));
                glVertex3f((GLfloat)(1.3 * cp * sin(t)), (GLfloat)(1.3 * sp), (GLfloat)(1.3 * cp * cos(t)));
            }
        }
        glEnd();
    }
    glPopMatrix();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
