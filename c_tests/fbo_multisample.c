/* fbo_multisample: multisample renderbuffers (ARB_framebuffer_object's
 * glRenderbufferStorageMultisample): the sample counts Mesa gives each request, their
 * completeness, GL_SAMPLES and GL_SAMPLE_BUFFERS while one is bound, triangles drawn
 * into 4 samples (coverage and depth per sample, colour per pixel: smooth, textured,
 * blended, depth-tested and stencilled), lines (rectangles there) and points (squares) and resolved by glBlitFramebuffer into the window
 * and into a single-sample object, a sample-to-sample blit, the multisample operations
 * (GL_MULTISAMPLE off, glSampleCoverage, alpha to coverage and to one), and the errors
 * of reading pixels from, or scaling a blit of, a multisample buffer. */
#include "fbo_common.h"

#define W 160
#define H 120
#define FW 75
#define FH 53

static GLuint multisample_renderbuffer(int samples, GLenum format)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, FW, FH);
    return rb;
}

static GLuint multisample_fbo(int samples)
{
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              multisample_renderbuffer(samples, GL_RGBA8));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              multisample_renderbuffer(samples, GL_DEPTH24_STENCIL8));
    return fbo;
}

static void scene(void)
{
    static GLubyte texels[8 * 8 * 4];
    GLuint tex;
    int i;
    for (i = 0; i < 8 * 8 * 4; i++)
        texels[i] = (GLubyte)((i * 29) ^ (i >> 2));
    glViewport(0, 0, FW, FH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, FW, 0, FH, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* Smooth triangles of many slopes, and a thin sliver. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(3.2f, 2.7f);
    glColor3f(0, 1, 0); glVertex2f(30.6f, 9.1f);
    glColor3f(0, 0, 1); glVertex2f(11.3f, 29.8f);
    glColor3f(1, 1, 0); glVertex2f(33.0f, 3.0f);
    glColor3f(1, 0, 1); glVertex2f(36.5f, 30.0f);
    glColor3f(0, 1, 1); glVertex2f(34.2f, 30.4f);
    glEnd();

    /* Depth: two triangles through each other. */
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.6f, 0.1f);
    glVertex3f(40.0f, 3.0f, -0.8f); glVertex3f(72.0f, 8.0f, 0.8f); glVertex3f(50.0f, 28.0f, 0.0f);
    glColor3f(0.2f, 0.7f, 0.9f);
    glVertex3f(42.0f, 25.0f, 0.6f); glVertex3f(71.0f, 2.0f, -0.6f); glVertex3f(68.0f, 29.0f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* Textured, then blended over. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1, 1, 1);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(0, 0); glVertex2f(4.4f, 33.3f);
    glTexCoord2f(1, 0); glVertex2f(33.1f, 36.2f);
    glTexCoord2f(0.5f, 1); glVertex2f(15.7f, 51.6f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteTextures(1, &tex);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 1, 1, 0.5f);
    glVertex2f(8.0f, 40.0f); glVertex2f(30.5f, 44.5f); glVertex2f(12.0f, 50.9f);
    glEnd();
    glDisable(GL_BLEND);

    /* Lines: rectangles there, of widths 1, 2.5 and 4. */
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(2.5f, 31.0f);
    glColor3f(1, 0, 0); glVertex2f(36.0f, 33.5f);
    glEnd();
    glLineWidth(2.5f);
    glBegin(GL_LINE_STRIP);
    glColor3f(0, 1, 0); glVertex2f(36.2f, 2.2f);
    glColor3f(0, 0, 1); glVertex2f(38.7f, 29.4f);
    glColor3f(1, 1, 0); glVertex2f(60.1f, 30.2f);
    glEnd();
    glLineWidth(4.0f);
    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0.5f); glVertex2f(60.0f, 2.0f); glVertex2f(73.0f, 20.0f);
    glEnd();
    glLineWidth(1.0f);

    /* Points: squares there, of sizes 1, 2.5 and 5. */
    glBegin(GL_POINTS);
    glColor3f(1, 0.2f, 0.8f); glVertex2f(66.3f, 22.7f);
    glEnd();
    glPointSize(2.5f);
    glBegin(GL_POINTS);
    glColor3f(0.2f, 1, 0.8f); glVertex2f(69.0f, 25.5f); glVertex2f(63.6f, 26.1f);
    glEnd();
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1); glVertex2f(58.2f, 23.8f);
    glEnd();
    glPointSize(1.0f);

    /* Stencil: a triangle writes 1, a rectangle drawn where it is 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_TRIANGLES);
    glVertex2f(40.3f, 33.1f); glVertex2f(72.8f, 35.6f); glVertex2f(55.2f, 51.4f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.3f, 1.0f, 0.4f);
    glRectf(38.0f, 31.0f, 74.0f, 52.0f);
    glDisable(GL_STENCIL_TEST);
}

int main(int argc, char **argv)
{
    static GLubyte pixels[FW * FH * 4];
    GLuint fbo, resolved, copy, rb;
    GLint v[4], samples[6];
    int i;
    ct_window win = ct_open(W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glGetIntegerv(GL_MAX_SAMPLES, v);
    printf("GL_MAX_SAMPLES %d\n", v[0]);
    for (i = 0; i <= 5; i++) {
        rb = multisample_renderbuffer(i, GL_RGBA8);
        samples[i] = -1;
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples[i]);
        printf("%d samples asked: %d, %s\n", i, samples[i], ct_error_name(glGetError()));
        glDeleteRenderbuffers(1, &rb);
    }

    fbo = multisample_fbo(4);
    printf("multisample object: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glGetIntegerv(GL_SAMPLE_BUFFERS, &v[0]);
    glGetIntegerv(GL_SAMPLES, &v[1]);
    printf("bound: GL_SAMPLE_BUFFERS %d GL_SAMPLES %d\n", v[0], v[1]);
    scene();
    ct_check("drawing into 4 samples");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    ct_check("glReadPixels from the multisample object");

    /* Resolved into the window, and into a single-sample object read back. */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, FW, FH, 2, 2, FW + 2, FH + 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("resolve into the window");
    glBlitFramebuffer(0, 0, FW, FH, 2, 2, FW + 12, FH + 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("scaled blit of a multisample object");
    glGenFramebuffers(1, &resolved);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, FW, FH));
    glBlitFramebuffer(0, 0, FW, FH, 0, 0, FW, FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
    glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    ct_print_bytes("resolved pixel (5, 5)", pixels + 4 * (5 * FW + 5), 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glRasterPos2i(0, 0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, W, 0, H, -1, 1);
    glRasterPos2i(FW + 6, 2);
    glDrawPixels(FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    /* Sample to sample into a second multisample object, then resolved. */
    copy = multisample_fbo(4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, copy);
    glBlitFramebuffer(0, 0, FW, FH, 0, 0, FW, FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("sample to sample");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, copy);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, FW, FH, 2, FH + 6, FW + 2, 2 * FH + 6, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    ct_check("resolve of the copy");

    /* The multisample operations, each on one triangle. */
    {
        static const float coverage[3][2] = {{0.5f, 0}, {0.5f, 1}, {0.75f, 0}};
        multisample_fbo(4);
        glClearColor(0, 0, 0, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(0, FW, 0, FH, -1, 1);
        glDisable(GL_MULTISAMPLE);
        glColor3f(1, 0.5f, 0);
        glBegin(GL_TRIANGLES);
        glVertex2f(2.3f, 2.1f); glVertex2f(22.7f, 6.4f); glVertex2f(8.9f, 24.6f);
        glEnd();
        glEnable(GL_MULTISAMPLE);
        glEnable(GL_SAMPLE_COVERAGE);
        for (i = 0; i < 3; i++) {
            float x = 26.0f + 16.0f * (float)i;
            glSampleCoverage(coverage[i][0], coverage[i][1] != 0);
            glColor3f(0.2f, 0.9f, 0.3f + 0.3f * (float)i);
            glBegin(GL_TRIANGLES);
            glVertex2f(x, 2.2f); glVertex2f(x + 14.6f, 4.9f); glVertex2f(x + 4.1f, 24.3f);
            glEnd();
        }
        glDisable(GL_SAMPLE_COVERAGE);
        glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
        glBegin(GL_TRIANGLES);
        glColor4f(1, 1, 1, 0.0f); glVertex2f(2.5f, 28.0f);
        glColor4f(1, 1, 1, 1.0f); glVertex2f(36.0f, 30.0f);
        glColor4f(1, 1, 1, 0.6f); glVertex2f(14.0f, 51.0f);
        glEnd();
        glEnable(GL_SAMPLE_ALPHA_TO_ONE);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glBegin(GL_TRIANGLES);
        glColor4f(0.3f, 0.6f, 1, 0.2f); glVertex2f(40.0f, 28.0f);
        glColor4f(0.3f, 0.6f, 1, 0.9f); glVertex2f(73.0f, 31.0f);
        glColor4f(0.3f, 0.6f, 1, 0.5f); glVertex2f(52.0f, 51.5f);
        glEnd();
        glDisable(GL_BLEND);
        glDisable(GL_SAMPLE_ALPHA_TO_ONE);
        glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
        ct_check("multisample operations");
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
        glBlitFramebuffer(0, 0, FW, FH, FW + 6, FH + 6, 2 * FW + 6, 2 * FH + 6,
                          GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }

    /* Attachments of different sample counts. */
    glBindFramebuffer(GL_FRAMEBUFFER, copy);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, FW, FH));
    printf("mixed sample counts: 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glBindFramebuffer(GL_FRAMEBUFFER, 0);

    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
