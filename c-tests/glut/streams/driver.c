/*
 * driver.c - draws every freeglut shape and every GLU quadric variant once,
 * each preceded by glPassThrough(k), for the streams test in tests/glut.rs
 * (run under real freeglut + libGLU with recorder.so preloaded). The test
 * replays the same sequence through gl_lite's generators; keep the two in step.
 */
#include <GL/freeglut.h>
#include <GL/glu.h>

int main(int argc, char **argv)
{
    static const GLenum norms[3] = { GLU_SMOOTH, GLU_FLAT, GLU_NONE };
    static const GLenum orient[2] = { GLU_OUTSIDE, GLU_INSIDE };
    static const GLenum styles[4] = { GLU_FILL, GLU_LINE, GLU_SILHOUETTE, GLU_POINT };
    double off[3] = { 0.1, -0.2, 0.3 };
    GLUquadric *q;
    int k = 0, t, n, o, s;

    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH);
    glutCreateWindow("streams");
    glPassThrough(++k); glutSolidSphere(1.0, 16, 12);
    glPassThrough(++k); glutWireSphere(0.7, 10, 7);
    glPassThrough(++k); glutSolidCone(0.8, 1.5, 13, 4);
    glPassThrough(++k); glutWireCone(0.8, 1.5, 13, 4);
    glPassThrough(++k); glutSolidCylinder(0.6, 1.2, 11, 3);
    glPassThrough(++k); glutWireCylinder(0.6, 1.2, 11, 3);
    glPassThrough(++k); glutSolidTorus(0.3, 1.0, 12, 20);
    glPassThrough(++k); glutWireTorus(0.3, 1.0, 8, 9);
    glPassThrough(++k); glutSolidCube(1.0);
    glPassThrough(++k); glutSolidCube(1.7);
    glPassThrough(++k); glutWireCube(0.9);
    glPassThrough(++k); glutSolidTetrahedron();
    glPassThrough(++k); glutWireTetrahedron();
    glPassThrough(++k); glutSolidOctahedron();
    glPassThrough(++k); glutWireOctahedron();
    glPassThrough(++k); glutSolidDodecahedron();
    glPassThrough(++k); glutWireDodecahedron();
    glPassThrough(++k); glutSolidIcosahedron();
    glPassThrough(++k); glutWireIcosahedron();
    glPassThrough(++k); glutSolidRhombicDodecahedron();
    glPassThrough(++k); glutWireRhombicDodecahedron();
    glPassThrough(++k); glutSolidSierpinskiSponge(2, off, 1.3);
    glPassThrough(++k); glutSolidTeapot(1.0);
    glPassThrough(++k); glutSolidTeapot(0.6);
    glPassThrough(++k); glutWireTeapot(1.0);
    q = gluNewQuadric();
    for (t = 0; t < 2; t++)
        for (n = 0; n < 3; n++)
            for (o = 0; o < 2; o++)
                for (s = 0; s < 4; s++) {
                    gluQuadricNormals(q, norms[n]);
                    gluQuadricOrientation(q, orient[o]);
                    gluQuadricDrawStyle(q, styles[s]);
                    gluQuadricTexture(q, (GLboolean)t);
                    glNormal3f(0.0f, 0.0f, 1.0f);
                    glPassThrough(++k); gluSphere(q, 1.3, 14, 9);
                    glNormal3f(0.0f, 0.0f, 1.0f);
                    glPassThrough(++k); gluSphere(q, 0.5, 5, 7);
                    glNormal3f(0.0f, 0.0f, 1.0f);
                    glPassThrough(++k); gluCylinder(q, 0.7, 0.3, 1.4, 12, 3);
                    glPassThrough(++k); gluCylinder(q, 0.5, 0.5, 2.0, 9, 1);
                    glPassThrough(++k); gluDisk(q, 0.0, 1.0, 14, 3);
                    glPassThrough(++k); gluDisk(q, 0.3, 1.0, 10, 2);
                    glPassThrough(++k); gluPartialDisk(q, 0.2, 1.1, 12, 3, 30.0, 135.0);
                    glPassThrough(++k); gluPartialDisk(q, 0.0, 1.1, 7, 2, 200.0, -90.0);
                }
    gluDeleteQuadric(q);
    return 0;
}
