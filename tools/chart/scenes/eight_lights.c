/* Scene (c): a sphere under eight lights of every kind (directional, positional with each
 * attenuation term, spotlights), local viewer, separate specular colour. Parameters: params.h,
 * EGT_*. */
// LINK -lGLU
#include <GL/glu.h>
#include "osmesa_main.h"

static GLUquadric *quad;

static void scene_setup(const struct chart_args *a)
{
    const float lights[] = {EGT_LIGHTS};
    const float mat[] = {EGT_MATERIAL};
    const float model[] = {EGT_MODEL};
    (void)a;
    chart_lighting(lights, EGT_NLIGHTS, mat, model);
    quad = gluNewQuadric();
}

static void scene_draw(const struct chart_args *a)
{
    const float g[] = {EGT_GEOM};
    (void)a;
    chart_place(g[0], g[1]);
    gluSphere(quad, g[2], (int)g[3], (int)g[3]);
}
