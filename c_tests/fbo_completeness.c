/* fbo_completeness: a framebuffer object that becomes complete without being bound
 * again (a 0x0 texture image given storage, a missing mipmap level made), a 3D
 * texture's slices past its last (incomplete), attachments of different sizes (a
 * level drawn beside a larger one: what lies outside the smaller stays), and blending
 * into alpha, luminance, luminance-alpha and intensity textures and renderbuffers
 * (GL_DST_ALPHA reads 1 where the format has no alpha), read back as Mesa rebases
 * them. Each object's pixels are drawn into the window; statuses and values on
 * stdout. */
#include "fbo_common.h"

#define W 160
#define H 96

static GLuint fbo;

static void status(const char *what)
{
    GLenum s = glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER);
    printf("%s: status 0x%04X", what, s);
    ct_check("");
}

static void rect(float x0, float x1)
{
    glBegin(GL_QUADS);
    glVertex2f(x0, -1);
    glVertex2f(x1, -1);
    glVertex2f(x1, 1);
    glVertex2f(x0, 1);
    glEnd();
}

/* Reads row `y` of the read framebuffer (w pixels) and prints it. */
static void print_row(const char *what, int y, int w)
{
    unsigned char px[4 * 16];
    glReadPixels(0, y, w, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%s:", what);
    for (int i = 0; i < w; i++)
        printf(" %d,%d,%d,%d", px[4 * i], px[4 * i + 1], px[4 * i + 2], px[4 * i + 3]);
    printf("\n");
}

/* Copies the read framebuffer's w x h pixels into the window at (x, y). */
static void show(int x, int y, int w, int h)
{
    unsigned char px[4 * 64 * 64];
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glWindowPos2i(x, y);
    glDrawPixels(w, h, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
}

static void becomes_complete(void)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    status("0x0 image");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    status("8x8 image");
    glViewport(0, 0, 8, 8);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 1);
    rect(0, 1);
    print_row("0x0 image given storage", 0, 8);
    show(2, 2, 8, 8);

    /* Level 2 attached before it exists (GL_TEXTURE_MAX_LEVEL 2). */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 2);
    status("level 2 missing");
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    status("level 2 made");
    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0, 0, 1);
    rect(-1, 0);
    {
        unsigned char px[4 * 8 * 8];
        glGetTexImage(GL_TEXTURE_2D, 2, GL_RGBA, GL_UNSIGNED_BYTE, px);
        printf("level 2 texel 0: %d,%d,%d,%d texel 7: %d,%d,%d,%d\n", px[0], px[1], px[2],
               px[3], px[28], px[29], px[30], px[31]);
    }
    show(12, 2, 8, 8);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    glDeleteTextures(1, &tex);
}

static void slices(void)
{
    GLuint tex;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_3D, tex);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    for (int s = 6; s < 10; s++) {
        char what[32];
        glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, tex, 0, s);
        snprintf(what, sizeof what, "3D slice %d of 8", s);
        status(what);
    }
    glFramebufferTexture3D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_3D, 0, 0, 0);
    glDeleteTextures(1, &tex);
}

/* Colour levels and depth levels attached one after the other, so for a moment a
 * level sits beside the other texture's larger level; each level's clear must stay. */
static void mismatched_levels(void)
{
    enum { S = 24, LEVELS = 5 };
    GLuint color, depth;
    glGenTextures(1, &color);
    glBindTexture(GL_TEXTURE_2D, color);
    for (int l = 0; l < LEVELS; l++)
        glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, S >> l, S >> l, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenTextures(1, &depth);
    glBindTexture(GL_TEXTURE_2D, depth);
    for (int l = 0; l < LEVELS; l++)
        glTexImage2D(GL_TEXTURE_2D, l, GL_DEPTH_COMPONENT16, S >> l, S >> l, 0,
                     GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, NULL);
    for (int pass = 0; pass < 2; pass++) {
        for (int l = 0; l < LEVELS; l++) {
            int d = S >> l;
            float v = (float)(l + 1) / LEVELS;
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, l);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, l);
            if (pass == 0) {
                glClearDepth(v);
                glClearColor(v, 1 - v, 0.5f, 1);
                glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
                /* The colour level alone beside the next depth level: drawing covers
                 * the common part only. */
                if (l + 1 < LEVELS) {
                    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D,
                                           depth, l + 1);
                    glViewport(0, 0, d, d);
                    glColor3f(0, 0, 1);
                    rect(-1, 1);
                }
                continue;
            }
            float z[S * S];
            int bad = 0;
            glReadPixels(0, 0, d, d, GL_DEPTH_COMPONENT, GL_FLOAT, z);
            for (int i = 0; i < d * d; i++)
                bad += fabsf(z[i] - v) > 0.001f;
            printf("level %d (%dx%d): status 0x%04X, %d depths off %.3f\n", l, d, d,
                   glCheckFramebufferStatus(GL_FRAMEBUFFER), bad, v);
            show(22 + (S + 2) * l, 2, d, d);
        }
    }
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, 0, 0);
    glDeleteTextures(1, &color);
    glDeleteTextures(1, &depth);
    glClearDepth(1);
}

