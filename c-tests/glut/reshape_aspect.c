// Reshape callback on a 320x200 window: aspect-correct gluPerspective, a gluOrtho2D overlay frame, lit spheres and a cone.
#include <GL/glut.h>
#include "glut_common.h"

static int win_w = 0, win_h = 0;

static void display(void)
{
    GLfloat pos[] = { 0.0f, 3.0f, 3.0f, 0.0f };
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)win_w / (double)win_h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);

    glPushMatrix();
    glTranslatef(-2.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 0.3f, 0.3f);
    glutSolidSphere(0.9, 24, 18);
    glPopMatrix();
    glPushMatrix();
    glColor3f(0.3f, 1.0f, 0.3f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -0.9f);
    glutSolidCone(0.8, 1.8, 20, 3);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(2.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.4f, 1.0f);
    glutSolidSphere(0.9, 10, 8);
    glPopMatrix();

    /* 2D overlay in window coordinates */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (double)win_w, 0.0, (double)win_h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(10.5f, 10.5f);
    glVertex2f((float)win_w - 10.5f, 10.5f);
    glVertex2f((float)win_w - 10.5f, (float)win_h - 10.5f);
    glVertex2f(10.5f, (float)win_h - 10.5f);
    glEnd();

    ref_capture(1);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h;
    glViewport(0, 0, w, h);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 200);
    glutCreateWindow("reshape");
    GC_CLEAR_BACKGROUND();
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
