// GLU quadrics with GLU_FLAT normals and flat shading, one cylinder with GLU_INSIDE seen through its open end, plus GLU_LINE spheres.
#include <GL/glut.h>
#include "glut_common.h"

static GLUquadric *quad;

static void init(void)
{
    GLfloat pos[] = { -1.0f, 2.0f, 2.0f, 0.0f };
    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    quad = gluNewQuadric();
    gluQuadricNormals(quad, GLU_FLAT);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    gluQuadricOrientation(quad, GLU_OUTSIDE);
    gluQuadricDrawStyle(quad, GLU_FILL);
    glPushMatrix();
    glTranslatef(-1.1f, 1.1f, 0.0f);
    glColor3f(0.9f, 0.4f, 0.3f);
    gluSphere(quad, 0.8, 12, 8);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.1f, 1.1f, -0.5f);
    glColor3f(0.4f, 0.9f, 0.5f);
    gluQuadricOrientation(quad, GLU_INSIDE);
    gluCylinder(quad, 0.7, 0.7, 1.2, 10, 2);
    gluQuadricOrientation(quad, GLU_OUTSIDE);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-1.1f, -1.1f, 0.0f);
    glRotatef(-40.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(0.5f, 0.6f, 1.0f);
    gluPartialDisk(quad, 0.0, 0.85, 9, 2, -60.0, 300.0);
    glPopMatrix();

    glDisable(GL_LIGHTING);
    gluQuadricDrawStyle(quad, GLU_LINE);
    glPushMatrix();
    glTranslatef(1.1f, -1.1f, 0.0f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glColor3f(1.0f, 1.0f, 0.6f);
    gluSphere(quad, 0.8, 10, 6);
    glPopMatrix();
    glEnable(GL_LIGHTING);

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
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("quadrics flat");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
