// Double-buffered: every glutWire shape, unlit coloured lines in a 3x3 grid.
#include <GL/glut.h>
#include "glut_common.h"

static void cell(int i)
{
    float x = (float)(i % 3) - 1.0f;
    float y = 1.0f - (float)(i / 3);
    glPushMatrix();
    glTranslatef(x * 2.2f, y * 2.2f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    cell(0); glColor3f(1.0f, 0.4f, 0.4f); glutWireSphere(0.8, 12, 8); glPopMatrix();
    cell(1); glColor3f(0.4f, 1.0f, 0.4f); glutWireCube(1.2); glPopMatrix();
    cell(2); glColor3f(0.5f, 0.6f, 1.0f); glutWireTorus(0.25, 0.6, 8, 14); glPopMatrix();
    cell(3); glColor3f(1.0f, 1.0f, 0.3f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f); glTranslatef(0.0f, 0.0f, -0.6f);
    glutWireCone(0.7, 1.3, 12, 4); glPopMatrix();
    cell(4); glColor3f(1.0f, 0.7f, 0.4f); glutWireTeapot(0.6); glPopMatrix();
    cell(5); glColor3f(0.9f, 0.4f, 1.0f); glScalef(0.8f, 0.8f, 0.8f); glutWireTetrahedron(); glPopMatrix();
    cell(6); glColor3f(0.4f, 1.0f, 1.0f); glScalef(0.8f, 0.8f, 0.8f); glutWireOctahedron(); glPopMatrix();
    cell(7); glColor3f(1.0f, 1.0f, 1.0f); glScalef(0.5f, 0.5f, 0.5f); glutWireDodecahedron(); glPopMatrix();
    cell(8); glColor3f(1.0f, 0.5f, 0.7f); glScalef(0.85f, 0.85f, 0.85f); glutWireIcosahedron(); glPopMatrix();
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
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("wire shapes");
    GC_CLEAR_BACKGROUND();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
