/*
 * ctx_y_up.c - OSMesaPixelStore(OSMESA_Y_UP, 0): OSMesa stores the image
 * top row first in the client buffer.  The demo scene is rendered and the
 * buffer written with bottom_up = 0, so the PNG must look exactly like the
 * scene rendered with the default bottom-up layout (read_rgba.c).
 * OSMesaGetIntegerv(OSMESA_Y_UP) must report 0.  OSMesa API.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLint yup = -1;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    OSMesaGetIntegerv(OSMESA_Y_UP, &yup);
    if (yup != 0) {
        fprintf(stderr, "OSMESA_Y_UP = %d\n", (int)yup);
        return 1;
    }
    draw_demo_scene();
    return common_end_rows(ctx, buf, CT_W, CT_H, out, 0);
}
