/*
 * tess_polygons.c - the GLU polygon tessellator (GLU 1.3 chapter 5) through
 * <GL/glu.h>: a concave polygon given with the GLU 1.1 calls
 * (gluBeginPolygon / gluEndPolygon), a self-intersecting five-point star
 * under GLU_TESS_WINDING_ODD (points only) and GLU_TESS_WINDING_NONZERO (the
 * whole star; the crossings are made by the combine callback), a square
 * with a square hole, lit, nested contours under GLU_TESS_WINDING_ABS_GEQ_TWO
 * with gluTessNormal(0, 0, -1), the square with its hole again with an
 * edge-flag callback in glPolygonMode(GL_LINE) (only the polygon boundary is
 * drawn), and the star's boundary (GLU_TESS_BOUNDARY_ONLY) as line loops.
 *
 * Tessellators triangulate differently (Mesa's libGLU versus gl_lite's), so
 * every polygon is drawn in one constant colour (unlit, or lit with a
 * directional light and one normal, which is constant too): the image then
 * depends only on the region covered and on the boundary edges, not on the
 * triangles chosen.
 */
// LINK -lGLU
#include "common.h"
#include <GL/glu.h>

static GLdouble pool[64][3];
static int pooled = 0;
static int errors = 0;

static void GLAPIENTRY on_combine(GLdouble c[3], void *d[4], GLfloat w[4], void **out)
{
    (void)d;
    (void)w;
    if (pooled >= 64) {
        *out = NULL;
        return;
    }
    pool[pooled][0] = c[0];
    pool[pooled][1] = c[1];
    pool[pooled][2] = c[2];
    *out = pool[pooled++];
}

static void GLAPIENTRY on_error(GLenum e)
{
    fprintf(stderr, "tessellation error %u: %s\n", (unsigned int)e, (const char *)gluErrorString(e));
    errors++;
}

/* The vertex data is the GLdouble[3] location itself, so glVertex3dv is the
 * vertex callback, as in the Red Book. */
static void contour(GLUtesselator *t, GLdouble (*v)[3], int n)
{
    int i;
    gluTessBeginContour(t);
    for (i = 0; i < n; i++)
        gluTessVertex(t, v[i], v[i]);
    gluTessEndContour(t);
}

static GLdouble concave[8][3] = {
    { 0.1, 0.1, 0 }, { 1.9, 0.1, 0 }, { 1.9, 1.9, 0 }, { 1.4, 1.9, 0 },
    { 1.4, 0.7, 0 }, { 0.9, 1.6, 0 }, { 0.5, 0.6, 0 }, { 0.1, 1.7, 0 } };
static GLdouble star[5][3];
static GLdouble outer[4][3] = { { 0.15, 0.15, 0 }, { 1.85, 0.15, 0 }, { 1.85, 1.85, 0 }, { 0.15, 1.85, 0 } };
static GLdouble hole[4][3] = { { 0.6, 0.6, 0 }, { 0.6, 1.4, 0 }, { 1.4, 1.4, 0 }, { 1.4, 0.6, 0 } };
static GLdouble nest[3][4][3];

static void tess_star(GLUtesselator *t, GLenum rule)
{
    gluTessProperty(t, GLU_TESS_WINDING_RULE, rule);
    gluTessBeginPolygon(t, NULL);
    contour(t, star, 5);
    gluTessEndPolygon(t);
}

