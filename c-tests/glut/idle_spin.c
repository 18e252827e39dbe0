// Idle animation: a lit torus and cube spin a fixed step per frame; the test renders 5 frames and compares the last.
// ENV GL_LITE_FRAMES=5
#include <GL/glut.h>
#include "glut_common.h"

static int step = 0;      /* animation steps taken */
static int drawn = 0;     /* the current step has been displayed */

static void init(void)
{
    GLfloat pos[] = { 1.0f, 2.0f, 3.0f, 0.0f };
    GLfloat diffuse[] = { 0.3f, 0.7f, 0.9f, 1.0f };
    GLfloat spec[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    float angle = 17.0f * (float)step;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glRotatef(0.5f * angle + 30.0f, 1.0f, 0.0f, 0.0f);
    glutSolidTorus(0.3, 0.9, 20, 32);
    glRotatef(2.0f * angle, 0.0f, 0.0f, 1.0f);
    glutSolidCube(0.7);
    glPopMatrix();
    drawn = 1;
    ref_capture(step + 1);
    glutSwapBuffers();
}

static void idle(void)
{
    if (drawn) {
        drawn = 0;
        step++;
        glutPostRedisplay();
    }
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("idle spin");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
