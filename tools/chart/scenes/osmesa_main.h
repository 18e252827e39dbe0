/*
 * osmesa_main.h - main() of the OSMesa scene programs. A program defines
 *   static void scene_setup(const struct chart_args *a);  (once, after the context exists)
 *   static void scene_draw(const struct chart_args *a);   (each frame, after the clear)
 * then includes this file. The frames go into an RGBA OSMesa client buffer with a 24-bit depth
 * buffer; glFinish ends each frame (OSMesa copies the image into the buffer there).
 */
#ifndef CHART_OSMESA_MAIN_H
#define CHART_OSMESA_MAIN_H

#include <GL/osmesa.h>
#include "chart_common.h"

static void scene_setup(const struct chart_args *a);
static void scene_draw(const struct chart_args *a);

#ifndef SCENE_DEFAULT_SLICES
#define SCENE_DEFAULT_SLICES 16
#endif

int main(int argc, char **argv)
{
    struct chart_args a = chart_parse(argc, argv, SCENE_DEFAULT_SLICES);
    unsigned char *buf = calloc((size_t)a.size * (size_t)a.size, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    int f, bad;
    if (!buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, a.size, a.size)) {
        fprintf(stderr, "%s: no OSMesa context\n", argv[0]);
        return 1;
    }
    glViewport(0, 0, a.size, a.size);
    chart_projection();
    scene_setup(&a);
    for (f = 0; f < a.frames; f++) {
        chart_frame_start(f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene_draw(&a);
        glFinish();
    }
    chart_report();
    bad = chart_gl_ok(argv[0]);
    bad |= chart_write_ppm(a.out, buf, a.size, a.size);
    OSMesaDestroyContext(ctx);
    free(buf);
    return bad;
}

#endif
