// Double-buffered: every glutSolid shape lit, one per cell of a 3x3 grid (sphere, cube, torus, cone, teapot, four Platonic solids).
#include <GL/glut.h>
#include "glut_common.h"

static void material(float r, float g, float b)
{
    GLfloat diffuse[4];
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    diffuse[0] = r;
    diffuse[1] = g;
    diffuse[2] = b;
    diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

static void init(void)
{
    GLfloat pos0[] = { -1.0f, 1.0f, 1.0f, 0.0f };
    GLfloat pos1[] = { 3.0f, -2.0f, 2.0f, 1.0f };
    GLfloat dim[] = { 0.5f, 0.5f, 0.6f, 1.0f };
    GLfloat ambient[] = { 0.15f, 0.15f, 0.15f, 1.0f };

    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_POSITION, pos0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, dim);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static void cell(int i)
{
    float x = (float)(i % 3) - 1.0f;
    float y = 1.0f - (float)(i / 3);
    glPushMatrix();
    glTranslatef(x * 2.2f, y * 2.2f, 0.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(30.0f + 10.0f * (float)i, 0.0f, 1.0f, 0.0f);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    cell(0); material(0.9f, 0.2f, 0.2f); glutSolidSphere(0.8, 20, 16); glPopMatrix();
    cell(1); material(0.2f, 0.8f, 0.2f); glutSolidCube(1.2); glPopMatrix();
    cell(2); material(0.2f, 0.3f, 0.9f); glutSolidTorus(0.25, 0.6, 16, 24); glPopMatrix();
    cell(3); material(0.9f, 0.8f, 0.2f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); glTranslatef(0.0f, 0.0f, -0.6f);
    glutSolidCone(0.7, 1.3, 18, 6); glPopMatrix();
    cell(4); material(0.8f, 0.5f, 0.3f); glutSolidTeapot(0.6); glPopMatrix();
    cell(5); material(0.7f, 0.2f, 0.8f); glScalef(0.8f, 0.8f, 0.8f); glutSolidTetrahedron(); glPopMatrix();
    cell(6); material(0.2f, 0.8f, 0.8f); glScalef(0.8f, 0.8f, 0.8f); glutSolidOctahedron(); glPopMatrix();
    cell(7); material(0.9f, 0.9f, 0.9f); glScalef(0.5f, 0.5f, 0.5f); glutSolidDodecahedron(); glPopMatrix();
    cell(8); material(0.9f, 0.4f, 0.6f); glScalef(0.85f, 0.85f, 0.85f); glutSolidIcosahedron(); glPopMatrix();

    ref_capture(1);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 9.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("solid shapes");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
