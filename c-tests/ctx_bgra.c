/*
 * ctx_bgra.c - an OSMESA_BGRA context: OSMesaCreateContextExt(OSMESA_BGRA,
 * 24, 0, 0, NULL), client buffer in B, G, R, A byte order.  The demo scene
 * is rendered, and after glFinish the program converts the buffer to RGBA
 * for the PNG, which must match the RGBA programs' image.
 * OSMesaGetIntegerv(OSMESA_FORMAT) must report OSMESA_BGRA.  OSMesa API.
 */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf, *img;
    OSMesaContext ctx;
    GLint fmt = 0;
    int i, rc;

    if (!out)
        return 2;
    ctx = OSMesaCreateContextExt(OSMESA_BGRA, 24, 0, 0, NULL);
    if (!ctx)
        return 1;
    buf = (unsigned char *)calloc(CT_W * CT_H, 4);
    img = (unsigned char *)malloc(CT_W * CT_H * 4);
    if (!buf || !img)
        return 1;
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, CT_W, CT_H))
        return 1;
    OSMesaGetIntegerv(OSMESA_FORMAT, &fmt);
    if (fmt != OSMESA_BGRA) {
        fprintf(stderr, "OSMESA_FORMAT = 0x%x\n", (unsigned int)fmt);
        return 1;
    }
    glViewport(0, 0, CT_W, CT_H);
    glClearColor(0.2f, 0.0f, 0.3f, 1.0f);
    draw_demo_scene();
    glFinish();
    for (i = 0; i < CT_W * CT_H; i++) {
        img[i * 4] = buf[i * 4 + 2];
        img[i * 4 + 1] = buf[i * 4 + 1];
        img[i * 4 + 2] = buf[i * 4];
        img[i * 4 + 3] = buf[i * 4 + 3];
    }
    rc = common_end_image(ctx, buf, CT_W, CT_H, out, img, 1);
    free(img);
    return rc;
}
