// Classic lit GLUT program (the README example): three teapots with brass, jade and ruby materials, two lights, gluLookAt.
#include <GL/glut.h>
#include "glut_common.h"

static void set_material(const GLfloat *amb, const GLfloat *dif, const GLfloat *spe, GLfloat shine)
{
    glMaterialfv(GL_FRONT, GL_AMBIENT, amb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, dif);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spe);
    glMaterialf(GL_FRONT, GL_SHININESS, shine);
}

static void init(void)
{
    GLfloat ambient[] = { 0.0f, 0.0f, 0.0f, 1.0f };
    GLfloat diffuse[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat position[] = { 0.0f, 3.0f, 3.0f, 0.0f };
    GLfloat fill_pos[] = { -3.0f, -1.0f, 2.0f, 1.0f };
    GLfloat fill_dif[] = { 0.3f, 0.3f, 0.5f, 1.0f };
    GLfloat lmodel_ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };

    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_dif);
    glLightfv(GL_LIGHT1, GL_POSITION, fill_pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, lmodel_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static void display(void)
{
    static const GLfloat brass_a[] = { 0.33f, 0.22f, 0.03f, 1.0f };
    static const GLfloat brass_d[] = { 0.78f, 0.57f, 0.11f, 1.0f };
    static const GLfloat brass_s[] = { 0.99f, 0.91f, 0.81f, 1.0f };
    static const GLfloat jade_a[] = { 0.135f, 0.2225f, 0.1575f, 1.0f };
    static const GLfloat jade_d[] = { 0.54f, 0.89f, 0.63f, 1.0f };
    static const GLfloat jade_s[] = { 0.316f, 0.316f, 0.316f, 1.0f };
    static const GLfloat ruby_a[] = { 0.1745f, 0.01175f, 0.01175f, 1.0f };
    static const GLfloat ruby_d[] = { 0.61424f, 0.04136f, 0.04136f, 1.0f };
    static const GLfloat ruby_s[] = { 0.727811f, 0.626959f, 0.626959f, 1.0f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-1.6f, 0.8f, 0.0f);
    set_material(brass_a, brass_d, brass_s, 27.9f);
    glutSolidTeapot(0.7);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.6f, 0.8f, 0.0f);
    glRotatef(120.0f, 0.0f, 1.0f, 0.0f);
    set_material(jade_a, jade_d, jade_s, 12.8f);
    glutSolidTeapot(0.7);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.0f, -1.0f, 0.5f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    set_material(ruby_a, ruby_d, ruby_s, 76.8f);
    glutSolidTeapot(0.8);
    glPopMatrix();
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
    gluLookAt(0.0, 1.5, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("teapots");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
