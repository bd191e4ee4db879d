/* fbo_textures: framebuffer objects with texture attachments (ARB_framebuffer_object):
 * rendering into an RGBA8 texture and drawing with it, a depth texture rendered as a
 * shadow map and compared (MuJoCo's shadows), an RGB8 texture, a mipmap level, a cube
 * map face and a 3D texture's slice as attachments, glGenerateMipmap of a rendered
 * texture sampled minified, the attachment queries, and the errors Mesa records. */
#include "fbo_common.h"

#define W 192
#define H 128
#define T 32

static GLuint texture(GLenum target, GLenum format, int w, int h)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(target, tex);
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    if (target == GL_TEXTURE_2D)
        glTexImage2D(GL_TEXTURE_2D, 0, format, w, h, 0,
                     format == GL_DEPTH_COMPONENT24 ? GL_DEPTH_COMPONENT : GL_RGBA,
                     GL_UNSIGNED_BYTE, NULL);
    return tex;
}

/* Depth-tested triangles in [-1, 1]², colours smooth. */
static void triangles(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(-0.9f, -0.9f, 0.5f);
    glColor3f(0, 1, 0); glVertex3f(0.9f, -0.7f, -0.5f);
    glColor3f(0, 0, 1); glVertex3f(-0.1f, 0.9f, 0.0f);
    glColor3f(1, 1, 0); glVertex3f(-0.8f, 0.6f, -0.3f);
    glColor3f(0, 1, 1); glVertex3f(0.8f, 0.8f, 0.4f);
    glColor3f(1, 0, 1); glVertex3f(0.2f, -0.9f, 0.1f);
    glEnd();
}

