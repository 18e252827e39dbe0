// Display reads its own frame with glReadPixels, finds the brightest pixel of a lit sphere and marks it with a square.
#include <GL/glut.h>
#include "glut_common.h"

#define W 256
#define H 256
static unsigned char pixels[W * H * 4];

static void display(void)
{
    GLfloat pos[] = { -2.0f, 3.0f, 4.0f, 0.0f };
    GLfloat spec[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat diffuse[] = { 0.2f, 0.4f, 0.8f, 1.0f };
    int x, y, best = -1, bx = 0, by = 0;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glTranslatef(0.0f, 0.0f, -5.0f);
    glutSolidSphere(1.5, 32, 24);

    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            const unsigned char *p = pixels + 4 * (y * W + x);
            int sum = p[0] + p[1] + p[2];
            if (sum > best) {
                best = sum;
                bx = x;
                by = y;
            }
        }
    }

    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluOrtho2D(0.0, W, 0.0, H);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glColor3f(1.0f, 0.2f, 0.2f);
    glBegin(GL_QUADS);
    glVertex2i(bx - 4, by - 4);
    glVertex2i(bx + 5, by - 4);
    glVertex2i(bx + 5, by + 5);
    glVertex2i(bx - 4, by + 5);
    glEnd();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    ref_capture(1);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(W, H);
    glutCreateWindow("readpixels");
    GC_CLEAR_BACKGROUND();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
