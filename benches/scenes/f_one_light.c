/*
 * f_one_light.c - issue 6 scene (f): the "fastest lighting" case.
 * The geometry and submission of scene (a) (64 spheres of 64 x 48,
 * immediate mode, 512 x 512) lit by a single directional light with an
 * infinite viewer and a single specular colour, so the half vector is
 * constant (OpenGL 1.5 section 2.14.1).  Compare with a_immediate.
 *
 * usage: f_one_light OUTPUT.png|- [FRAMES (10)] [SPHERES PER SIDE (8)]
 */
#include "sphere_grid.h"

static void sphere(void)
{
    sphere_draw_immediate(&grid_mesh);
}

static void draw(void)
{
    grid_draw(sphere);
}

int main(int argc, char **argv)
{
    BenchArgs a;
    unsigned char *buf;
    OSMesaContext ctx;
    int rc;

    if (bench_args(argc, argv, GRID_DEFAULT_FRAMES, GRID_DEFAULT_SIDE, &a))
        return BENCH_EXIT_USAGE;
    ctx = grid_begin(a.detail, &buf);
    if (!ctx)
        return BENCH_EXIT_SETUP;
    grid_view();
    grid_light_one();
    if (bench_check("in the set-up"))
        return BENCH_EXIT_GL_ERROR;
    rc = bench_run(a.frames, draw);
    if (rc)
        return rc;
    return grid_end(ctx, buf, a.output);
}
