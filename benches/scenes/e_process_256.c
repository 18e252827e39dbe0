/*
 * e_process_256.c - issue 6 scene (e): a whole short-lived process.
 * Starts, creates a 256 x 256 OSMesa context, renders one lit frame (the
 * demo scene of c-tests/common.h: floor, sphere, torus and cube, two
 * lights, about 9k triangles), reads it back with glReadPixels and exits.
 * The runner times the whole process from spawn to exit and records its
 * peak memory; frame_ms is printed for information.
 *
 * usage: e_process_256 OUTPUT.png|- [FRAMES (1)]
 */
#include "bench_common.h"

static void draw(void)
{
    draw_demo_scene();
}

int main(int argc, char **argv)
{
    BenchArgs a;
    unsigned char *buf, *img;
    OSMesaContext ctx;
    int rc;

    if (bench_args(argc, argv, 1, 1, &a))
        return BENCH_EXIT_USAGE;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return BENCH_EXIT_SETUP;
    img = (unsigned char *)malloc((size_t)CT_W * CT_H * 4);
    if (!img)
        return BENCH_EXIT_SETUP;
    bench_print_renderer();
    rc = bench_run(a.frames, draw);
    if (rc)
        return rc;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, CT_W, CT_H, GL_RGBA, GL_UNSIGNED_BYTE, img);
    rc = bench_end(ctx, buf, CT_W, CT_H, a.output, img);
    free(img);
    return rc;
}
