/* fbo_renderbuffers: framebuffer objects with renderbuffer attachments
 * (ARB_framebuffer_object): completeness status codes, renderbuffer and attachment
 * queries, drawing (depth- and stencil-tested) into an RGBA8 + depth-stencil object,
 * reading it back, an RGB8 object (alpha reads 1, is not written), copies from an
 * object into the window through the read binding, separate draw and read bindings,
 * and the errors of bad arguments and of drawing into an incomplete object. The window
 * shows what was read and copied; the window's own drawing survives the binds. */
#include "fbo_common.h"

#define W 160
#define H 120
#define FW 48
#define FH 40

static const char *status_name(GLenum s)
{
    switch (s) {
    case GL_FRAMEBUFFER_COMPLETE: return "complete";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "incomplete attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "missing attachment";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "incomplete draw buffer";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "incomplete read buffer";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "unsupported";
    case 0: return "0";
    default: return "other";
    }
}

static void status(const char *what, GLenum target)
{
    printf("%s: %s\n", what, status_name(glCheckFramebufferStatus(target)));
    ct_check(what);
}

static void print_renderbuffer(const char *name, GLenum format)
{
    static const GLenum q[] = {GL_RENDERBUFFER_WIDTH, GL_RENDERBUFFER_HEIGHT,
                               GL_RENDERBUFFER_INTERNAL_FORMAT, GL_RENDERBUFFER_RED_SIZE,
                               GL_RENDERBUFFER_GREEN_SIZE, GL_RENDERBUFFER_BLUE_SIZE,
                               GL_RENDERBUFFER_ALPHA_SIZE, GL_RENDERBUFFER_DEPTH_SIZE,
                               GL_RENDERBUFFER_STENCIL_SIZE, GL_RENDERBUFFER_SAMPLES};
    GLint v[10];
    GLuint rb = ct_renderbuffer(format, 5, 3);
    int i;
    for (i = 0; i < 10; i++)
        glGetRenderbufferParameteriv(GL_RENDERBUFFER, q[i], &v[i]);
    printf("renderbuffer %-18s", name);
    for (i = 0; i < 10; i++)
        printf(" %d", v[i]);
    printf("\n");
    glDeleteRenderbuffers(1, &rb);
}

/* Depth-tested triangles and a stencilled quad, in the current framebuffer. */
static void draw_scene(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1, 1, -1, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.2f, 0.3f, 0.5f);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0.25f); glVertex3f(-0.9f, -0.8f, 0.5f);
    glColor4f(0, 1, 0, 0.5f); glVertex3f(0.8f, -0.6f, -0.5f);
    glColor4f(0, 0, 1, 0.75f); glVertex3f(-0.2f, 0.9f, 0.0f);
    glColor4f(1, 1, 0, 1); glVertex3f(-0.8f, 0.7f, -0.2f);
    glColor4f(0, 1, 1, 1); glVertex3f(0.9f, 0.5f, 0.3f);
    glColor4f(1, 0, 1, 1); glVertex3f(0.1f, -0.9f, -0.1f);
    glEnd();
    glStencilFunc(GL_EQUAL, 0, 0xFF);
    glDisable(GL_DEPTH_TEST);
    glColor4f(1, 1, 1, 1);
    glRectf(0.3f, 0.3f, 1.0f, 1.0f);
    glDisable(GL_STENCIL_TEST);
}

