/*
 * edge_lists_arrays.c - display-list and vertex-array calls with bad names,
 * modes, counts, sizes, strides and types (issue 7).  Every bad call raises
 * the error OpenGL 1.5 gives it (section 5.4 for lists, 2.8 for arrays),
 * changes nothing and draws nothing; each check is a square (green pass, red
 * fail).  Only cases where the spec and Mesa agree are here; in
 * tests/stability.rs only: a NULL name array for glCallLists (Mesa raises
 * nothing) and negative array strides (Mesa 22.3 llvmpipe crashes in the next
 * glDrawArrays after glVertexPointer or glNormalPointer with a negative stride).
 * Below the squares: a lit triangle strip from a display list compiled around
 * the rejected list calls (left), and the same strip from vertex arrays drawn
 * after the rejected array calls (right).
 */
#include "edge_common.h"

#define BAD 0x1234
#define STRIP 10

static GLfloat positions[2 * (STRIP + 1)][3];
static GLfloat normals[2 * (STRIP + 1)][3];

static void expect(GLenum want)
{
    edge_check(edge_error() == want);
}

static void strip_data(void)
{
    int i;
    for (i = 0; i <= STRIP; i++) {
        GLfloat x = -0.9f + 1.8f * (GLfloat)i / (GLfloat)STRIP;
        GLfloat nz = 0.6f + 0.4f * (GLfloat)i / (GLfloat)STRIP;
        positions[2 * i][0] = x;
        positions[2 * i][1] = 0.9f;
        positions[2 * i][2] = 0.0f;
        positions[2 * i + 1][0] = x;
        positions[2 * i + 1][1] = -0.9f;
        positions[2 * i + 1][2] = 0.0f;
        normals[2 * i][0] = normals[2 * i + 1][0] = x * 0.5f;
        normals[2 * i][1] = normals[2 * i + 1][1] = 0.2f;
        normals[2 * i][2] = normals[2 * i + 1][2] = nz;
    }
}

static void immediate_strip(void)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 2 * (STRIP + 1); i++) {
        glNormal3fv(normals[i]);
        glVertex3fv(positions[i]);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint base, names[2] = { 0, 0 };
    GLushort idx[3] = { 0, 1, 2 };
    GLint iv[4];

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    edge_lighting();
    strip_data();

    /* Display lists (section 5.4). */
    glNewList(0, GL_COMPILE);
    expect(GL_INVALID_VALUE);
    glNewList(1, BAD);
    expect(GL_INVALID_ENUM);
    edge_check(glIsList(1) == GL_FALSE);
    glEndList();
    expect(GL_INVALID_OPERATION);
    edge_check(glGenLists(-1) == 0);
    expect(GL_INVALID_VALUE);
    base = glGenLists(2);
    edge_check(base != 0);
    glNewList(base, GL_COMPILE);
    glNewList(base + 1, GL_COMPILE);
    expect(GL_INVALID_OPERATION);
    immediate_strip();
    glEndList();
    expect(GL_NO_ERROR);
    edge_check(glIsList(base) == GL_TRUE);
    glDeleteLists(base, -1);
    expect(GL_INVALID_VALUE);
    edge_check(glIsList(base) == GL_TRUE);
    glCallLists(1, BAD, names);
    expect(GL_INVALID_ENUM);
    glCallLists(-1, GL_UNSIGNED_INT, names);
    expect(GL_INVALID_VALUE);
    glCallList(base + 1); /* empty name: nothing */
    glCallList(0x7fffffff);
    expect(GL_NO_ERROR);

    /* Vertex arrays (section 2.8). */
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);
    glVertexPointer(1, GL_FLOAT, 0, positions);
    expect(GL_INVALID_VALUE);
    glVertexPointer(5, GL_FLOAT, 0, positions);
    expect(GL_INVALID_VALUE);
    glVertexPointer(3, BAD, 0, positions);
    expect(GL_INVALID_ENUM);
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, iv);
    edge_check(iv[0] == 3);
    glGetIntegerv(GL_VERTEX_ARRAY_STRIDE, iv);
    edge_check(iv[0] == 0);
    glNormalPointer(GL_UNSIGNED_BYTE, 0, normals);
    expect(GL_INVALID_ENUM);
    glColorPointer(2, GL_FLOAT, 0, positions);
    expect(GL_INVALID_VALUE);
    glTexCoordPointer(5, GL_FLOAT, 0, positions);
    expect(GL_INVALID_VALUE);
    glInterleavedArrays(BAD, 0, positions);
    expect(GL_INVALID_ENUM);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glDrawArrays(BAD, 0, 3);
    expect(GL_INVALID_ENUM);
    glDrawArrays(GL_TRIANGLES, 0, -1);
    expect(GL_INVALID_VALUE);
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx);
    expect(GL_INVALID_ENUM);
    glDrawElements(GL_TRIANGLES, -3, GL_UNSIGNED_SHORT, idx);
    expect(GL_INVALID_VALUE);
    glDrawElements(BAD, 3, GL_UNSIGNED_SHORT, idx);
    expect(GL_INVALID_ENUM);
    glDrawRangeElements(GL_TRIANGLES, 2, 1, 3, GL_UNSIGNED_SHORT, idx);
    expect(GL_INVALID_VALUE);
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    expect(GL_INVALID_OPERATION);
    glEnableClientState(BAD);
    expect(GL_INVALID_ENUM);
    edge_check(glIsEnabled(GL_VERTEX_ARRAY) == GL_TRUE);

    /* What the rejected calls left: the list and the arrays draw the same strip. */
    common_ortho(-1.0, 1.0, -1.0, 1.0, -10.0, 10.0);
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 0.5f, 1.0f, 0.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16.0f);
    glViewport(0, 0, CT_W / 2, CT_H / 2);
    glCallList(base);
    glViewport(CT_W / 2, 0, CT_W / 2, CT_H / 2);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 2 * (STRIP + 1));
    expect(GL_NO_ERROR);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    edge_draw_checks();
    return common_end(ctx, buf, CT_W, CT_H, out);
}