static void at(int cell)
{
    glLoadIdentity();
    glTranslatef((GLfloat)(2 * (cell % 3)), (GLfloat)(2 * (1 - cell / 3)), 0.0f);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLUtesselator *t;
    GLdouble value = 0.0;
    int i, k;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 16, &buf);
    if (!ctx)
        return 1;
    for (i = 0; i < 5; i++) {
        double a = (90.0 + 144.0 * i) * CT_PI / 180.0;
        star[i][0] = 1.0 + 0.9 * cos(a);
        star[i][1] = 1.0 + 0.9 * sin(a) - 0.08;
        star[i][2] = 0.0;
    }
    for (k = 0; k < 3; k++) {
        double h = 0.85 - 0.27 * k;
        GLdouble sq[4][2];
        sq[0][0] = -h; sq[0][1] = -h;
        sq[1][0] = h; sq[1][1] = -h;
        sq[2][0] = h; sq[2][1] = h;
        sq[3][0] = -h; sq[3][1] = h;
        for (i = 0; i < 4; i++) {
            nest[k][i][0] = 1.0 + sq[i][0];
            nest[k][i][1] = 1.0 + sq[i][1];
            nest[k][i][2] = 0.0;
        }
    }

    common_ortho(0.0, 6.0, 0.0, 4.0, -1.0, 1.0);
    glViewport(0, 32, 256, 171);
    glClear(GL_COLOR_BUFFER_BIT);

    t = gluNewTess();
    gluTessCallback(t, GLU_TESS_BEGIN, (_GLUfuncptr)glBegin);
    gluTessCallback(t, GLU_TESS_VERTEX, (_GLUfuncptr)glVertex3dv);
    gluTessCallback(t, GLU_TESS_END, (_GLUfuncptr)glEnd);
    gluTessCallback(t, GLU_TESS_COMBINE, (_GLUfuncptr)on_combine);
    gluTessCallback(t, GLU_TESS_ERROR, (_GLUfuncptr)on_error);

    /* 0: concave, GLU 1.1 interface. */
    at(0);
    glColor3f(1.0f, 0.45f, 0.3f);
    gluBeginPolygon(t);
    for (i = 0; i < 8; i++)
        gluTessVertex(t, concave[i], concave[i]);
    gluEndPolygon(t);

    /* 1, 2: the star, odd and nonzero. */
    at(1);
    glColor3f(1.0f, 0.9f, 0.2f);
    tess_star(t, GLU_TESS_WINDING_ODD);
    at(2);
    glColor3f(0.3f, 0.9f, 1.0f);
    tess_star(t, GLU_TESS_WINDING_NONZERO);
    gluGetTessProperty(t, GLU_TESS_WINDING_RULE, &value);
    if (value != GLU_TESS_WINDING_NONZERO) {
        fprintf(stderr, "winding rule reads back as %g\n", value);
        errors++;
    }

    /* 3: square with a hole, lit (one normal, directional light). */
    at(3);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.3f, 0.5f, 1.0f, 0.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.4f, 0.9f, 0.5f, 1.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessBeginPolygon(t, NULL);
    contour(t, outer, 4);
    contour(t, hole, 4);
    gluTessEndPolygon(t);
    glDisable(GL_LIGHTING);

    /* 4: nested squares, windings -1, -2, -3 seen along -z: the middle and
     * inner squares are interior under ABS_GEQ_TWO. */
    at(4);
    glColor3f(0.8f, 0.4f, 1.0f);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ABS_GEQ_TWO);
    gluTessNormal(t, 0.0, 0.0, -1.0);
    gluTessBeginPolygon(t, NULL);
    for (k = 0; k < 3; k++)
        contour(t, nest[k], 4);
    gluTessEndPolygon(t);
    gluTessNormal(t, 0.0, 0.0, 0.0);

    /* 5: the square with its hole as outlines (edge flags), and the star's
     * boundary as line loops. */
    at(5);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, (_GLUfuncptr)glEdgeFlag);
    gluTessProperty(t, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessBeginPolygon(t, NULL);
    contour(t, outer, 4);
    contour(t, hole, 4);
    gluTessEndPolygon(t);
    gluTessCallback(t, GLU_TESS_EDGE_FLAG, NULL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glColor3f(1.0f, 0.5f, 0.8f);
    gluTessProperty(t, GLU_TESS_BOUNDARY_ONLY, GL_TRUE);
    glScalef(0.4f, 0.4f, 1.0f);
    glTranslatef(1.5f, 1.6f, 0.0f);
    tess_star(t, GLU_TESS_WINDING_NONZERO);

    gluDeleteTess(t);
    if (errors)
        return 4;
    return common_end(ctx, buf, CT_W, CT_H, out);
}
