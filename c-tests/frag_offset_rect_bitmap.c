/*
 * frag_offset_rect_bitmap.c - glPolygonOffset (section 3.5.5) for a wireframe
 * drawn over a filled lit torus-like strip without z-fighting, glRect with
 * all argument types, glRasterPos + glBitmap (section 3.7) drawing a small
 * bitmap glyph several times with xmove advances, lit and unlit raster colour.
 */
#include "common.h"

static const GLubyte glyph[16] = {
    0x00, 0x00, 0x7E, 0x42, 0x42, 0x42, 0x7E, 0x42, 0x42, 0x24, 0x18, 0xFF, 0x81, 0xFF, 0x00, 0x00
};

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLshort s1[2] = { -190, 120 }, s2[2] = { -120, 190 };
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(40.0, 1.0, 1.0, 20.0);
    glTranslatef(0.0f, -0.6f, -6.0f);
    glRotatef(50.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    draw_torus(0.4f, 1.2f, 24, 32);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDisable(GL_LIGHTING);
    glColor3f(0.1f, 0.1f, 0.1f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    draw_torus(0.4f, 1.2f, 24, 32);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-200.0, 200.0, -200.0, 200.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.5f, 0.1f);
    glRecti(120, 120, 190, 190);
    glColor3f(0.1f, 0.5f, 0.9f);
    glRectsv(s1, s2);
    glColor3f(0.5f, 0.9f, 0.1f);
    glRectd(-50.0, 150.0, 50.0, 190.0);

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1.0f, 1.0f, 0.2f);
    glRasterPos2f(-180.0f, -180.0f);
    for (i = 0; i < 6; i++)
        glBitmap(8, 16, 0.0f, 0.0f, 12.0f, 2.0f, glyph);
    glEnable(GL_LIGHTING);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glRasterPos2f(20.0f, -180.0f);
    for (i = 0; i < 6; i++)
        glBitmap(8, 16, 4.0f, 8.0f, 12.0f, 0.0f, glyph);
    glDisable(GL_LIGHTING);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