int main(int argc, char **argv)
{
    ct_window win = ct_open(W, H);
    GLuint fbo, fbo_rgb, empty, color, depth_stencil, rgb, d24, s8, zero, misc[2];
    GLint v = 0;
    GLfloat z[4];
    GLubyte px[FW * FH * 4], st[8];

    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &v);
    printf("max renderbuffer size: %d\n", v);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &v);
    printf("max colour attachments: %d\n", v);
    status("window status", GL_FRAMEBUFFER);

    print_renderbuffer("GL_RGBA8", GL_RGBA8);
    print_renderbuffer("GL_RGB", GL_RGB);
    print_renderbuffer("GL_ALPHA8", GL_ALPHA8);
    print_renderbuffer("GL_DEPTH_COMPONENT", GL_DEPTH_COMPONENT);
    print_renderbuffer("GL_DEPTH_COMPONENT16", GL_DEPTH_COMPONENT16);
    print_renderbuffer("GL_DEPTH_COMPONENT32", GL_DEPTH_COMPONENT32);
    print_renderbuffer("GL_STENCIL_INDEX4", GL_STENCIL_INDEX4);
    print_renderbuffer("GL_DEPTH24_STENCIL8", GL_DEPTH24_STENCIL8);

    /* The window's own frame, drawn first: it must survive the binds below. */
    draw_scene(W, H);

    /* Completeness. */
    glGenFramebuffers(1, &empty);
    printf("is framebuffer before bind: %d\n", glIsFramebuffer(empty));
    glBindFramebuffer(GL_FRAMEBUFFER, empty);
    printf("is framebuffer after bind: %d\n", glIsFramebuffer(empty));
    status("no attachments", GL_FRAMEBUFFER);
    glGenRenderbuffers(1, &zero);
    glBindRenderbuffer(GL_RENDERBUFFER, zero);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, zero);
    status("renderbuffer without storage", GL_FRAMEBUFFER);
    d24 = ct_renderbuffer(GL_DEPTH_COMPONENT24, FW, FH);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, d24);
    status("depth format at a colour point", GL_FRAMEBUFFER);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, d24);
    status("depth only, draw buffer colour 0", GL_FRAMEBUFFER);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    status("depth only, draw and read buffers none", GL_FRAMEBUFFER);
    s8 = ct_renderbuffer(GL_STENCIL_INDEX8, FW, FH);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, s8);
    status("separate depth and stencil renderbuffers", GL_FRAMEBUFFER);
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    printf("draw buffer of the depth-only object: 0x%04X\n", v);

    /* An RGBA8 + depth-stencil object, drawn into and read back. */
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    printf("draw buffer of a new object: 0x%04X\n", v);
    color = ct_renderbuffer(GL_RGBA8, FW, FH);
    depth_stencil = ct_renderbuffer(GL_DEPTH24_STENCIL8, FW, FH);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              depth_stencil);
    status("RGBA8 + depth-stencil", GL_FRAMEBUFFER);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    printf("colour attachment type: 0x%04X\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_NAME, &v);
    printf("colour attachment name is the renderbuffer: %d\n", v == (GLint)color);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &v);
    printf("depth-stencil attachment stencil size: %d\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT3,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    printf("empty attachment type: 0x%04X\n", v);
    ct_check("attachment queries");
    glGetIntegerv(GL_RED_BITS, &v);
    printf("red bits: %d\n", v);
    glGetIntegerv(GL_DEPTH_BITS, &v);
    printf("depth bits: %d\n", v);
    glGetIntegerv(GL_STENCIL_BITS, &v);
    printf("stencil bits: %d\n", v);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v);
    printf("framebuffer binding is the object: %d\n", v == (GLint)fbo);
    draw_scene(FW, FH);
    ct_check("drawing into the object");
    glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glReadPixels(FW / 2, FH / 2, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, z);
    ct_print_floats("object depth", z, 4);
    glReadPixels(FW - 8, FH - 2, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    ct_print_bytes("object stencil", st, 8);

    /* An RGB8 object: alpha reads 1; blending with GL_DST_ALPHA sees 1. */
    glGenFramebuffers(1, &fbo_rgb);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_rgb);
    rgb = ct_renderbuffer(GL_RGB8, FW, FH);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rgb);
    status("RGB8", GL_FRAMEBUFFER);
    glViewport(0, 0, FW, FH);
    glClearColor(0.5f, 0.25f, 0.75f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_DST_ALPHA, GL_ZERO);
    glColor4f(0.5f, 1.0f, 0.2f, 0.1f);
    glRectf(-1, -1, 0, 0);
    glDisable(GL_BLEND);
    glGetIntegerv(GL_ALPHA_BITS, &v);
    printf("RGB8 alpha bits: %d\n", v);
    {
        GLubyte p[8];
        glReadPixels(2, 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p);
        glReadPixels(FW - 2, FH - 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, p + 4);
        ct_print_bytes("RGB8 pixels", p, 8);
    }

    /* Back to the window: what was read from the object is drawn there; then a copy
     * from the RGB8 object through the read binding, and from the RGBA8 one. */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetIntegerv(GL_DRAW_BUFFER, &v);
    printf("window draw buffer again: 0x%04X\n", v);
    ct_pixel_projection(0, 0, W, H);
    glRasterPos2i(2, 2);
    glDrawPixels(FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_rgb);
    glRasterPos2i(56, 2);
    glCopyPixels(0, 0, FW, FH, GL_COLOR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glRasterPos2i(108, 2);
    glCopyPixels(8, 8, FW - 8, FH - 8, GL_COLOR);
    glPixelZoom(0.5f, 0.5f);
    glRasterPos2i(2, 60);
    glCopyPixels(0, 0, FW, FH, GL_COLOR);
    glPixelZoom(1, 1);
    ct_check("copies from the objects");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &v);
    printf("read binding: %d\n", v);

    /* Drawing into the object while reading the window. */
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
    ct_pixel_projection(0, 0, FW, FH);
    glRasterPos2i(0, 0);
    glCopyPixels(W - FW, H - FH, FW, FH, GL_COLOR);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    glReadPixels(0, 0, FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ct_pixel_projection(0, 0, W, H);
    glRasterPos2i(60, 70);
    glDrawPixels(FW, FH, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_check("window into object and back");

    /* Errors. */
    glBindFramebuffer(GL_TEXTURE_2D, fbo);
    ct_check("bind bad target");
    glBindRenderbuffer(GL_FRAMEBUFFER, color);
    ct_check("bind renderbuffer bad target");
    glBindRenderbuffer(GL_RENDERBUFFER, color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_COMPRESSED_RGB, 4, 4);
    ct_check("storage compressed format");
    glRenderbufferStorage(GL_RENDERBUFFER, 3, 4, 4);
    ct_check("storage format 3");
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, -1, 4);
    ct_check("storage negative width");
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 16385, 4);
    ct_check("storage too wide");
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 4, 4);
    ct_check("storage without a renderbuffer");
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_WIDTH, &v);
    ct_check("query without a renderbuffer");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color);
    ct_check("attach to framebuffer 0");
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, 777);
    ct_check("attach an unknown name");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + 8, GL_RENDERBUFFER, color);
    ct_check("attach at colour point 8");
    glDrawBuffer(GL_BACK);
    ct_check("draw buffer GL_BACK in an object");
    glDrawBuffer(GL_COLOR_ATTACHMENT2);
    ct_check("draw buffer colour 2");
    status("draw buffer at an empty point", GL_FRAMEBUFFER);
    glDrawBuffer(GL_COLOR_ATTACHMENT0);
    glBindFramebuffer(GL_FRAMEBUFFER, empty);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, 0);
    status("all detached", GL_FRAMEBUFFER);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_check("clear an incomplete object");
    glBegin(GL_TRIANGLES);
    glEnd();
    ct_check("glBegin in an incomplete object");
    glRasterPos2i(0, 0);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_check("glDrawPixels in an incomplete object");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_check("glReadPixels of an incomplete object");
    glBegin(GL_POINTS);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glEnd();
    ct_check("bind inside glBegin/glEnd");
    glGenFramebuffers(-1, misc);
    ct_check("gen negative");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    ct_check("attachment query of framebuffer 0 with an object's name");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_BACK_LEFT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    printf("window back left type: 0x%04X\n", v);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &v);
    printf("window depth size: %d\n", v);
    ct_check("window attachment queries");

    /* Deleting the bound framebuffer unbinds it; a deleted renderbuffer is detached
     * from the bound framebuffer. */
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glDeleteRenderbuffers(1, &depth_stencil);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    printf("depth attachment after deleting its renderbuffer: 0x%04X\n", v);
    printf("is renderbuffer after delete: %d\n", glIsRenderbuffer(depth_stencil));
    glDeleteFramebuffers(1, &fbo);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v);
    printf("binding after deleting the bound framebuffer: %d\n", v);
    printf("is framebuffer after delete: %d\n", glIsFramebuffer(fbo));
    ct_check("deletes");

    glDeleteFramebuffers(1, &fbo_rgb);
    glDeleteFramebuffers(1, &empty);
    glDeleteRenderbuffers(1, &color);
    glDeleteRenderbuffers(1, &rgb);
    glDeleteRenderbuffers(1, &d24);
    glDeleteRenderbuffers(1, &s8);
    glDeleteRenderbuffers(1, &zero);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
