/* Scene (b): a large tilted plane drawn as a few big quads, lit by a close positional light and
 * a spotlight whose cone falls between the vertices. Parameters: params.h, PLN_*. */
#include "osmesa_main.h"

static void scene_setup(const struct chart_args *a)
{
    const float lights[] = {PLN_LIGHTS};
    const float mat[] = {PLN_MATERIAL};
    const float model[] = {PLN_MODEL};
    (void)a;
    chart_lighting(lights, PLN_NLIGHTS, mat, model);
}

static void scene_draw(const struct chart_args *a)
{
    const float g[] = {PLN_GEOM};
    const float half = g[2];
    const int n = (int)g[3];
    int i, j;
    (void)a;
    chart_place(g[0], g[1]);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_QUADS);
    for (j = 0; j < n; j++) {
        for (i = 0; i < n; i++) {
            float x0 = -half + 2.0f * half * (float)i / (float)n;
            float x1 = -half + 2.0f * half * (float)(i + 1) / (float)n;
            float y0 = -half + 2.0f * half * (float)j / (float)n;
            float y1 = -half + 2.0f * half * (float)(j + 1) / (float)n;
            glVertex3f(x0, y0, 0.0f);
            glVertex3f(x1, y0, 0.0f);
            glVertex3f(x1, y1, 0.0f);
            glVertex3f(x0, y1, 0.0f);
        }
    }
    glEnd();
}
