/* draw_buffers: GL_ARB_draw_buffers with fixed-function fragments, which write their one
 * colour to every draw buffer. A framebuffer object of three colour attachments (an
 * RGBA8 texture, an RGB8 renderbuffer, an RGBA8 renderbuffer) and a depth buffer: each
 * cleared alone, then smooth triangles drawn into all three, depth-tested (the later
 * buffers test against the depth the first saw) and blended with the destination's alpha
 * (the RGB8 buffer's alpha stays 1 under overlapping triangles), a glDrawPixels, a
 * glBitmap, a masked glClear and a glCopyPixels into a subset in another order, lines
 * and points; a 4-sample object of two colour renderbuffers resolved one by one;
 * glDrawBuffers' errors, GL_DRAW_BUFFERi, glPushAttrib/glPopAttrib and a display list;
 * on the window (single-buffered: GL_BACK_LEFT is its front). Each attachment is read
 * back with glReadBuffer and shown in the image. */
#include "fbo_common.h"

#define W 200
#define H 150
#define FW 60
#define FH 45

static void print_draw_buffers(const char *what)
{
    GLint v[4];
    int i;
    for (i = 0; i < 4; i++) {
        v[i] = -1;
        glGetIntegerv(GL_DRAW_BUFFER0_ARB + i, &v[i]);
    }
    glGetIntegerv(GL_DRAW_BUFFER, &i);
    printf("%s: GL_DRAW_BUFFER 0x%04X, 0..3 0x%04X 0x%04X 0x%04X 0x%04X\n", what, i, v[0],
           v[1], v[2], v[3]);
}

static void try_buffers(const char *what, GLsizei n, const GLenum *bufs)
{
    glDrawBuffers(n, bufs);
    ct_check(what);
}

static void triangles(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0.5f); glVertex3f(2.5f, 3.2f, 0.5f);
    glColor4f(0, 1, 0, 0.25f); glVertex3f(50.7f, 9.1f, 0.5f);
    glColor4f(0, 0, 1, 1.0f); glVertex3f(14.3f, 40.6f, 0.5f);
    /* Overlapping the first, nearer: drawn over it. */
    glColor4f(1, 1, 0, 0.75f); glVertex3f(20.2f, 5.5f, 0.2f);
    glColor4f(0, 1, 1, 0.5f); glVertex3f(57.1f, 30.3f, 0.2f);
    glColor4f(1, 0, 1, 0.1f); glVertex3f(25.9f, 42.8f, 0.2f);
    /* Overlapping both, farther: hidden where they are. */
    glColor4f(1, 1, 1, 1.0f); glVertex3f(5.0f, 20.0f, 0.8f);
    glColor4f(0.5f, 0.5f, 0.5f, 0.5f); glVertex3f(58.0f, 22.0f, 0.8f);
    glColor4f(0.2f, 0.8f, 0.4f, 0.3f); glVertex3f(30.0f, 44.0f, 0.8f);
    glEnd();
}

/* Reads colour attachment `i` of the read framebuffer and draws it into the window at
 * (x, y); prints pixel (10, 10) and an RGB8 buffer's alpha. */
