// Timer-driven animation: a sphere orbits a cone, one step per glutTimerFunc tick; the test compares frame 4.
// ENV GL_LITE_FRAMES=4
#include <GL/glut.h>
#include "glut_common.h"

static int step = 0;
static int drawn = 0;

static void init(void)
{
    GLfloat pos[] = { 0.0f, 4.0f, 4.0f, 1.0f };
    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
}

static void display(void)
{
    float a = 40.0f * (float)step;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glColor3f(0.9f, 0.7f, 0.2f);
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glTranslatef(0.0f, 0.0f, -0.8f);
    glutSolidCone(0.6, 1.6, 24, 4);
    glPopMatrix();
    glColor3f(0.3f, 0.5f, 1.0f);
    glPushMatrix();
    glRotatef(a, 0.0f, 1.0f, 0.0f);
    glTranslatef(1.6f, 0.0f, 0.0f);
    glutSolidSphere(0.35, 16, 12);
    glPopMatrix();
    drawn = 1;
    ref_capture(step + 1);
    glutSwapBuffers();
}

static void tick(int value)
{
    if (drawn) {
        drawn = 0;
        step += value;
        glutPostRedisplay();
    }
    glutTimerFunc(40, tick, value);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("timer orbit");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutTimerFunc(40, tick, 1);
    glutMainLoop();
    return 0;
}
