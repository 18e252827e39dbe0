// Four viewports, each with its own gluLookAt eye around a lit scene of a torus, a cube and a dodecahedron (single-buffered, glFinish).
#include <GL/glut.h>
#include "glut_common.h"

static int win_w, win_h;

static void scene(void)
{
    glColor3f(0.9f, 0.5f, 0.2f);
    glutSolidTorus(0.2, 0.7, 16, 24);
    glColor3f(0.3f, 0.7f, 0.9f);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, 0.0f);
    glutSolidCube(0.6);
    glPopMatrix();
    glColor3f(0.7f, 0.9f, 0.3f);
    glPushMatrix();
    glTranslatef(0.0f, 1.1f, 0.0f);
    glScalef(0.25f, 0.25f, 0.25f);
    glutSolidDodecahedron();
    glPopMatrix();
}

static void view(int i, double ex, double ey, double ez, double upx, double upy)
{
    GLfloat pos[] = { 1.0f, 2.0f, 3.0f, 0.0f };
    int hw = win_w / 2, hh = win_h / 2;
    glViewport((i % 2) * hw, (i / 2) * hh, hw, hh);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)hw / (double)hh, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    gluLookAt(ex, ey, ez, 0.0, 0.3, 0.0, upx, upy, 0.0);
    scene();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    view(0, 0.0, 0.0, 3.5, 0.0, 1.0);
    view(1, 3.0, 2.0, 1.0, 0.0, 1.0);
    view(2, 0.0, 3.5, 0.01, 0.0, 1.0);
    view(3, -2.0, -1.5, 2.5, 1.0, 1.0);
    ref_capture(1);
    glFinish();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("lookat views");
    GC_CLEAR_BACKGROUND();
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_COLOR_MATERIAL);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