static void show_attachment(GLuint fbo, int i, int x, int y)
{
    static GLubyte pixels[FW * FH * 4];
    char label[64];
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + i);
    glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
    snprintf(label, sizeof label, "attachment %d pixel (10, 10)", i);
    ct_print_bytes(label, pixels + 4 * (10 * FW + 10), 4);
    snprintf(label, sizeof label, "attachment %d pixel (30, 20)", i);
    ct_print_bytes(label, pixels + 4 * (20 * FW + 30), 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ct_pixel_ortho(W, H);
    glRasterPos2i(x, y);
    glDrawPixels(FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
}

int main(int argc, char **argv)
{
    static const GLenum three[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1,
                                   GL_COLOR_ATTACHMENT2};
    static const GLenum subset[] = {GL_COLOR_ATTACHMENT2, GL_NONE, GL_COLOR_ATTACHMENT0};
    static GLubyte block[8 * 6 * 4];
    static const GLubyte glyph[8] = {0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff};
    GLuint fbo, tex, ms, resolved, list;
    GLint v;
    int i;
    ct_window win = ct_open(W, H);
    glClearColor(0.05f, 0.05f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    glGetIntegerv(GL_MAX_DRAW_BUFFERS_ARB, &v);
    printf("GL_MAX_DRAW_BUFFERS %d\n", v);
    print_draw_buffers("window at first");

    /* The window's errors and buffers. */
    {
        static const GLenum front_left[] = {GL_FRONT_LEFT};
        static const GLenum back_left[] = {GL_BACK_LEFT};
        static const GLenum back[] = {GL_BACK};
        static const GLenum none[] = {GL_NONE, GL_NONE};
        static const GLenum front[] = {GL_FRONT};
        static const GLenum front_and_back[] = {GL_FRONT_AND_BACK};
        static const GLenum twice[] = {GL_FRONT_LEFT, GL_FRONT_LEFT};
        static const GLenum back_twice[] = {GL_BACK, GL_BACK_LEFT};
        static const GLenum attachment[] = {GL_COLOR_ATTACHMENT0};
        static const GLenum aux[] = {GL_AUX0};
        static const GLenum right[] = {GL_FRONT_RIGHT};
        static const GLenum bogus[] = {0x1234};
        static const GLenum nine[9] = {GL_NONE};
        try_buffers("window GL_FRONT_LEFT", 1, front_left);
        print_draw_buffers("window");
        try_buffers("window GL_BACK_LEFT (single-buffered)", 1, back_left);
        print_draw_buffers("window");
        try_buffers("window GL_BACK alone", 1, back);
        print_draw_buffers("window");
        try_buffers("window GL_NONE twice", 2, none);
        print_draw_buffers("window");
        try_buffers("window n = 0", 0, NULL);
        print_draw_buffers("window");
        try_buffers("window GL_FRONT", 1, front);
        try_buffers("window GL_FRONT_AND_BACK", 1, front_and_back);
        try_buffers("window GL_FRONT_LEFT twice", 2, twice);
        try_buffers("window GL_BACK and GL_BACK_LEFT", 2, back_twice);
        try_buffers("window GL_COLOR_ATTACHMENT0", 1, attachment);
        try_buffers("window GL_AUX0", 1, aux);
        try_buffers("window GL_FRONT_RIGHT", 1, right);
        try_buffers("window 0x1234", 1, bogus);
        try_buffers("window n = 9", 9, nine);
        try_buffers("window n = -1", -1, front_left);
        print_draw_buffers("window after the errors");
        glBegin(GL_POINTS);
        glDrawBuffers(1, front_left);
        glEnd();
        ct_check("glDrawBuffers inside glBegin");
        glDrawBuffer(GL_FRONT);
        print_draw_buffers("window glDrawBuffer(GL_FRONT)");
    }

    /* The object: an RGBA8 texture, an RGB8 and an RGBA8 renderbuffer, depth. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, FW, FH, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGB8, FW, FH));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT2, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, FW, FH));
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_DEPTH_COMPONENT24, FW, FH));
    print_draw_buffers("object at first");
    printf("object status 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    {
        static const GLenum front_left[] = {GL_FRONT_LEFT};
        static const GLenum back[] = {GL_BACK};
        static const GLenum twice[] = {GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT1};
        static const GLenum eighth[] = {GL_COLOR_ATTACHMENT8};
        static const GLenum last[] = {GL_COLOR_ATTACHMENT7};
        static const GLenum unattached[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT5};
        try_buffers("object GL_FRONT_LEFT", 1, front_left);
        try_buffers("object GL_BACK", 1, back);
        try_buffers("object GL_COLOR_ATTACHMENT1 twice", 2, twice);
        try_buffers("object GL_COLOR_ATTACHMENT8", 1, eighth);
        try_buffers("object GL_COLOR_ATTACHMENT7", 1, last);
        printf("object status, draw buffer 7 unattached: 0x%04X\n",
               glCheckFramebufferStatus(GL_FRAMEBUFFER));
        try_buffers("object attachments 0 and 5", 2, unattached);
        printf("object status, draw buffer 1 unattached: 0x%04X\n",
               glCheckFramebufferStatus(GL_FRAMEBUFFER));
    }

    /* Each cleared alone, to its own colour (alpha 0.5 where there is alpha). */
    ct_pixel_ortho(FW, FH);
    for (i = 0; i < 3; i++) {
        glDrawBuffer(GL_COLOR_ATTACHMENT0 + i);
        glClearColor(0.2f * (float)i, 0.3f, 0.6f - 0.2f * (float)i, 0.5f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDrawBuffers(3, three);
    print_draw_buffers("object three");
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ONE_MINUS_DST_ALPHA);
    triangles();
    glDisable(GL_BLEND);
    glDisable(GL_DEPTH_TEST);
    ct_check("triangles into three");

    /* Lines and points, a glDrawPixels and a glBitmap into all three. */
    glBegin(GL_LINES);
    glColor3f(1, 0.5f, 0); glVertex2f(2.5f, 43.5f); glVertex2f(58.5f, 35.5f);
    glEnd();
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    glColor3f(0, 0.5f, 1); glVertex2f(52.5f, 4.5f);
    glEnd();
    glPointSize(1.0f);
    for (i = 0; i < 8 * 6 * 4; i++)
        block[i] = (GLubyte)(i * 37);
    glRasterPos2i(44, 36);
    glDrawPixels(8, 6, GL_RGBA, GL_UNSIGNED_BYTE, block);
    glColor3f(1, 1, 1);
    glRasterPos2i(4, 34);
    glBitmap(8, 8, 0, 0, 0, 0, glyph);
    ct_check("lines, points, pixels into three");

    /* A subset in another order: a masked clear of a rectangle, a copy of attachment 1. */
    glDrawBuffers(3, subset);
    print_draw_buffers("object subset");
    glEnable(GL_SCISSOR_TEST);
    glScissor(40, 2, 15, 10);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glClearColor(0.9f, 0.9f, 0.1f, 0.9f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    glReadBuffer(GL_COLOR_ATTACHMENT1);
    glRasterPos2i(0, 0);
    glCopyPixels(20, 15, 12, 10, GL_COLOR);
    ct_check("subset clear and copy");

    /* Pushed, changed, popped; a display list of glDrawBuffers. */
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glDrawBuffers(2, three);
    print_draw_buffers("object pushed then two");
    glPopAttrib();
    print_draw_buffers("object popped");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawBuffers(2, three + 1);
    glEndList();
    print_draw_buffers("object after compiling");
    glCallList(list);
    print_draw_buffers("object after the list");
    glColor3f(0.6f, 0.1f, 0.9f);
    glRectf(2, 2, 9, 9);
    ct_check("list");

    for (i = 0; i < 3; i++)
        show_attachment(fbo, i, 4 + i * (FW + 4), H - FH - 4);

    /* A 4-sample object of two colour renderbuffers, each resolved into `resolved`. */
    glGenFramebuffers(1, &ms);
    glBindFramebuffer(GL_FRAMEBUFFER, ms);
    for (i = 0; i < 2; i++) {
        GLuint rb;
        glGenRenderbuffers(1, &rb);
        glBindRenderbuffer(GL_RENDERBUFFER, rb);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, FW, FH);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_RENDERBUFFER,
                                  rb);
    }
    printf("multisample object status 0x%04X\n", glCheckFramebufferStatus(GL_FRAMEBUFFER));
    ct_pixel_ortho(FW, FH);
    for (i = 0; i < 2; i++) {
        glDrawBuffer(GL_COLOR_ATTACHMENT0 + i);
        glClearColor(0.1f, 0.2f * (float)(i + 1), 0.3f, 1);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDrawBuffers(2, three);
    triangles();
    ct_check("triangles into two samples buffers");
    glGenFramebuffers(1, &resolved);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
    glFramebufferRenderbuffer(GL_DRAW_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              ct_renderbuffer(GL_RGBA8, FW, FH));
    for (i = 0; i < 2; i++) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, ms);
        glReadBuffer(GL_COLOR_ATTACHMENT0 + i);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved);
        glBlitFramebuffer(0, 0, FW, FH, 0, 0, FW, FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        ct_check("resolve");
        show_attachment(resolved, 0, 4 + i * (FW + 4), H - 2 * FH - 8);
    }

    /* A blit into two draw buffers of the first object. */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    {
        static const GLenum two[] = {GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
        glDrawBuffers(2, two);
    }
    glBlitFramebuffer(0, 0, FW / 2, FH, FW / 2, 0, FW, FH, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ct_check("blit into two");
    show_attachment(fbo, 1, 4 + 2 * (FW + 4), H - 2 * FH - 8);
    show_attachment(fbo, 2, 4, 2);

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    print_draw_buffers("window at the end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
