/*
 * tex_spheremap_torus.c - texture coordinate generation (OpenGL 1.5
 * section 2.11.4).  Top: a lit "chrome" torus with GL_SPHERE_MAP generated
 * s and t, a 64x64 procedural environment (sky gradient, horizon, ground
 * stripes and a sun) applied with GL_MODULATE and linear filtering.
 * Bottom left: a torus with GL_OBJECT_LINEAR s and t (planes along x + z
 * and y), bottom right: the same with GL_EYE_LINEAR planes specified under
 * a rotated modelview, both with a striped 16x16 texture and GL_REPLACE.
 */
#include "common.h"

static unsigned char env_tex[64 * 64 * 3];
static unsigned char stripe_tex[16 * 16 * 3];

static void make_env(void)
{
    int i, j;
    for (j = 0; j < 64; j++)
        for (i = 0; i < 64; i++) {
            unsigned char *p = env_tex + (j * 64 + i) * 3;
            double dx = (i - 40.5) / 64.0, dy = (j - 44.5) / 64.0;
            if (j >= 32) {
                double k = (j - 32) / 31.0;
                p[0] = (unsigned char)(120 - 90 * k);
                p[1] = (unsigned char)(170 - 90 * k);
                p[2] = (unsigned char)(255 - 40 * k);
            } else {
                int stripe = (i / 4) % 2;
                p[0] = (unsigned char)(stripe ? 150 : 90);
                p[1] = (unsigned char)(stripe ? 110 : 70);
                p[2] = (unsigned char)(stripe ? 60 : 40);
            }
            if (dx * dx + dy * dy < 0.012) {
                p[0] = 255;
                p[1] = 250;
                p[2] = 210;
            }
        }
}

static void make_stripes(void)
{
    int i, j;
    for (j = 0; j < 16; j++)
        for (i = 0; i < 16; i++) {
            unsigned char *p = stripe_tex + (j * 16 + i) * 3;
            int a = (i / 4) % 2, b = (j / 8) % 2;
            p[0] = (unsigned char)(a ? 240 : 40);
            p[1] = (unsigned char)(b ? 200 : 60);
            p[2] = (unsigned char)(a ? 60 : 220);
        }
}

int main(int argc, char **argv)
{
    static const GLfloat s_plane[4] = { 0.5f, 0.0f, 0.5f, 0.0f };
    static const GLfloat t_plane[4] = { 0.0f, 0.5f, 0.0f, 0.25f };
    const char *out = common_output(argc, argv);
    unsigned char *buf;
    OSMesaContext ctx;
    GLuint tex[2];
    int side;

    if (!out)
        return 2;
    ctx = common_begin(CT_W, CT_H, 24, &buf);
    if (!ctx)
        return 1;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    make_env();
    make_stripes();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 64, 64, 0, GL_RGB, GL_UNSIGNED_BYTE, env_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 16, 16, 0, GL_RGB, GL_UNSIGNED_BYTE, stripe_tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);

    /* The sphere-mapped torus. */
    glViewport(0, 96, 256, 160);
    common_perspective(35.0, 256.0 / 160.0, 1.0, 20.0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    model4(GL_LIGHT_MODEL_AMBIENT, 0.4f, 0.4f, 0.4f, 1.0f);
    glTranslatef(0.0f, 0.0f, -6.0f);
    glRotatef(-60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 0.0f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    draw_torus(0.55f, 1.5f, 24, 40);
    glDisable(GL_LIGHTING);

    /* Object-linear (left) and eye-linear (right) planes. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    for (side = 0; side < 2; side++) {
        GLenum mode = side ? GL_EYE_LINEAR : GL_OBJECT_LINEAR;
        GLenum pname = side ? GL_EYE_PLANE : GL_OBJECT_PLANE;
        glViewport(side * 128, 0, 128, 96);
        common_perspective(40.0, 128.0 / 96.0, 1.0, 20.0);
        glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
        glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)mode);
        if (side) {
            /* Eye planes take the inverse of the modelview current now. */
            glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
        }
        glTexGenfv(GL_S, pname, s_plane);
        glTexGenfv(GL_T, pname, t_plane);
        glLoadIdentity();
        glTranslatef(0.0f, 0.0f, -5.0f);
        glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
        glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
        draw_torus(0.5f, 1.2f, 16, 24);
    }
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDeleteTextures(2, tex);
    return common_end(ctx, buf, CT_W, CT_H, out);
}
