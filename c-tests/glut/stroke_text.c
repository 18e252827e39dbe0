// Double-buffered: text in GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN, scaled and rotated, line widths 1 and 2, plus bitmap fonts.
#include <GL/glut.h>
#include "glut_common.h"

/* freeglut extensions, declared in <GL/freeglut_ext.h> (not part of glut.h). */
FGAPI void FGAPIENTRY glutStrokeString(void *font, const unsigned char *string);
FGAPI GLfloat FGAPIENTRY glutStrokeHeight(void *font);

/* Draws s with glutStrokeCharacter, the classic GLUT way. */
static void stroke(void *font, const char *s)
{
    while (*s)
        glutStrokeCharacter(font, (unsigned char)*s++);
}

static void bitmap(void *font, const char *s)
{
    while (*s)
        glutBitmapCharacter(font, (unsigned char)*s++);
}

static void display(void)
{
    const unsigned char *centred = (const unsigned char *)"centred";
    int len;

    glClear(GL_COLOR_BUFFER_BIT);

    /* Roman, line width 1. */
    glLineWidth(1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(6.0f, 228.0f, 0.0f);
    glScalef(0.13f, 0.13f, 1.0f);
    stroke(GLUT_STROKE_ROMAN, "Hello, GL lite!");
    glPopMatrix();

    /* Mono Roman, line width 2. */
    glLineWidth(2.0f);
    glColor3f(1.0f, 0.9f, 0.3f);
    glPushMatrix();
    glTranslatef(6.0f, 196.0f, 0.0f);
    glScalef(0.15f, 0.12f, 1.0f);
    stroke(GLUT_STROKE_MONO_ROMAN, "MONO 0123");
    glPopMatrix();

    /* Rotated, two lines with glutStrokeString, line width 2. */
    glColor3f(0.4f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(20.0f, 120.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.12f, 0.12f, 1.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, (const unsigned char *)"Rotated,\n{two} lines?");
    glPopMatrix();

    /* Rotated the other way, line width 1, Mono Roman. */
    glLineWidth(1.0f);
    glColor3f(1.0f, 0.5f, 0.8f);
    glPushMatrix();
    glTranslatef(150.0f, 170.0f, 0.0f);
    glRotatef(-40.0f, 0.0f, 0.0f, 1.0f);
    glScalef(0.1f, 0.1f, 1.0f);
    stroke(GLUT_STROKE_MONO_ROMAN, "~@#$%&*");
    glPopMatrix();

    /* Centred with glutStrokeLength, one font height below glutStrokeHeight units. */
    len = glutStrokeLength(GLUT_STROKE_ROMAN, centred);
    glColor3f(0.6f, 1.0f, 0.5f);
    glPushMatrix();
    glTranslatef(128.0f, 60.0f, 0.0f);
    glScalef(0.2f, 0.2f, 1.0f);
    glTranslatef(-0.5f * (GLfloat)len, -0.25f * glutStrokeHeight(GLUT_STROKE_ROMAN), 0.0f);
    glutStrokeString(GLUT_STROKE_ROMAN, centred);
    glPopMatrix();

    /* Bitmap fonts at raster positions. */
    glColor3f(1.0f, 0.7f, 0.3f);
    glRasterPos2i(8, 28);
    bitmap(GLUT_BITMAP_HELVETICA_18, "Helvetica 18");
    glColor3f(0.7f, 0.8f, 1.0f);
    glRasterPos2i(8, 8);
    bitmap(GLUT_BITMAP_TIMES_ROMAN_24, "Times");
    glRasterPos2i(100 - glutBitmapWidth(GLUT_BITMAP_8_BY_13, 'x'), 10);
    bitmap(GLUT_BITMAP_8_BY_13, "8x13 ");
    bitmap(GLUT_BITMAP_9_BY_15, "9x15");
    glRasterPos2i(256 - glutBitmapLength(GLUT_BITMAP_HELVETICA_10, (const unsigned char *)"h10") - 4, 4);
    bitmap(GLUT_BITMAP_HELVETICA_10, "h10");

    ref_capture(1);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(256, 256);
    glutCreateWindow("stroke text");
    GC_CLEAR_BACKGROUND();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
