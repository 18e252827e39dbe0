/*
 * raster_viewports.c - several glViewport sub-rectangles in one image: the
 * same lit torus and sphere drawn into nine viewports of different sizes
 * and aspect ratios (the projection is not adjusted, so some are
 * stretched), two of them partly outside the window (negative origin, and
 * past the right/top edge), where the image is cut at the window border.
 * OpenGL 1.5 section 2.11.1 (viewport transformation).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLint vp[9][4] = {
        { 0, 0, 64, 64 }, { 70, 4, 120, 60 }, { 196, 0, 56, 100 },
        { 4, 72, 90, 90 }, { 100, 70, 90, 120 }, { 200, 110, 48, 48 },
        { -40, 170, 120, 120 }, { 90, 200, 100, 50 }, { 200, 180, 120, 120 } };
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
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    for (i = 0; i < 9; i++) {
        glViewport(vp[i][0], vp[i][1], vp[i][2], vp[i][3]);
        common_perspective(40.0, 1.0, 1.0, 20.0);
        glTranslatef(0.0f, 0.0f, -5.0f);
        glRotatef(20.0f + 15.0f * (GLfloat)i, 1.0f, 0.0f, 0.0f);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f - 0.08f * (GLfloat)i, 0.3f + 0.07f * (GLfloat)i, 0.3f, 1.0f);
        draw_torus(0.3f, 1.0f, 16, 32);
        mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
        draw_sphere(0.55f, 24, 12);
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
