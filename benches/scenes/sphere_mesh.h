/*
 * sphere_mesh.h - a UV sphere precomputed into arrays, drawn three ways
 * (immediate mode, inside a display list, glDrawElements) with exactly the
 * same triangles, for the vertex-bound benchmark scenes.
 *
 * The sphere matches ct_sphere() of c-tests/common.h: rings of latitude
 * from the bottom pole (-90 degrees, -y) to the top pole, longitude 0
 * facing +z, one GL_TRIANGLE_STRIP per stack with the upper ring's vertex
 * first, counter-clockwise seen from outside, unit outward normals.
 * The triangle list used for glDrawElements is the strips' decomposition
 * (OpenGL 1.5 section 2.6.1: triangle i of a strip is vertices i, i+1, i+2,
 * every other one with its first two vertices swapped), degenerate pole
 * triangles included, so all three paths feed the same triangles.
 */
#ifndef GL_LITE_BENCH_SPHERE_MESH_H
#define GL_LITE_BENCH_SPHERE_MESH_H

#include "bench_common.h"

typedef struct {
    int slices, stacks;
    int nverts;       /* (stacks + 1) * slices shared vertices */
    GLfloat *pos;     /* 3 floats per vertex */
    GLfloat *nrm;     /* 3 floats per vertex */
    int nindices;     /* 3 per triangle, 2 * slices triangles per stack */
    GLushort *index;  /* GL_TRIANGLES */
} SphereMesh;

/* Index of the vertex on ring r (0 = bottom pole) at longitude j. */
static CT_UNUSED int sphere_vertex(const SphereMesh *m, int r, int j)
{
    return r * m->slices + (j % m->slices);
}

/* The k-th vertex of strip (stack) i: upper ring first, as ct_sphere. */
static CT_UNUSED int sphere_strip_vertex(const SphereMesh *m, int i, int k)
{
    return sphere_vertex(m, (k % 2 == 0) ? i + 1 : i, k / 2);
}

/* Builds the mesh; returns 0 on success. */
static CT_UNUSED int sphere_build(SphereMesh *m, GLfloat radius, int slices, int stacks)
{
    int r, j, i, k, n = 0;
    m->slices = slices;
    m->stacks = stacks;
    m->nverts = (stacks + 1) * slices;
    m->nindices = 3 * 2 * slices * stacks;
    if (m->nverts > 65535)
        return 1;
    m->pos = (GLfloat *)malloc(sizeof(GLfloat) * 3 * (size_t)m->nverts);
    m->nrm = (GLfloat *)malloc(sizeof(GLfloat) * 3 * (size_t)m->nverts);
    m->index = (GLushort *)malloc(sizeof(GLushort) * (size_t)m->nindices);
    if (!m->pos || !m->nrm || !m->index)
        return 1;
    for (r = 0; r <= stacks; r++) {
        double p = (-90.0 + 180.0 * (double)r / stacks) * CT_PI / 180.0;
        double cp = cos(p), sp = sin(p);
        for (j = 0; j < slices; j++) {
            double t = 2.0 * CT_PI * (double)j / slices;
            double nx = cp * sin(t), ny = sp, nz = cp * cos(t);
            int v = sphere_vertex(m, r, j);
            m->nrm[3 * v] = (GLfloat)nx;
            m->nrm[3 * v + 1] = (GLfloat)ny;
            m->nrm[3 * v + 2] = (GLfloat)nz;
            m->pos[3 * v] = (GLfloat)(radius * nx);
            m->pos[3 * v + 1] = (GLfloat)(radius * ny);
            m->pos[3 * v + 2] = (GLfloat)(radius * nz);
        }
    }
    for (i = 0; i < stacks; i++) {
        for (k = 0; k < 2 * slices; k++) {
            int a = sphere_strip_vertex(m, i, k), b = sphere_strip_vertex(m, i, k + 1);
            int c = sphere_strip_vertex(m, i, k + 2);
            if (k % 2) {
                int s = a;
                a = b;
                b = s;
            }
            m->index[n++] = (GLushort)a;
            m->index[n++] = (GLushort)b;
            m->index[n++] = (GLushort)c;
        }
    }
    return 0;
}

static CT_UNUSED void sphere_free(SphereMesh *m)
{
    free(m->pos);
    free(m->nrm);
    free(m->index);
}

/* Triangles one sphere feeds to the pipeline. */
static CT_UNUSED long sphere_triangles(const SphereMesh *m)
{
    return (long)m->nindices / 3;
}

/* Immediate mode: one glBegin(GL_TRIANGLE_STRIP) per stack, glNormal3fv + glVertex3fv. */
static CT_UNUSED void sphere_draw_immediate(const SphereMesh *m)
{
    int i, k;
    for (i = 0; i < m->stacks; i++) {
        glBegin(GL_TRIANGLE_STRIP);
        for (k = 0; k < 2 * (m->slices + 1); k++) {
            int v = sphere_strip_vertex(m, i, k);
            glNormal3fv(m->nrm + 3 * v);
            glVertex3fv(m->pos + 3 * v);
        }
        glEnd();
    }
}

/* Sets the vertex and normal arrays to the mesh (enables both client states). */
static CT_UNUSED void sphere_bind_arrays(const SphereMesh *m)
{
    glVertexPointer(3, GL_FLOAT, 0, m->pos);
    glNormalPointer(GL_FLOAT, 0, m->nrm);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
}

/* Vertex arrays: one glDrawElements(GL_TRIANGLES) per sphere (arrays bound). */
static CT_UNUSED void sphere_draw_elements(const SphereMesh *m)
{
    glDrawElements(GL_TRIANGLES, m->nindices, GL_UNSIGNED_SHORT, m->index);
}

#endif /* GL_LITE_BENCH_SPHERE_MESH_H */
