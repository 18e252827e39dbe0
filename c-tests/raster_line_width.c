/*
 * raster_line_width.c - glLineWidth > 1.  Five fans of smooth-coloured
 * lines at 16 angles each (covering x-major and y-major slopes), with
 * widths 1, 2, 3, 5 and 7, plus a lit GL_LINE_LOOP circle of width 4
 * whose vertices carry the circle's normals.  Endpoints avoid
 * pixel-boundary ties.  OpenGL 1.5 section 3.4 (line segments, wide lines).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLfloat widths[5] = { 1.0f, 2.0f, 3.0f, 5.0f, 7.0f };
    static const GLfloat cx[6] = { 45.3f, 128.2f, 211.1f, 45.3f, 128.2f, 211.1f };
    static const GLfloat cy[6] = { 200.4f, 200.4f, 200.4f, 64.3f, 64.3f, 64.3f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int f, i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT);
    common_ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
    for (f = 0; f < 5; f++) {
        glLineWidth(widths[f]);
        glBegin(GL_LINES);
        for (i = 0; i < 16; i++) {
            double a = 2.0 * CT_PI * (i + 0.3) / 16.0;
            color_index(i);
            glVertex2f(cx[f] + (GLfloat)(8.0 * cos(a)), cy[f] + (GLfloat)(8.0 * sin(a)));
            color_index(i + 3);
            glVertex2f(cx[f] + (GLfloat)(38.0 * cos(a)), cy[f] + (GLfloat)(38.0 * sin(a)));
        }
        glEnd();
    }
    glEnable(GL_LIGHTING);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 0.5f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.3f, 0.8f, 1.0f, 1.0f);
    glLineWidth(4.0f);
    glBegin(GL_LINE_LOOP);
    for (i = 0; i < 48; i++) {
        double a = 2.0 * CT_PI * i / 48.0;
        glNormal3f((GLfloat)cos(a), (GLfloat)sin(a), 0.3f);
        glVertex2f(cx[5] + (GLfloat)(33.0 * cos(a)), cy[5] + (GLfloat)(33.0 * sin(a)));
    }
    glEnd();
    glDisable(GL_LIGHTING);
    glLineWidth(1.0f);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
