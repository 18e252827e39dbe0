/*
 * raster_polygon_mode.c - glPolygonMode with different front and back
 * modes.  Four viewports, each a lit torus tilted so both its outside
 * (front faces) and parts of its inside (back faces) are visible, with
 * two-sided lighting (front orange, back green) and no culling:
 *   top left:     front GL_FILL,  back GL_LINE;
 *   top right:    front GL_LINE,  back GL_POINT (point size 2);
 *   bottom left:  front GL_POINT, back GL_FILL;
 *   bottom right: GL_FRONT_AND_BACK GL_LINE.
 * OpenGL 1.5 section 3.5.4 (options controlling polygon rasterization).
 */
#include "common.h"

int main(int argc, char **argv)
{
    static const GLenum fm[4] = { GL_FILL, GL_LINE, GL_POINT, GL_LINE };
    static const GLenum bm[4] = { GL_LINE, GL_POINT, GL_FILL, GL_LINE };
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
    glEnable(GL_LIGHTING);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 2.0f, 0.0f);
    glEnable(GL_LIGHT0);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 1.0f, 0.55f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_AMBIENT_AND_DIFFUSE, 0.2f, 0.9f, 0.3f, 1.0f);
    glPointSize(2.0f);

    for (q = 0; q < 4; q++) {
        glViewport((q % 2) * 128, q < 2 ? 128 : 0, 128, 128);
        common_ortho(-1.3, 1.3, -1.3, 1.3, -10.0, 10.0);
        if (q == 3) {
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        } else {
            glPolygonMode(GL_FRONT, fm[q]);
            glPolygonMode(GL_BACK, bm[q]);
        }
        glRotatef(-62.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
        draw_torus(0.35f, 0.8f, 12, 24);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
