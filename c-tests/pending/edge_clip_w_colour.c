/*
 * edge_clip_w_colour.c - perspective-correct colour towards a vertex with w
 * near 0 (issue 7).  Triangles whose first vertex has w = 1e-30, 1e-4, 3e-4
 * and 1e-3 (the others w = 1), a different colour at each vertex.  Mesa's
 * colours match the exact perspective-correct value to half a level.
 * PENDING: gl_lite's attribute planes (src/raster/triangle.rs), evaluated
 * relative to one vertex in f32, lose precision when the vertices' 1/w differ
 * by more than ~100x (up to 27 levels at w = 1e-4 in a 64-pixel viewport);
 * see tests/stability.rs, colour_towards_a_vertex_with_w_near_zero_is_accurate.
 * Move this file up to c-tests/ once that is fixed; run it with
 * GL_LITE_CONFORMANCE_DIR=c-tests/pending.
 */
#include "../edge_common.h"

int main(int argc, char **argv)
{
    static const GLfloat w[4] = { 1e-30f, 1e-4f, 3e-4f, 1e-3f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    int t;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (t = 0; t < 4; t++) {
        edge_tile(2, 2, t);
        common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
        glBegin(GL_TRIANGLES);
        glColor3f(1.0f, 0.9f, 0.1f);
        glVertex4f(0.1f, 0.1f, 0.0f, w[t]);
        glColor3f(0.1f, 0.5f, 1.0f);
        glVertex4f(1.0f, 0.0f, 0.0f, 1.0f);
        glColor3f(1.0f, 0.2f, 0.5f);
        glVertex4f(0.0f, 1.0f, 0.0f, 1.0f);
        glEnd();
    }
    return common_end(ctx, buf, CT_W, CT_H, out);
}
