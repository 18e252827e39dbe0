// GLU quadrics with GLU_SMOOTH normals, lit: sphere, cylinder (tapered), disk with a hole, partial disk.
#include <GL/glut.h>
#include "glut_common.h"

static GLUquadric *quad;

static void init(void)
{
    GLfloat pos[] = { 1.0f, 1.5f, 2.0f, 0.0f };
    GLfloat spec[] = { 0.7f, 0.7f, 0.7f, 1.0f };
    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 25.0f);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_SMOOTH);
    gluQuadricDrawStyle(quad, GLU_FILL);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glTranslatef(-1.1f, 1.1f, 0.0f);
    glColor3f(0.9f, 0.3f, 0.3f);
    gluSphere(quad, 0.8, 24, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.1f, 0.5f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.8f, 0.4f);
    gluCylinder(quad, 0.6, 0.3, 1.3, 20, 4);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.1f, -1.1f, 0.0f);
    glRotatef(-30.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.3f, 0.5f, 0.95f);
    gluDisk(quad, 0.3, 0.85, 24, 3);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.1f, -1.1f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glColor3f(0.95f, 0.8f, 0.2f);
    gluPartialDisk(quad, 0.2, 0.85, 20, 4, 30.0, 250.0);
    glPopMatrix();

    ref_capture(1);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(50.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.5, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("quadrics smooth");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
