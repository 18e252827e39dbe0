/*
 * dlist_lighting.c - display lists (OpenGL 1.5 section 5.4) with lighting:
 * geometry, materials, lights and matrices compiled into lists; nested
 * glCallList; glCallLists with glListBase and several name types;
 * GL_COMPILE_AND_EXECUTE; a list whose vertices carry no colour/normal take the
 * current values at execution time; a glColor inside a list stays current
 * after it; glMaterial inside Begin/End inside a list.
 */
#include "common.h"

static void quad_grid(float size)
{
    int i, j, n = 8;
    float s = size / n;
    for (j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            glVertex3f(-size / 2 + i * s, -size / 2 + (j + 1) * s, 0.0f);
            glVertex3f(-size / 2 + i * s, -size / 2 + j * s, 0.0f);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint base, sphere, red, grid, nested, noattr;
    GLubyte ub[3];
    GLushort us[2];
    GLint idx = -1, mode = -1;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    common_perspective(40.0, 1.0, 1.0, 20.0);
    glTranslatef(0.0f, 0.0f, -9.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 2.0f, 0.0f);

    base = glGenLists(6);
    sphere = base;
    red = base + 1;
    grid = base + 2;
    nested = base + 3;
    noattr = base + 4;

    /* A sphere with its own material and specular. */
    glNewList(sphere, GL_COMPILE);
    mat4(GL_FRONT, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    draw_sphere(0.8f, 32, 16);
    glEndList();

    /* A material-only list and a translated grid with per-vertex glMaterial. */
    glNewList(red, GL_COMPILE);
    mat4(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.2f, 0.1f, 1.0f);
    glEndList();

    glNewList(grid, GL_COMPILE);
    glPushMatrix();
    glTranslatef(0.0f, -2.2f, 0.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.9f, 0.2f, 1.0f);
    glVertex3f(-2.5f, -1.0f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.1f, 0.2f, 0.9f, 1.0f);
    glVertex3f(2.5f, -1.0f, 0.0f);
    glVertex3f(0.0f, 1.5f, 0.0f);
    glEnd();
    glPopMatrix();
    glEndList();

    /* Nested: a matrix, the red material, then the sphere. */
    glNewList(nested, GL_COMPILE);
    glPushMatrix();
    glTranslatef(-1.8f, 1.0f, 0.0f);
    glCallList(red);
    glCallList(sphere);
    glPopMatrix();
    glEndList();

    /* Geometry with no normal or colour of its own (takes current values), unlit. */
    glNewList(noattr, GL_COMPILE);
    glPushMatrix();
    glTranslatef(1.8f, 1.6f, 0.0f);
    quad_grid(1.4f);
    glPopMatrix();
    glEndList();

    glGetIntegerv(GL_LIST_INDEX, &idx);
    if (idx != 0)
        return 4;

    glCallList(nested);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.8f, 0.8f, 0.2f, 1.0f);
    glPushMatrix();
    glTranslatef(0.0f, 0.6f, 0.0f);
    glCallList(sphere);
    glPopMatrix();
    glCallList(grid);

    /* glCallLists with a base and unsigned byte / unsigned short names. */
    glListBase(base);
    glPushMatrix();
    glTranslatef(1.8f, -0.4f, 0.0f);
    glScalef(0.6f, 0.6f, 0.6f);
    ub[0] = 1; /* red */
    ub[1] = 0; /* sphere */
    glCallLists(2, GL_UNSIGNED_BYTE, ub);
    glPopMatrix();
    glListBase(0);

    /* Compile-and-execute: drawn now and stored. */
    glNewList(base + 5, GL_COMPILE_AND_EXECUTE);
    glGetIntegerv(GL_LIST_MODE, &mode);
    glPushMatrix();
    glTranslatef(-1.8f, -0.8f, 0.5f);
    glScalef(0.4f, 0.4f, 0.4f);
    glCallList(sphere);
    glPopMatrix();
    glEndList();
    if (mode != GL_COMPILE_AND_EXECUTE)
        return 5;
    glPushMatrix();
    glTranslatef(0.9f, 0.0f, 0.0f);
    us[0] = (GLushort)(base + 5);
    glCallLists(1, GL_UNSIGNED_SHORT, us);
    glPopMatrix();

    /* Unlit list drawn twice with different current colours. */
    glDisable(GL_LIGHTING);
    glColor3f(0.2f, 0.8f, 0.9f);
    glCallList(noattr);
    glColor3f(0.9f, 0.6f, 0.1f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 1.0f);
    glScalef(0.5f, 0.5f, 0.5f);
    glCallList(noattr);
    glPopMatrix();

    if (!glIsList(sphere) || glIsList(base + 6))
        return 6;
    glDeleteLists(base, 6);
    if (glIsList(sphere))
        return 7;
    return common_end(ctx, buf, CT_W, CT_H, out);
}
