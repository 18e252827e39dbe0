/*
 * edge_invalid_enum.c - invalid enums (issue 7).  Every call raises
 * GL_INVALID_ENUM and changes nothing: each check (drawn as a square, green
 * pass, red fail) tests the error and then the state it would have changed,
 * queried back.  Only cases where OpenGL 1.5 and Mesa agree are here; the
 * others (glLightf/glMaterialf with a vector pname, glReadPixels with a bad
 * format, GL_CLIP_PLANE6) are in tests/stability.rs.  Below the squares a lit
 * sphere drawn with the state the invalid calls did not change.
 */
#include "edge_common.h"

#define BAD 0x1234

static void expect_enum(void)
{
    edge_check(edge_error() == GL_INVALID_ENUM);
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLfloat v[16] = { 0.9f, 0.1f, 0.1f, 1.0f }, f[16];
    GLint iv[4];
    unsigned char px[64];
    int i;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    edge_lighting();

    glEnable(BAD);
    expect_enum();
    glEnable(GL_LIGHT0 + 8);
    expect_enum();
    glDisable(BAD);
    expect_enum();
    edge_check(glIsEnabled(BAD) == GL_FALSE);
    expect_enum();
    glMatrixMode(BAD);
    expect_enum();
    glGetIntegerv(GL_MATRIX_MODE, iv);
    edge_check(iv[0] == GL_MODELVIEW);
    glShadeModel(BAD);
    expect_enum();
    glGetIntegerv(GL_SHADE_MODEL, iv);
    edge_check(iv[0] == GL_SMOOTH);
    glDepthFunc(BAD);
    expect_enum();
    glGetIntegerv(GL_DEPTH_FUNC, iv);
    edge_check(iv[0] == GL_LESS);
    glCullFace(BAD);
    expect_enum();
    glFrontFace(BAD);
    expect_enum();
    glGetIntegerv(GL_FRONT_FACE, iv);
    edge_check(iv[0] == GL_CCW);
    glPolygonMode(GL_FRONT, BAD);
    expect_enum();
    glPolygonMode(BAD, GL_LINE);
    expect_enum();
    glGetIntegerv(GL_POLYGON_MODE, iv);
    edge_check(iv[0] == GL_FILL && iv[1] == GL_FILL);
    glColorMaterial(GL_FRONT, BAD);
    expect_enum();
    glColorMaterial(BAD, GL_DIFFUSE);
    expect_enum();
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv);
    edge_check(iv[0] == GL_AMBIENT_AND_DIFFUSE);
    glLightModelf(BAD, 1.0f);
    expect_enum();
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, BAD);
    expect_enum();
    glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
    expect_enum();
    glLightfv(GL_LIGHT0, GL_SHININESS, v);
    expect_enum();
    glMaterialfv(GL_FRONT, GL_POSITION, v);
    expect_enum();
    glMaterialfv(BAD, GL_DIFFUSE, v);
    expect_enum();
    glGetLightfv(GL_LIGHT0, GL_DIFFUSE, f);
    edge_check(f[0] == 1.0f && f[1] == 1.0f);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, f);
    edge_check(f[0] == 0.6f && f[1] == 0.4f);
    glBegin(BAD);
    expect_enum();
    glHint(BAD, GL_NICEST);
    expect_enum();
    glHint(GL_FOG_HINT, BAD);
    expect_enum();
    glPixelStorei(BAD, 1);
    expect_enum();
    edge_check(glGetString(BAD) == NULL);
    expect_enum();
    for (i = 0; i < 16; i++)
        f[i] = 7.0f;
    glGetFloatv(BAD, f);
    expect_enum();
    edge_check(f[0] == 7.0f);
    glGetLightfv(GL_LIGHT0, BAD, f);
    expect_enum();
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, f);
    expect_enum();
    edge_check(f[0] == 7.0f);
    memset(px, 7, sizeof px);
    glReadPixels(0, 0, 1, 1, GL_RGBA, BAD, px);
    expect_enum();
    edge_check(px[0] == 7);
    glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, f);
    expect_enum();

    /* The state survived: a lit sphere below the squares. */
    glViewport(64, 0, 128, 128);
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    glEnable(GL_DEPTH_TEST);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    draw_sphere(0.9f, 32, 16);
    edge_draw_checks();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
