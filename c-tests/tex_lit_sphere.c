/*
 * tex_lit_sphere.c - the classic lit, textured sphere.  A procedural 64x64
 * RGB texture (latitude bands, a checker and a red meridian) with mipmaps
 * built by hand (2x2 box filter) is applied with GL_MODULATE and
 * GL_LINEAR_MIPMAP_LINEAR to a lit sphere carrying texture coordinates
 * (u around, v pole to pole).  Left: GL_SINGLE_COLOR, the specular
 * highlight is modulated by the texture (tinted, dimmed).  Right:
 * GL_SEPARATE_SPECULAR_COLOR, the highlight is added after texturing and
 * stays white.  OpenGL 1.5 sections 3.8 (texturing), 3.8.13 (texture
 * environments) and 3.9 (color sum).
 */
#include "common.h"

#define TS 64

static unsigned char texels[TS * TS * 3];
static unsigned char half_texels[TS * TS * 3];

static void make_texture(void)
{
    int i, j;
    for (j = 0; j < TS; j++) {
        for (i = 0; i < TS; i++) {
            unsigned char *p = texels + (j * TS + i) * 3;
            int band = (j / 8) % 4;
            int check = ((i / 8) + (j / 8)) % 2;
            p[0] = (unsigned char)(band == 0 ? 230 : band == 1 ? 60 : band == 2 ? 40 : 200);
            p[1] = (unsigned char)(band == 0 ? 200 : band == 1 ? 170 : band == 2 ? 120 : 80);
            p[2] = (unsigned char)(band == 0 ? 60 : band == 1 ? 70 : band == 2 ? 220 : 40);
            if (check) {
                p[0] = (unsigned char)(p[0] * 3 / 4);
                p[1] = (unsigned char)(p[1] * 3 / 4);
                p[2] = (unsigned char)(p[2] * 3 / 4);
            }
            if (i == 0 || i == 1) {
                p[0] = 255;
                p[1] = 20;
                p[2] = 20;
            }
        }
    }
}

/* Loads level 0 and every reduction of the texture (a 2x2 box filter with rounding). */
static void load_mipmaps(void)
{
    unsigned char *src = texels, *dst = half_texels;
    int size = TS, level = 0, i, j, k;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, TS, TS, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    while (size > 1) {
        int half = size / 2;
        for (j = 0; j < half; j++)
            for (i = 0; i < half; i++)
                for (k = 0; k < 3; k++) {
                    int a = src[((2 * j) * size + 2 * i) * 3 + k];
                    int b = src[((2 * j) * size + 2 * i + 1) * 3 + k];
                    int c = src[((2 * j + 1) * size + 2 * i) * 3 + k];
                    int d = src[((2 * j + 1) * size + 2 * i + 1) * 3 + k];
                    dst[(j * half + i) * 3 + k] = (unsigned char)((a + b + c + d + 2) / 4);
                }
        size = half;
        level++;
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, dst);
        if (src == texels) {
            src = dst;
            dst = texels;
        } else {
            unsigned char *t = src;
            src = dst;
            dst = t;
        }
    }
}

/* A sphere of quad strips with unit normals and (u, v) texture coordinates. */
static void textured_sphere(GLfloat radius, int slices, int stacks)
{
    int i, j, k;
    for (i = 0; i < stacks; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double theta = 2.0 * CT_PI * (double)j / slices;
            for (k = 1; k >= 0; k--) {
                double v = (double)(i + k) / stacks;
                double phi = CT_PI * (v - 0.5);
                double x = cos(phi) * sin(theta), y = sin(phi), z = cos(phi) * cos(theta);
                glTexCoord2f((GLfloat)j / (GLfloat)slices, (GLfloat)v);
                glNormal3f((GLfloat)x, (GLfloat)y, (GLfloat)z);
                glVertex3f((GLfloat)(radius * x), (GLfloat)(radius * y), (GLfloat)(radius * z));
            }
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint tex;
    int half;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    make_texture();
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    load_mipmaps();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_TEXTURE_2D);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.5f, 2.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.25f, 0.25f, 0.25f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    for (half = 0; half < 2; half++) {
        glViewport(half * 128, 64, 128, 128);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, half ? GL_SEPARATE_SPECULAR_COLOR : GL_SINGLE_COLOR);
        common_perspective(40.0, 1.0, 1.0, 10.0);
        glTranslatef(0.0f, 0.0f, -4.0f);
        light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.5f, 2.0f, 0.0f);
        glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
        textured_sphere(1.3f, 32, 16);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    glDeleteTextures(1, &tex);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
