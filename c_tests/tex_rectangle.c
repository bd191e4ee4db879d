/* tex_rectangle: ARB_texture_rectangle. A 13x7 (non-power-of-two) rectangle
 * texture sampled at unnormalized coordinates, nearest and linear, in each wrap
 * mode a rectangle takes (CLAMP_TO_EDGE, CLAMP, CLAMP_TO_BORDER, mixed), magnified
 * and minified with filters that differ; through the texture matrix and texgen;
 * RGB5 and RGBA16 images (the 8-bit and float paths); sub-images and copies from
 * the framebuffer; a depth rectangle with and without comparison; the target
 * priority (3D over rectangle over 2D); a rectangle as a framebuffer object's
 * colour attachment; then the queries, proxies and the extension's errors on
 * stdout. */
#define GL_GLEXT_PROTOTYPES
#include "tex_common.h"
#include <GL/glext.h>

#define RECT GL_TEXTURE_RECTANGLE_ARB
#define TW 13
#define TH 7

static int cell_at = 0;

/* The next 40x40 cell of the 320x280 window (8 a row), as pixel coordinates. */
static void next_cell(float *x, float *y)
{
    *x = (float)((cell_at % 8) * 40 + 2);
    *y = (float)((cell_at / 8) * 40 + 2);
    cell_at++;
}

/* A quad filling the next cell with coordinates s0..s1, t0..t1. */
static void cell(float s0, float t0, float s1, float t1)
{
    float x, y;
    next_cell(&x, &y);
    tex_quad(x, y, x + 36, y + 36, 0, s0, t0, s1, t1);
}

