/* tex_mirrored_repeat: GL 1.4's GL_MIRRORED_REPEAT (ARB/IBM_texture_mirrored_repeat)
 * for s, t and r: a 2D power-of-two and a 5x3 non-power-of-two image over several
 * periods with negative coordinates, nearest and linear, mixed with the other wrap
 * modes, mipmapped on a receding floor; a 1D and a 3D texture; then the
 * parameter's queries and errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
#include "tex_common.h"

#ifndef GL_MIRRORED_REPEAT
#define GL_MIRRORED_REPEAT 0x8370
#endif

static void cell(int c)
{
    glViewport((c % 6) * 50, 250 - (c / 6) * 50, 50, 50);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void filters(GLenum target, GLenum f)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)f);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)f);
}

static void wraps(GLenum target, GLenum s, GLenum t)
{
    glTexParameteri(target, GL_TEXTURE_WRAP_S, (GLint)s);
    glTexParameteri(target, GL_TEXTURE_WRAP_T, (GLint)t);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(300, 300);
    static const GLfloat border[4] = {1.0f, 0.0f, 1.0f, 1.0f};
    static GLubyte px[8 * 8 * 8 * 4];
    GLuint tex[4];
    GLint v[3];
    int c = 0, f, i;

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glGenTextures(4, tex);

    /* Row 0 and 1: an 8x8 image, then a 5x3 one; nearest and linear over
     * [-2.3, 2.7] and [-1.6, 3.1], mirrored in s and t, then each mixed with
     * repeat, edge, clamp and border. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    for (i = 0; i < 2; i++) {
        static const GLenum others[4] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP,
                                         GL_CLAMP_TO_BORDER};
        int o;
        if (i == 0)
            tex_upload_checker(8, 8, 4);
        else
            tex_upload_checker(5, 3, 3);
        c = i * 6;
        for (f = 0; f < 2; f++) {
            filters(GL_TEXTURE_2D, f ? GL_LINEAR : GL_NEAREST);
            wraps(GL_TEXTURE_2D, GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
            cell(c++);
            tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0.0f, -2.3f, -1.6f, 2.7f, 3.1f);
        }
        for (o = 0; o < 4; o++) {
            filters(GL_TEXTURE_2D, o & 1 ? GL_NEAREST : GL_LINEAR);
            wraps(GL_TEXTURE_2D, o < 2 ? GL_MIRRORED_REPEAT : others[o],
                  o < 2 ? others[o] : GL_MIRRORED_REPEAT);
            cell(c++);
            tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0.0f, -1.4f, -1.2f, 1.9f, 2.2f);
        }
    }

    /* Row 2: a rotated quad far outside [0, 1] (s from -7 to 5), a magnified
     * corner around s = t = 0 and 1, exact texel edges; the mipmapped floor. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_upload_mipmaps(16);
    wraps(GL_TEXTURE_2D, GL_MIRRORED_REPEAT, GL_MIRRORED_REPEAT);
    filters(GL_TEXTURE_2D, GL_LINEAR);
    c = 12;
    cell(c++);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    tex_quad(-0.8f, -0.8f, 0.8f, 0.8f, 0.0f, -7.0f, -3.0f, 5.0f, 4.0f);
    cell(c++);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0.0f, -0.15f, 0.85f, 0.15f, 1.15f);
    filters(GL_TEXTURE_2D, GL_NEAREST);
    cell(c++);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0.0f, -1.0f, -2.0f, 1.0f, 2.0f);
    {
        static const GLenum mips[3] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                       GL_LINEAR_MIPMAP_NEAREST};
        for (f = 0; f < 3; f++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mips[f]);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glViewport(150 + (f % 3) * 50, 150, 50, 50);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glFrustum(-0.5, 0.5, -0.35, 0.35, 0.5, 100.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glBegin(GL_QUADS);
            glTexCoord2f(-3, -1); glVertex3f(-2.0f, -0.5f, -0.6f);
            glTexCoord2f(3, -1); glVertex3f(2.0f, -0.5f, -0.6f);
            glTexCoord2f(3, 30); glVertex3f(2.0f, -0.5f, -60.0f);
            glTexCoord2f(-3, 30); glVertex3f(-2.0f, -0.5f, -60.0f);
            glEnd();
        }
    }

    /* Row 3: a 1D texture of 8 and of 6 texels, nearest and linear. */
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT);
    c = 18;
    for (i = 0; i < 2; i++) {
        int n = i ? 6 : 8;
        tex_checker(px, n, 1, n / 2);
        glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        for (f = 0; f < 2; f++) {
            filters(GL_TEXTURE_1D, f ? GL_LINEAR : GL_NEAREST);
            cell(c++);
            glBegin(GL_QUADS);
            glTexCoord1f(-2.2f); glVertex2f(-0.9f, -0.9f);
            glTexCoord1f(3.4f); glVertex2f(0.9f, -0.9f);
            glTexCoord1f(2.1f); glVertex2f(0.9f, 0.9f);
            glTexCoord1f(-1.3f); glVertex2f(-0.9f, 0.9f);
            glEnd();
        }
    }
    glDisable(GL_TEXTURE_1D);

    /* Row 4: a 4x4x4 3D texture mirrored in r (and in s, t, r), nearest and linear. */
    glEnable(GL_TEXTURE_3D);
    glBindTexture(GL_TEXTURE_3D, tex[3]);
    for (i = 0; i < 4 * 4 * 4; i++) {
        px[4 * i] = (GLubyte)(40 + (i % 4) * 60);
        px[4 * i + 1] = (GLubyte)(30 + ((i / 4) % 4) * 70);
        px[4 * i + 2] = (GLubyte)(20 + (i / 16) * 75);
        px[4 * i + 3] = 255;
    }
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    c = 24;
    for (i = 0; i < 2; i++) {
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_MIRRORED_REPEAT);
        wraps(GL_TEXTURE_3D, i ? GL_MIRRORED_REPEAT : GL_REPEAT,
              i ? GL_MIRRORED_REPEAT : GL_REPEAT);
        for (f = 0; f < 2; f++) {
            filters(GL_TEXTURE_3D, f ? GL_LINEAR : GL_NEAREST);
            cell(c++);
            glBegin(GL_QUADS);
            glTexCoord3f(-1.2f, -0.7f, -2.1f); glVertex2f(-0.9f, -0.9f);
            glTexCoord3f(1.8f, -0.7f, 2.6f); glVertex2f(0.9f, -0.9f);
            glTexCoord3f(1.8f, 1.6f, 2.6f); glVertex2f(0.9f, 0.9f);
            glTexCoord3f(-1.2f, 1.6f, -2.1f); glVertex2f(-0.9f, 0.9f);
            glEnd();
        }
    }
    glDisable(GL_TEXTURE_3D);
    ct_check("drawn");

    glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, &v[0]);
    glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_T, &v[1]);
    glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &v[2]);
    printf("wrap s 0x%x t 0x%x r 0x%x\n", v[0], v[1], v[2]);
    {
        GLfloat fv;
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLfloat)GL_MIRRORED_REPEAT);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, &fv);
        printf("as float: %s\n", fv == (GLfloat)GL_MIRRORED_REPEAT ? "yes" : "no");
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_MIRRORED_REPEAT + 1);
    ct_check("wrap 0x8371");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_MIRRORED_REPEAT);
    ct_check("mirrored repeat as a filter");
    printf("extensions: %s %s\n",
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_texture_mirrored_repeat ") ? "ARB" : "-",
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_IBM_texture_mirrored_repeat ") ? "IBM" : "-");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