static void identity(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A textured quad at window rectangle (x, y, w, h), texture coordinates 0..1. */
static void textured_quad(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    identity();
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
}

static void print_attachment(const char *what, GLenum attachment)
{
    static const GLenum q[] = {GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE,
                               GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL,
                               GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE,
                               GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER,
                               GL_FRAMEBUFFER_ATTACHMENT_RED_SIZE,
                               GL_FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE,
                               GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE};
    GLint v[7];
    int i;
    for (i = 0; i < 7; i++) {
        v[i] = -1;
        glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, attachment, q[i], &v[i]);
    }
    printf("%s: type 0x%04X level %d face 0x%04X layer %d red %d alpha %d depth %d\n", what,
           v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    ct_check(what);
}

int main(int argc, char **argv)
{
    ct_window win = ct_open(W, H);
    GLuint fbo, color, depth, rgb, mip, cube, vol, compressed;
    GLenum status;
    GLfloat plane_s[4] = {0.5f, 0, 0, 0.5f}, plane_t[4] = {0, 0.5f, 0, 0.5f};
    GLfloat plane_r[4] = {0, 0, -0.5f, 0.5f}, plane_q[4] = {0, 0, 0, 1};
    GLubyte px[4];
    int i;

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Render to an RGBA8 texture (with a depth renderbuffer), then draw with it. */
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    color = texture(GL_TEXTURE_2D, GL_RGBA8, T, T);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_DEPTH_COMPONENT24, T, T));
    status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    printf("RGBA8 texture + depth: 0x%04X\n", status);
    print_attachment("colour texture", GL_COLOR_ATTACHMENT0);
    glViewport(0, 0, T, T);
    identity();
    glClearColor(0.9f, 0.9f, 0.9f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    triangles();
    glDisable(GL_DEPTH_TEST);
    glReadPixels(T / 2, T / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_print_bytes("rendered texel read from the object", px, 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, color);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    textured_quad(4, 4, 56, 56);
    ct_check("render to texture and draw with it");

    /* glGenerateMipmap of the rendered texture, sampled minified. */
    glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    textured_quad(64, 4, 11, 11);
    textured_quad(64, 20, 5, 5);
    {
        GLubyte level[4 * 4 * 4];
        glGetTexImage(GL_TEXTURE_2D, 3, GL_RGBA, GL_UNSIGNED_BYTE, level);
        ct_print_bytes("generated level 3, first texels", level, 8);
    }
    ct_check("glGenerateMipmap");
    glDisable(GL_TEXTURE_2D);

    /* A depth texture rendered as a shadow map (depth only, draw buffer GL_NONE), then
     * compared with GL_COMPARE_R_TO_TEXTURE through eye-linear texgen. */
    depth = texture(GL_TEXTURE_2D, GL_DEPTH_COMPONENT24, T, T);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    printf("depth texture only: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    print_attachment("depth texture", GL_DEPTH_ATTACHMENT);
    glViewport(0, 0, T, T);
    identity();
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.5f, -0.2f); glVertex3f(0.5f, -0.5f, -0.2f);
    glVertex3f(0.5f, 0.5f, 0.6f); glVertex3f(-0.5f, 0.5f, 0.6f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, depth);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_GEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glViewport(80, 4, 56, 56);
    identity();
    for (i = 0; i < 4; i++) {
        static const GLenum coords[4] = {GL_S, GL_T, GL_R, GL_Q};
        static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                       GL_TEXTURE_GEN_Q};
        const GLfloat *planes[4] = {plane_s, plane_t, plane_r, plane_q};
        glTexGeni(coords[i], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coords[i], GL_EYE_PLANE, planes[i]);
        glEnable(caps[i]);
    }
    glColor3f(0.9f, 0.6f, 0.2f);
    glBegin(GL_QUADS);
    glVertex3f(-1, -1, 0.1f); glVertex3f(1, -1, 0.1f);
    glVertex3f(1, 1, -0.3f); glVertex3f(-1, 1, -0.3f);
    glEnd();
    for (i = 0; i < 4; i++) {
        static const GLenum caps[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                       GL_TEXTURE_GEN_Q};
        glDisable(caps[i]);
    }
    glDisable(GL_TEXTURE_2D);
    ct_check("shadow map");

    /* An RGB8 texture: alpha is not written and reads 1. */
    rgb = texture(GL_TEXTURE_2D, GL_RGB8, T, T);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, rgb, 0);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    printf("RGB8 texture: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glViewport(0, 0, T, T);
    glClearColor(0.2f, 0.4f, 0.6f, 0.25f);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_print_bytes("RGB8 texture pixel", px, 4);

    /* Level 1 of a mipmapped texture, a cube map face, a 3D texture's slice. */
    mip = texture(GL_TEXTURE_2D, GL_RGBA8, 2 * T, 2 * T);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA8, T, T, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, mip, 1);
    print_attachment("level 1", GL_COLOR_ATTACHMENT0);
    glClearColor(0.8f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(1, &cube);
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    for (i = 0; i < 6; i++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + i, 0, GL_RGBA8, T, T, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                           GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, cube, 0);
    print_attachment("cube face", GL_COLOR_ATTACHMENT0);
    glClearColor(0.1f, 0.7f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(1, &vol);
    glBindTexture(GL_TEXTURE_3D, vol);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, T, T, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, vol, 0, 2);
    print_attachment("3D slice", GL_COLOR_ATTACHMENT0);
    glClearColor(0.3f, 0.3f, 0.9f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, vol, 0, 3);
    print_attachment("3D layer", GL_COLOR_ATTACHMENT0);
    glClearColor(0.9f, 0.9f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    {
        GLubyte v[4 * T * T * 4];
        glBindTexture(GL_TEXTURE_2D, mip);
        glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, v);
        ct_print_bytes("level 1 after the clear", v, 4);
        glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, v);
        ct_print_bytes("cube face after the clear", v, 4);
        glBindTexture(GL_TEXTURE_3D, vol);
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, v);
        ct_print_bytes("3D slices 1, 2, 3", v + 4 * T * T, 4);
        ct_print_bytes("  slice 2", v + 2 * 4 * T * T, 4);
        ct_print_bytes("  slice 3", v + 3 * 4 * T * T, 4);
    }
    ct_check("attachments of levels, faces and slices");

    /* Errors. */
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_1D, color, 0);
    ct_check("glFramebufferTexture2D with GL_TEXTURE_1D");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X,
                           color, 0);
    ct_check("a 2D texture as a cube face");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 99);
    ct_check("level 99");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 777, 0);
    ct_check("an unknown texture");
    glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, color, 0, 0);
    ct_check("glFramebufferTextureLayer of a 2D texture");
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, vol, 0, -1);
    ct_check("negative layer");
    glGenTextures(1, &compressed);
    glBindTexture(GL_TEXTURE_2D, compressed);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 8, 8, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, compressed, 0);
    printf("compressed texture: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
    glDeleteTextures(1, &color);
    print_attachment("after deleting the attached texture", GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGenerateMipmap(GL_TEXTURE_ENV);
    ct_check("glGenerateMipmap of a bad target");
    glBindTexture(GL_TEXTURE_CUBE_MAP, cube);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, GL_RGBA8, T / 2, T / 2, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    glGenerateMipmap(GL_TEXTURE_CUBE_MAP);
    ct_check("glGenerateMipmap of an incomplete cube map");

    glDeleteFramebuffers(1, &fbo);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
