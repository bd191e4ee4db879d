/* fbo_blit: glBlitFramebuffer between framebuffer objects and the window: 1:1 copies,
 * scaled up and down with GL_NEAREST and GL_LINEAR, mirrored, partly outside the
 * source, under the scissor test and a colour mask, depth and stencil blits read back,
 * the window blitted into an object, and the errors Mesa records. */
#include "fbo_common.h"

#define W 200
#define H 150
#define FW 40
#define FH 30

static GLuint object(GLenum color_format, GLenum depth_format, int w, int h)
{
    GLuint fbo;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (color_format)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  ct_renderbuffer(color_format, w, h));
    if (depth_format)
        glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                                  depth_format == GL_DEPTH24_STENCIL8 ? GL_DEPTH_STENCIL_ATTACHMENT
                                                                      : GL_DEPTH_ATTACHMENT,
                                  GL_RENDERBUFFER, ct_renderbuffer(depth_format, w, h));
    return fbo;
}

/* A small picture with sharp and smooth parts, depth and stencil. */
static void draw_picture(int w, int h)
{
    int i;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, 0, h, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.9f, 0.9f, 0.2f, 1.0f);
    glClearDepth(0.75);
    glClearStencil(3);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 7, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(1, 1, -0.5f);
    glColor3f(0, 1, 0); glVertex3f((float)w - 2, 3, 0.5f);
    glColor3f(0, 0, 1); glVertex3f((float)w / 2, (float)h - 1, 0.0f);
    glEnd();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);
    for (i = 0; i < w; i += 4) {
        glColor3f(0, 0, 0);
        glRecti(i, h - 4, i + 2, h);
    }
    glColor3f(1, 1, 1);
    glRecti(0, 0, 3, 3);
}

int main(int argc, char **argv)
{
    ct_window win = ct_open(W, H);
    GLuint a, b, d16, rgb;
    GLuint z[4], src_z[4];
    GLubyte s[4];

    glClearColor(0.2f, 0.2f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    a = object(GL_RGBA8, GL_DEPTH24_STENCIL8, FW, FH);
    draw_picture(FW, FH);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    /* 1:1, scaled up by 2 (nearest) and by 1.5 (linear), down by 2 (linear), mirrored
     * in x and in y, partly outside the source. */
    glBlitFramebuffer(0, 0, FW, FH, 2, 2, 2 + FW, 2 + FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(0, 0, FW, FH, 46, 2, 46 + 2 * FW, 2 + 2 * FH, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBlitFramebuffer(0, 0, FW, FH, 130, 2, 190, 47, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBlitFramebuffer(0, 0, FW, FH, 130, 50, 150, 65, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBlitFramebuffer(FW, 0, 0, FH, 2, 66, 2 + FW, 66 + FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(0, FH, FW, 0, 46, 66, 46 + FW, 66 + FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(-10, -10, FW + 10, FH + 10, 90, 66, 90 + FW + 20, 66 + FH + 20,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("blits into the window");
    /* Under the scissor test and a colour mask. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 110, 20, 20);
    glBlitFramebuffer(0, 0, FW, FH, 2, 105, 2 + FW, 105 + FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glBlitFramebuffer(0, 0, FW, FH, 46, 105, 46 + FW, 105 + FH, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    ct_check("scissored and masked blits");

    /* Depth and stencil from one object to another, read back. */
    b = object(GL_RGBA8, GL_DEPTH24_STENCIL8, FW, FH);
    glClearDepth(0.25);
    glClearStencil(1);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBlitFramebuffer(0, 0, FW / 2, FH, 0, 0, FW / 2, FH, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(FW / 2, 0, FW, FH, FW / 2, 0, FW, FH, GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    ct_check("depth and stencil blits");
    /* The blit copies depth as it is. (The source's values themselves are not printed:
     * Mesa rasterizes into objects bottom row first, into windows top row first, and
     * softgl's interpolation follows the window's, a difference of 1 in 24 bits at
     * some pixels of an object.) */
    glReadPixels(5, 2, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, src_z);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, b);
    glReadPixels(5, 2, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("blitted depth equals the source's: %d %d %d %d\n", z[0] == src_z[0],
           z[1] == src_z[1], z[2] == src_z[2], z[3] == src_z[3]);
    glReadPixels(FW / 2 + 5, 2, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("depth not blitted: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    glReadPixels(FW - 8, 2, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    ct_print_bytes("blitted stencil", s, 4);
    glReadPixels(2, 2, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    ct_print_bytes("stencil not blitted", s, 4);

    /* The window into an object, and back out scaled. */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, b);
    glBlitFramebuffer(40, 40, 80, 70, 0, 0, FW, FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, b);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, FW, FH, 150, 100, 150 + FW, 100 + FH + 15, GL_COLOR_BUFFER_BIT,
                      GL_LINEAR);
    ct_check("window into an object and back");

    /* Errors. */
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, 0x8000, GL_NEAREST);
    ct_check("unknown mask bit");
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_LINEAR_MIPMAP_LINEAR);
    ct_check("bad filter");
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, a);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
    ct_check("linear depth");
    d16 = object(GL_RGBA8, GL_DEPTH_COMPONENT16, FW, FH);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, a);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    ct_check("depth formats differ");
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("colour between sizes of depth");
    rgb = object(0, 0, FW, FH);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("into an incomplete object");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBegin(GL_POINTS);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glEnd();
    ct_check("inside glBegin/glEnd");

    glDeleteFramebuffers(1, &a);
    glDeleteFramebuffers(1, &b);
    glDeleteFramebuffers(1, &d16);
    glDeleteFramebuffers(1, &rgb);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
