/*
 * a_immediate.c - issue 6 scene (a): vertex-bound, immediate mode.
 * 64 spheres of 64 x 48 (393,216 lit triangles), 8 positional lights,
 * local viewer, separate specular colour, 512 x 512, each sphere sent as
 * glBegin(GL_TRIANGLE_STRIP) / glNormal3fv / glVertex3fv / glEnd
 * (OpenGL 1.5 sections 2.6 and 2.14).
 *
 * usage: a_immediate OUTPUT.png|- [FRAMES (10)] [SPHERES PER SIDE (8)]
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
    grid_lights_eight();
    if (bench_check("in the set-up"))
        return BENCH_EXIT_GL_ERROR;
    rc = bench_run(a.frames, draw);
    if (rc)
        return rc;
    return grid_end(ctx, buf, a.output);
}