static void blend_formats(void)
{
    static const GLenum formats[] = {GL_INTENSITY8, GL_INTENSITY, GL_LUMINANCE8,
                                     GL_LUMINANCE8_ALPHA8, GL_ALPHA8, GL_RGB8, GL_RGBA8};
    static const char *names[] = {"INTENSITY8", "INTENSITY", "LUMINANCE8", "LUMINANCE8_ALPHA8",
                                  "ALPHA8", "RGB8", "RGBA8"};
    int n = (int)(sizeof formats / sizeof formats[0]);
    for (int rb = 0; rb < 2; rb++) {
        for (int f = 0; f < n; f++) {
            GLuint tex = 0, r = 0;
            char what[64];
            if (rb) {
                r = ct_renderbuffer(formats[f], 8, 8);
                glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, r);
            } else {
                glGenTextures(1, &tex);
                glBindTexture(GL_TEXTURE_2D, tex);
                glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
                glTexImage2D(GL_TEXTURE_2D, 0, formats[f], 8, 8, 0, GL_RGBA, GL_FLOAT, NULL);
                glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
            }
            snprintf(what, sizeof what, "%s %s", rb ? "renderbuffer" : "texture", names[f]);
            status(what);
            glViewport(0, 0, 8, 8);
            glDisable(GL_BLEND);
            glClearColor(0.3f, 0.5f, 0.6f, 0.2f);
            glClear(GL_COLOR_BUFFER_BIT);
            glColor4f(0.9f, 0.4f, 0.7f, 0.5f);
            rect(-0.5f, 1);
            glEnable(GL_BLEND);
            glColor4f(0.8f, 0.3f, 0.5f, 0.9f);
            glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
            rect(-1, -0.75f);
            rect(-0.5f, -0.25f);
            glBlendFunc(GL_SRC_ALPHA_SATURATE, GL_ONE);
            rect(-0.25f, 0);
            glColor4f(0.2f, 0.3f, 0.5f, 0.3f);
            rect(0, 0.25f);
            glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA);
            rect(0.25f, 0.5f);
            glBlendFuncSeparate(GL_DST_COLOR, GL_ONE_MINUS_DST_ALPHA, GL_ONE, GL_DST_ALPHA);
            rect(0.5f, 0.75f);
            glDisable(GL_BLEND);
            glBlendFunc(GL_ONE, GL_ZERO);
            print_row(what, 4, 8);
            show(2 + 10 * f, 40 + 10 * rb, 8, 8);
            if (tex) {
                unsigned char px[4 * 64];
                glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
                printf("  as a texture: %d,%d,%d,%d %d,%d,%d,%d\n", px[0], px[1], px[2], px[3],
                       px[28], px[29], px[30], px[31]);
                /* Drawn with it, as the window sees it. */
                glBindFramebuffer(GL_FRAMEBUFFER, 0);
                ct_pixel_ortho(W, H);
                glEnable(GL_TEXTURE_2D);
                glColor4f(1, 1, 1, 1);
                glBegin(GL_QUADS);
                glTexCoord2f(0, 0); glVertex2f(2 + 10 * f, 62);
                glTexCoord2f(1, 0); glVertex2f(10 + 10 * f, 62);
                glTexCoord2f(1, 1); glVertex2f(10 + 10 * f, 70);
                glTexCoord2f(0, 1); glVertex2f(2 + 10 * f, 70);
                glEnd();
                glDisable(GL_TEXTURE_2D);
                glMatrixMode(GL_PROJECTION);
                glLoadIdentity();
                glMatrixMode(GL_MODELVIEW);
                glBindFramebuffer(GL_FRAMEBUFFER, fbo);
            }
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, 0, 0);
            glDeleteTextures(1, &tex);
            glDeleteRenderbuffers(1, &r);
        }
    }
}

int main(int argc, char **argv)
{
    ct_window win = ct_open(W, H);
    glClearColor(0.2f, 0.2f, 0.25f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    becomes_complete();
    slices();
    mismatched_levels();
    blend_formats();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
