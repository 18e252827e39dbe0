/*
 * recorder.c - LD_PRELOAD library that records the vertex stream a program
 * sends to GL (tests/glut.rs, streams test).
 *
 * It replaces the immediate-mode and vertex-array entry points that freeglut
 * and libGLU use and draws nothing. Every vertex is written with the current
 * normal and texture coordinate, as bit patterns of the floats, so streams
 * from freeglut's glDrawElements and from immediate mode compare exactly:
 *     B <mode>
 *     V <x> <y> <z> <nx> <ny> <nz> <s> <t>      (hex IEEE-754 bits)
 *     E
 * glPassThrough(k) writes "# k" (the driver marks each shape with it).
 * Output: the file named by RECORDER_OUT.
 */
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static FILE *out;
static float cur_n[3] = { 0.0f, 0.0f, 1.0f };
static float cur_t[2] = { 0.0f, 0.0f };
static const char *v_ptr, *n_ptr, *t_ptr;
static int v_stride, n_stride, t_stride;
static int v_on, n_on, t_on;

static FILE *rec(void)
{
    if (!out) {
        const char *p = getenv("RECORDER_OUT");
        out = fopen(p ? p : "recorder.txt", "w");
        if (!out)
            exit(3);
    }
    return out;
}

static unsigned int bits(float f)
{
    unsigned int u;
    memcpy(&u, &f, sizeof u);
    return u;
}

void glPassThrough(GLfloat token) { fprintf(rec(), "# %d\n", (int)token); }
void glBegin(GLenum mode) { fprintf(rec(), "B %u\n", mode); }
void glEnd(void) { fprintf(rec(), "E\n"); }
void glNormal3f(GLfloat x, GLfloat y, GLfloat z) { cur_n[0] = x; cur_n[1] = y; cur_n[2] = z; }
void glNormal3fv(const GLfloat *v) { glNormal3f(v[0], v[1], v[2]); }
void glTexCoord2f(GLfloat s, GLfloat t) { cur_t[0] = s; cur_t[1] = t; }
void glTexCoord2fv(const GLfloat *v) { glTexCoord2f(v[0], v[1]); }

void glVertex3f(GLfloat x, GLfloat y, GLfloat z)
{
    fprintf(rec(), "V %08x %08x %08x %08x %08x %08x %08x %08x\n", bits(x), bits(y), bits(z),
            bits(cur_n[0]), bits(cur_n[1]), bits(cur_n[2]), bits(cur_t[0]), bits(cur_t[1]));
}
void glVertex3fv(const GLfloat *v) { glVertex3f(v[0], v[1], v[2]); }

void glEnableClientState(GLenum a)
{
    if (a == GL_VERTEX_ARRAY) v_on = 1;
    if (a == GL_NORMAL_ARRAY) n_on = 1;
    if (a == GL_TEXTURE_COORD_ARRAY) t_on = 1;
}
void glDisableClientState(GLenum a)
{
    if (a == GL_VERTEX_ARRAY) v_on = 0;
    if (a == GL_NORMAL_ARRAY) n_on = 0;
    if (a == GL_TEXTURE_COORD_ARRAY) t_on = 0;
}
void glVertexPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *p)
{
    (void)size; (void)type;
    v_ptr = (const char *)p; v_stride = stride ? stride : 12;
}
void glNormalPointer(GLenum type, GLsizei stride, const GLvoid *p)
{
    (void)type;
    n_ptr = (const char *)p; n_stride = stride ? stride : 12;
}
void glTexCoordPointer(GLint size, GLenum type, GLsizei stride, const GLvoid *p)
{
    (void)size; (void)type;
    t_ptr = (const char *)p; t_stride = stride ? stride : 8;
}

static void element(int i)
{
    if (t_on) glTexCoord2fv((const GLfloat *)(t_ptr + i * t_stride));
    if (n_on) glNormal3fv((const GLfloat *)(n_ptr + i * n_stride));
    if (v_on) glVertex3fv((const GLfloat *)(v_ptr + i * v_stride));
}

void glDrawArrays(GLenum mode, GLint first, GLsizei count)
{
    int i;
    glBegin(mode);
    for (i = first; i < first + count; i++)
        element(i);
    glEnd();
}

void glDrawElements(GLenum mode, GLsizei count, GLenum type, const GLvoid *idx)
{
    int i;
    glBegin(mode);
    for (i = 0; i < count; i++)
        element(type == GL_UNSIGNED_SHORT ? ((const GLushort *)idx)[i]
                : type == GL_UNSIGNED_INT ? (int)((const GLuint *)idx)[i]
                : ((const GLubyte *)idx)[i]);
    glEnd();
}