static void filters(GLenum min, GLenum mag)
{
    glTexParameteri(RECT, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(RECT, GL_TEXTURE_MAG_FILTER, (GLint)mag);
}

static void wraps(GLenum s, GLenum t)
{
    glTexParameteri(RECT, GL_TEXTURE_WRAP_S, (GLint)s);
    glTexParameteri(RECT, GL_TEXTURE_WRAP_T, (GLint)t);
}

static void rect_image(GLenum internal, int w, int h, int cells)
{
    unsigned char *px = (unsigned char *)malloc((size_t)w * h * 4);
    if (!px)
        ct_die("out of memory");
    tex_checker(px, w, h, cells);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(RECT, 0, (GLint)internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    free(px);
}

static void print_int(const char *what, GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    printf("%s: %d\n", what, v);
}

static void print_param(const char *what, GLenum pname)
{
    GLint v = -1;
    glGetTexParameteriv(RECT, pname, &v);
    printf("%s: 0x%04X\n", what, v);
}

static void print_level(const char *what, GLenum target, GLint level)
{
    GLint w = -1, h = -1, internal = -1, depth = -1;
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_HEIGHT, &h);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_INTERNAL_FORMAT, &internal);
    glGetTexLevelParameteriv(target, level, GL_TEXTURE_DEPTH_SIZE, &depth);
    printf("%s: %dx%d internal 0x%04X depth bits %d\n", what, w, h, internal, depth);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 280);
    GLuint tex[8], fbo;
    GLfloat border[4] = {0.9f, 0.2f, 0.7f, 0.5f};
    GLfloat plane_s[4] = {0.31f, 0.05f, 0.0f, -1.5f};
    GLfloat plane_t[4] = {0.02f, 0.17f, 0.0f, -0.8f};
    GLfloat depth[9 * 6];
    unsigned char sub[4 * 3 * 4], back[TW * TH * 4];
    unsigned char block[8] = {0};
    int i, j, w;
    float x, y;

    glClearColor(0.1f, 0.2f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_pixel_ortho(320, 280);
    glGenTextures(8, tex);

    /* Queries of a new rectangle: defaults (edge clamp, linear), the binding. */
    glBindTexture(RECT, tex[0]);
    print_int("binding", GL_TEXTURE_BINDING_RECTANGLE_ARB);
    print_int("max size", GL_MAX_RECTANGLE_TEXTURE_SIZE_ARB);
    print_param("wrap s", GL_TEXTURE_WRAP_S);
    print_param("wrap t", GL_TEXTURE_WRAP_T);
    print_param("wrap r", GL_TEXTURE_WRAP_R);
    print_param("min filter", GL_TEXTURE_MIN_FILTER);
    print_param("mag filter", GL_TEXTURE_MAG_FILTER);
    printf("enabled before: %d\n", glIsEnabled(RECT));
    rect_image(GL_RGBA, TW, TH, 3);
    print_level("rgba level 0", RECT, 0);
    ct_check("setup");

    glEnable(RECT);
    printf("enabled: %d\n", glIsEnabled(RECT));
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Row 0: the wrap modes, nearest then linear, coordinates beyond the image. */
    glTexParameterfv(RECT, GL_TEXTURE_BORDER_COLOR, border);
    for (i = 0; i < 2; i++) {
        GLenum f = i ? GL_LINEAR : GL_NEAREST;
        filters(f, f);
        wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
        cell(-3.0f, -2.0f, TW + 3.0f, TH + 2.0f);
        wraps(GL_CLAMP, GL_CLAMP);
        cell(-3.0f, -2.0f, TW + 3.0f, TH + 2.0f);
        wraps(GL_CLAMP_TO_BORDER, GL_CLAMP_TO_BORDER);
        cell(-3.0f, -2.0f, TW + 3.0f, TH + 2.0f);
        wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER);
        cell(-3.0f, -2.0f, TW + 3.0f, TH + 2.0f);
    }
    /* Row 1: exactly the image, half a texel off, minified with differing filters. */
    wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    filters(GL_LINEAR, GL_LINEAR);
    cell(0.0f, 0.0f, TW, TH);
    cell(0.5f, 0.5f, TW + 0.5f, TH + 0.5f);
    filters(GL_NEAREST, GL_LINEAR);
    cell(0.0f, 0.0f, 3.0f * TW, 5.0f * TH);
    cell(0.0f, 0.0f, 0.4f * TW, 0.6f * TH);
    /* Below a texel a pixel in texels but not times the size: magnified. */
    cell(0.0f, 0.0f, 2.0f, 2.0f);
    cell(3.0f, 1.0f, 3.0f + 36.0f / TW, 1.0f + 36.0f / TH);
    filters(GL_LINEAR, GL_NEAREST);
    cell(0.0f, 0.0f, 3.0f * TW, 5.0f * TH);
    cell(0.0f, 0.0f, 0.4f * TW, 0.6f * TH);
    wraps(GL_CLAMP, GL_CLAMP_TO_BORDER);
    filters(GL_NEAREST, GL_LINEAR);
    cell(-5.0f, -4.0f, 3.0f * TW, 3.0f * TH);
    cell(-1.0f, -1.0f, 0.5f * TW, 0.7f * TH);

    /* Row 2: the texture matrix (scale and rotation) and texgen. */
    wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    filters(GL_LINEAR, GL_LINEAR);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glTranslatef(TW / 2.0f, TH / 2.0f, 0.0f);
    glRotatef(30.0f, 0.0f, 0.0f, 1.0f);
    glScalef((float)TW, (float)TH, 1.0f);
    glTranslatef(-0.5f, -0.5f, 0.0f);
    glMatrixMode(GL_MODELVIEW);
    cell(-0.2f, -0.2f, 1.2f, 1.2f);
    filters(GL_NEAREST, GL_NEAREST);
    cell(-0.2f, -0.2f, 1.2f, 1.2f);
    wraps(GL_CLAMP_TO_BORDER, GL_CLAMP);
    cell(-0.2f, -0.2f, 1.2f, 1.2f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glPushMatrix();
    next_cell(&x, &y);
    glTranslatef(x, y, 0.0f);
    filters(GL_LINEAR, GL_LINEAR);
    tex_quad(0, 0, 36, 36, 0, 0, 0, 0, 0);
    glPopMatrix();
    glPushMatrix();
    next_cell(&x, &y);
    glTranslatef(x, y, 0.0f);
    wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    filters(GL_NEAREST, GL_NEAREST);
    tex_quad(0, 0, 36, 36, 0, 0, 0, 0, 0);
    glPopMatrix();
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    /* Projective coordinates: q divides s and t. */
    next_cell(&x, &y);
    filters(GL_LINEAR, GL_LINEAR);
    glBegin(GL_QUADS);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f);
    glVertex2f(x, y);
    glTexCoord4f(2.0f * TW, 0.0f, 0.0f, 2.0f);
    glVertex2f(x + 36, y);
    glTexCoord4f(0.5f * TW, 0.5f * TH, 0.0f, 0.5f);
    glVertex2f(x + 36, y + 36);
    glTexCoord4f(0.0f, TH, 0.0f, 1.0f);
    glVertex2f(x, y + 36);
    glEnd();
    /* MODULATE with a colour per vertex. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    next_cell(&x, &y);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.3f, 0.3f);
    glTexCoord2f(0.0f, 0.0f);
    glVertex2f(x, y);
    glColor3f(0.3f, 1.0f, 0.3f);
    glTexCoord2f(TW, 0.0f);
    glVertex2f(x + 36, y);
    glColor3f(0.3f, 0.3f, 1.0f);
    glTexCoord2f(TW, TH);
    glVertex2f(x + 36, y + 36);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexCoord2f(0.0f, TH);
    glVertex2f(x, y + 36);
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Row 3: RGB5 (8-bit path), RGBA16 (float path), sub-image, copies. */
    glBindTexture(RECT, tex[1]);
    rect_image(GL_RGB5, 11, 9, 4);
    cell(-1.0f, -1.0f, 12.0f, 10.0f);
    filters(GL_NEAREST, GL_NEAREST);
    cell(-1.0f, -1.0f, 12.0f, 10.0f);
    glBindTexture(RECT, tex[2]);
    rect_image(GL_RGBA16, 11, 9, 4);
    cell(-1.0f, -1.0f, 12.0f, 10.0f);
    for (i = 0; i < 4 * 3 * 4; i++)
        sub[i] = (unsigned char)(i * 21);
    glTexSubImage2D(RECT, 0, 5, 4, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE, sub);
    filters(GL_NEAREST, GL_NEAREST);
    cell(0.0f, 0.0f, 11.0f, 9.0f);
    ct_check("sub images");
    /* A copy of the first cells of row 0 (bottom left of the window). */
    glBindTexture(RECT, tex[3]);
    glCopyTexImage2D(RECT, 0, GL_RGB, 30, 10, 21, 17, 0);
    filters(GL_NEAREST, GL_NEAREST);
    cell(0.0f, 0.0f, 21.0f, 17.0f);
    glCopyTexSubImage2D(RECT, 0, 3, 2, 100, 50, 8, 6);
    filters(GL_LINEAR, GL_LINEAR);
    cell(0.0f, 0.0f, 21.0f, 17.0f);
    ct_check("copies");
    print_level("copy level 0", RECT, 0);

    /* Row 4: a depth rectangle: values, then compared with r (nearest, linear). */
    for (j = 0; j < 6; j++)
        for (i = 0; i < 9; i++)
            depth[j * 9 + i] = (float)(i * 6 + j * 5) / 78.0f;
    glBindTexture(RECT, tex[4]);
    glTexImage2D(RECT, 0, GL_DEPTH_COMPONENT24, 9, 6, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    print_level("depth level 0", RECT, 0);
    filters(GL_NEAREST, GL_NEAREST);
    cell(-1.0f, -1.0f, 10.0f, 7.0f);
    glTexParameteri(RECT, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    filters(GL_LINEAR, GL_LINEAR);
    cell(-1.0f, -1.0f, 10.0f, 7.0f);
    glTexParameteri(RECT, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(RECT, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(RECT, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);
    for (i = 0; i < 3; i++) {
        next_cell(&x, &y);
        filters(i ? GL_LINEAR : GL_NEAREST, i ? GL_LINEAR : GL_NEAREST);
        if (i == 2) {
            glTexParameteri(RECT, GL_TEXTURE_COMPARE_FUNC, GL_GREATER);
            wraps(GL_CLAMP_TO_BORDER, GL_CLAMP);
        }
        glBegin(GL_QUADS);
        glTexCoord3f(-1.0f, -1.0f, 0.1f);
        glVertex2f(x, y);
        glTexCoord3f(10.0f, -1.0f, 0.5f);
        glVertex2f(x + 36, y);
        glTexCoord3f(10.0f, 7.0f, 0.9f);
        glVertex2f(x + 36, y + 36);
        glTexCoord3f(-1.0f, 7.0f, 0.4f);
        glVertex2f(x, y + 36);
        glEnd();
    }
    ct_check("depth");

    /* The target priority: 2D and rectangle on, the rectangle wins; 3D wins over it. */
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    tex_upload_checker(4, 4, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(RECT, tex[0]);
    glEnable(GL_TEXTURE_2D);
    cell(0.0f, 0.0f, TW, TH);
    glDisable(RECT);
    cell(0.0f, 0.0f, 1.0f, 1.0f);
    glEnable(RECT);
    {
        unsigned char vox[2 * 2 * 2 * 4];
        for (i = 0; i < 32; i++)
            vox[i] = (unsigned char)(255 - i * 7);
        glBindTexture(GL_TEXTURE_3D, tex[6]);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, vox);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_3D);
        cell(0.0f, 0.0f, 1.0f, 1.0f);
        glDisable(GL_TEXTURE_3D);
    }
    glDisable(GL_TEXTURE_2D);
    ct_check("priority");

    /* A rectangle as a framebuffer object's colour attachment, drawn into, sampled. */
    glBindTexture(RECT, tex[7]);
    glTexImage2D(RECT, 0, GL_RGBA8, 19, 11, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, tex[7], 0);
    printf("fbo status: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glDisable(RECT);
    glViewport(0, 0, 19, 11);
    glClearColor(0.2f, 0.4f, 0.8f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 19, 0, 11, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.8f, 0.1f);
    glVertex2f(1.0f, 1.0f);
    glColor3f(0.1f, 1.0f, 0.3f);
    glVertex2f(18.0f, 3.0f);
    glColor3f(0.9f, 0.1f, 0.9f);
    glVertex2f(6.0f, 10.5f);
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, tex[7], 0);
    ct_errors("attach to framebuffer 0");
    ct_pixel_ortho(320, 280);
    glEnable(RECT);
    filters(GL_NEAREST, GL_NEAREST);
    cell(0.0f, 0.0f, 19.0f, 11.0f);
    filters(GL_LINEAR, GL_LINEAR);
    cell(-2.0f, -2.0f, 21.0f, 13.0f);
    glDisable(RECT);
    ct_check("fbo");

    /* Multitexture: a 2D texture on unit 0, the rectangle on unit 1 (its own
     * coordinates, texture matrix and texgen), modulated. */
    glBindTexture(GL_TEXTURE_2D, tex[5]);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(RECT, tex[0]);
    glEnable(RECT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    filters(GL_LINEAR, GL_LINEAR);
    wraps(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    for (i = 0; i < 2; i++) {
        next_cell(&x, &y);
        if (i == 1) {
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glTranslatef(-2.0f, 1.0f, 0.0f);
            glScalef(1.5f, 0.75f, 1.0f);
            glMatrixMode(GL_MODELVIEW);
        }
        glBegin(GL_QUADS);
        glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f);
        glVertex2f(x, y);
        glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 0.0f);
        glMultiTexCoord2f(GL_TEXTURE1, TW, 0.0f);
        glVertex2f(x + 36, y);
        glMultiTexCoord2f(GL_TEXTURE0, 1.0f, 1.0f);
        glMultiTexCoord2f(GL_TEXTURE1, TW, TH);
        glVertex2f(x + 36, y + 36);
        glMultiTexCoord2f(GL_TEXTURE0, 0.0f, 1.0f);
        glMultiTexCoord2f(GL_TEXTURE1, 0.0f, TH);
        glVertex2f(x, y + 36);
        glEnd();
    }
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glDisable(RECT);
    glActiveTexture(GL_TEXTURE0);
    glDisable(GL_TEXTURE_2D);
    ct_check("multitexture");

    /* A textured glDrawPixels and glBitmap: the raster position's coordinates. */
    glEnable(RECT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    filters(GL_NEAREST, GL_NEAREST);
    next_cell(&x, &y);
    glTexCoord2f(5.5f, 3.5f);
    glRasterPos2f(x, y);
    {
        unsigned char white[16 * 16 * 4];
        memset(white, 230, sizeof white);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, white);
        glTexCoord2f(11.5f, 1.5f);
        glRasterPos2f(x + 18, y + 18);
        glBitmap(16, 16, 0, 0, 0, 0, white);
    }
    glDisable(RECT);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    ct_check("pixels");

    /* glGetTexImage of the first rectangle. */
    glBindTexture(RECT, tex[0]);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(RECT, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    ct_print_bytes("get tex image", back, 24);
    ct_print_bytes("get tex image end", back + TW * TH * 4 - 24, 24);
    ct_check("get tex image");

    /* Proxies: the largest size fits, one more does not; level 1 is no level. */
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 16384, 16, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    print_level("proxy 16384", GL_PROXY_TEXTURE_RECTANGLE_ARB, 0);
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 16385, 16, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    print_level("proxy 16385", GL_PROXY_TEXTURE_RECTANGLE_ARB, 0);
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_DEPTH_COMPONENT16, 300, 200, 0,
                 GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    print_level("proxy depth", GL_PROXY_TEXTURE_RECTANGLE_ARB, 0);
    ct_errors("proxies");
    /* The largest size glGetIntegerv gives, halved until a proxy takes it. */
    for (w = 1 << 20; w > 0; w /= 2) {
        GLint got = 0;
        glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA8, w, w, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, NULL);
        glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, &got);
        if (got == w)
            break;
    }
    printf("largest square proxy: %d\n", w);

    /* The errors. */
    glBindTexture(RECT, tex[0]);
    glTexImage2D(RECT, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_errors("level 1");
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 1, GL_RGBA, 4, 4, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    ct_errors("proxy level 1");
    glTexImage2D(RECT, 0, GL_RGBA, 4, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_errors("border 1");
    glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 4, 4, 1, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    ct_errors("proxy border 1");
    glTexSubImage2D(RECT, 1, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, sub);
    ct_errors("sub image level 1");
    glCopyTexImage2D(RECT, 1, GL_RGBA, 0, 0, 4, 4, 0);
    ct_errors("copy level 1");
    glCopyTexSubImage2D(RECT, 1, 0, 0, 0, 0, 1, 1);
    ct_errors("copy sub level 1");
    glGetTexImage(RECT, 1, GL_RGBA, GL_UNSIGNED_BYTE, back);
    ct_errors("get image level 1");
    glGetTexLevelParameteriv(RECT, 1, GL_TEXTURE_WIDTH, &i);
    ct_errors("level parameter level 1");
    glTexParameteri(RECT, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    ct_errors("min filter nearest mipmap nearest");
    glTexParameteri(RECT, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    ct_errors("min filter linear mipmap linear");
    glTexParameteri(RECT, GL_TEXTURE_WRAP_S, GL_REPEAT);
    ct_errors("wrap s repeat");
    glTexParameteri(RECT, GL_TEXTURE_WRAP_T, GL_MIRRORED_REPEAT);
    ct_errors("wrap t mirrored repeat");
    glTexParameteri(RECT, GL_TEXTURE_WRAP_R, GL_REPEAT);
    ct_errors("wrap r repeat");
    glTexParameteri(RECT, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    ct_errors("wrap s clamp to border");
    glTexParameteri(RECT, GL_TEXTURE_BASE_LEVEL, 1);
    ct_errors("base level 1");
    glTexParameteri(RECT, GL_TEXTURE_BASE_LEVEL, 0);
    ct_errors("base level 0");
    glTexParameteri(RECT, GL_TEXTURE_MAX_LEVEL, 2);
    ct_errors("max level 2");
    glTexParameteri(RECT, GL_TEXTURE_MAX_LEVEL, 0);
    ct_errors("max level 0");
    {
        /* A maximum level set to the value it has (1000) changes nothing: no error. A
         * priority given before the first bind stays. */
        GLuint fresh;
        GLfloat priority = 0.25f, got = -1.0f;
        glGenTextures(1, &fresh);
        glPrioritizeTextures(1, &fresh, &priority);
        glBindTexture(RECT, fresh);
        glGetTexParameterfv(RECT, GL_TEXTURE_PRIORITY, &got);
        printf("priority before the first bind: %.2f\n", got);
        print_param("fresh max level", GL_TEXTURE_MAX_LEVEL);
        glTexParameteri(RECT, GL_TEXTURE_MAX_LEVEL, 1000);
        ct_errors("max level 1000 again");
        glBindTexture(RECT, tex[0]);
    }
    print_param("wrap s after errors", GL_TEXTURE_WRAP_S);
    print_param("min filter after errors", GL_TEXTURE_MIN_FILTER);
    glTexImage2D(RECT, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    ct_errors("s3tc image");
    glCompressedTexImage2D(RECT, 0, GL_COMPRESSED_RGB_S3TC_DXT1_EXT, 4, 4, 0, 8, block);
    ct_errors("compressed image");
    glCopyTexImage2D(RECT, 0, GL_COMPRESSED_RGBA_S3TC_DXT5_EXT, 0, 0, 4, 4, 0);
    ct_errors("s3tc copy");
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    ct_errors("bind a rectangle as 2D");
    glBindTexture(RECT, tex[5]);
    ct_errors("bind a 2D texture as a rectangle");
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, RECT, tex[0], 1);
    ct_errors("attach level 1");
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[0], 0);
    ct_errors("attach a rectangle as 2D");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGenerateMipmap(RECT);
    ct_errors("generate mipmap");
    glTexParameteri(GL_PROXY_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    ct_errors("parameter of the proxy");
    printf("binding at the end: %d\n", glIsTexture(tex[0]));

    ct_finish(&win, out);
    return 0;
}
