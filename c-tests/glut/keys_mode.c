// Keyboard-switched mode: '1'-'3' pick the shape, 'f' flat shading, 'w' wire frame, arrows rotate; the test sends "2f<LEFT><LEFT><UP>".
// ENV GL_LITE_KEYS=2f<LEFT><LEFT><UP>
#include <GL/glut.h>
#include "glut_common.h"

static int shape = 1;
static int flat = 0;
static int wire = 0;
static float yaw = 0.0f, pitch = 0.0f;

static void init(void)
{
    GLfloat pos[] = { 2.0f, 2.0f, 3.0f, 0.0f };
    GLfloat diffuse[] = { 0.9f, 0.5f, 0.3f, 1.0f };
    GLfloat spec[] = { 0.8f, 0.8f, 0.8f, 1.0f };
    GC_CLEAR_BACKGROUND();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glPushMatrix();
    glRotatef(pitch, 1.0f, 0.0f, 0.0f);
    glRotatef(yaw, 0.0f, 1.0f, 0.0f);
    switch (shape) {
    case 1:
        if (wire) glutWireSphere(1.0, 16, 12); else glutSolidSphere(1.0, 16, 12);
        break;
    case 2:
        if (wire) glutWireTorus(0.35, 0.8, 10, 16); else glutSolidTorus(0.35, 0.8, 10, 16);
        break;
    default:
        if (wire) glutWireIcosahedron(); else glutSolidIcosahedron();
        break;
    }
    glPopMatrix();
    ref_capture(1);
    glutSwapBuffers();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case '1': case '2': case '3': shape = key - '0'; break;
    case 'f': flat = !flat; break;
    case 'w': wire = !wire; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

static void special(int key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case GLUT_KEY_LEFT: yaw -= 15.0f; break;
    case GLUT_KEY_RIGHT: yaw += 15.0f; break;
    case GLUT_KEY_UP: pitch -= 15.0f; break;
    case GLUT_KEY_DOWN: pitch += 15.0f; break;
    default: return;
    }
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 4.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(256, 256);
    glutCreateWindow("keys");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    ref_keys(keyboard, special);
    glutMainLoop();
    return 0;
}
