/* copypixels_depth_stencil: glCopyPixels(GL_DEPTH) and (GL_STENCIL): plain copies (Mesa
 * blits them, past the depth test and the stencil write mask), overlapping and zoomed
 * copies (drawn as fragments: depth tested, coloured with the current colour; stencil
 * under the write mask), the depth and stencil shown by drawing over them; then
 * GL_DEPTH_STENCIL_EXT copies (plain, and overlapping and zoomed); the errors without
 * depth or stencil buffers are printed. */
#define GL_GLEXT_PROTOTYPES
#include "common.h"

#define W 160
#define H 96

static void depth_ramp(int x, int y)
{
    static GLfloat d[24 * 24];
    int i;
    for (i = 0; i < 24 * 24; i++)
        d[i] = (float)((i % 24) + (i / 24)) / 46.0f;
    glRasterPos2i(x, y);
    glDrawPixels(24, 24, GL_DEPTH_COMPONENT, GL_FLOAT, d);
}

static void stencil_ramp(int x, int y)
{
    static GLubyte s[24 * 24];
    int i;
    for (i = 0; i < 24 * 24; i++)
        s[i] = (GLubyte)(((i % 24) / 3) * 16 + (i / 24) / 6);
    glRasterPos2i(x, y);
    glDrawPixels(24, 24, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
}

/* Shows the depth buffer: quads at depths 0.1 .. 0.9 drawn with GL_GREATER. */
static void show_depth(int x0, int y0, int x1, int y1)
{
    int k;
    glDepthFunc(GL_GREATER);
    glDepthMask(GL_FALSE);
    for (k = 1; k < 10; k++) {
        float z = 1.0f - 2.0f * (float)k / 10.0f;
        glColor3f((float)k / 9.0f, 0.2f, 1.0f - (float)k / 9.0f);
        glBegin(GL_QUADS);
        glVertex3f((float)x0, (float)y0, -z); glVertex3f((float)x1, (float)y0, -z);
        glVertex3f((float)x1, (float)y1, -z); glVertex3f((float)x0, (float)y1, -z);
        glEnd();
    }
    glDepthMask(GL_TRUE);
}

int main(int argc, char **argv)
{
    GLuint z[4];
    GLubyte s[4];
    int k;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.5f, 0.5f, 0.5f);
    depth_ramp(2, 2);
    /* Blit: the depth test (GL_NEVER) does not apply. */
    glDepthFunc(GL_NEVER);
    glColor3f(1, 0, 0);
    glRasterPos2i(30, 2);
    glCopyPixels(2, 2, 24, 24, GL_DEPTH);
    /* Overlapping: drawn as fragments with the depth test GL_LESS and the current colour. */
    glDepthFunc(GL_LESS);
    glColor3f(0, 1, 0);
    depth_ramp(58, 2);
    glDepthFunc(GL_ALWAYS);
    glColor3f(0.2f, 0.4f, 1.0f);
    glRasterPos2i(62, 6);
    glCopyPixels(58, 2, 24, 24, GL_DEPTH);
    /* Zoomed. */
    glPixelZoom(1.5f, 1.0f);
    glColor3f(1, 1, 0);
    glRasterPos2i(90, 2);
    glCopyPixels(2, 2, 24, 24, GL_DEPTH);
    glPixelZoom(1.0f, 1.0f);
    glReadPixels(35, 8, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("blitted depth: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    glReadPixels(92, 8, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("zoomed depth: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    show_depth(0, 30, W, 34);
    show_depth(0, 0, W, 1);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);

    /* Stencil. */
    stencil_ramp(2, 40);
    glStencilMask(0x0F);
    glRasterPos2i(30, 40);
    glCopyPixels(2, 40, 24, 24, GL_STENCIL);
    glRasterPos2i(34, 44);
    glCopyPixels(30, 40, 24, 24, GL_STENCIL);
    glPixelZoom(2.0f, 1.0f);
    glRasterPos2i(60, 40);
    glCopyPixels(2, 40, 24, 24, GL_STENCIL);
    glPixelZoom(1.0f, 1.0f);
    glStencilMask(0xFF);
    glReadPixels(31, 41, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    ct_print_bytes("blitted stencil", s, 4);
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (k = 0; k < 16; k++) {
        glStencilFunc(GL_EQUAL, k * 16 + (k & 3), 0xF3);
        glColor3f((float)(k & 3) / 3.0f, (float)(k >> 2) / 3.0f, 0.6f);
        glRecti(0, 38, W, 90);
    }
    glDisable(GL_STENCIL_TEST);

    /* GL_DEPTH_STENCIL_EXT (EXT_packed_depth_stencil, which Mesa takes in any GL): the
     * stencil then the depth of the rectangle, each as its own copy would. */
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    depth_ramp(100, 40);
    stencil_ramp(100, 40);
    glRasterPos2i(130, 40);
    glCopyPixels(100, 40, 24, 24, GL_DEPTH_STENCIL_EXT);
    /* Overlapping and zoomed: both drawn as fragments. */
    glDepthFunc(GL_LESS);
    glPixelZoom(1.0f, 2.0f);
    glColor3f(1, 0.5f, 0);
    glRasterPos2i(104, 44);
    glCopyPixels(100, 40, 24, 24, GL_DEPTH_STENCIL_EXT);
    glPixelZoom(1.0f, 1.0f);
    ct_check("depth-stencil copies");
    glReadPixels(131, 41, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("depth-stencil copied depth: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    glReadPixels(131, 41, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    ct_print_bytes("depth-stencil copied stencil", s, 4);
    glReadPixels(106, 50, 4, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    ct_print_bytes("depth-stencil zoomed stencil", s, 4);
    /* Near 1.0, where a 24-bit value's trips through f32 move it (one trip for depth
     * with stencil, two for depth alone). */
    glReadPixels(148, 62, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("depth-stencil copied depth near 1: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    glDepthFunc(GL_ALWAYS);
    depth_ramp(100, 40);
    glRasterPos2i(130, 40);
    glCopyPixels(100, 40, 24, 24, GL_DEPTH);
    glReadPixels(148, 62, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("depth copied depth near 1: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    show_depth(96, 38, W, 92);
    glDepthFunc(GL_LESS);
    glDisable(GL_DEPTH_TEST);

    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));

    win = ct_bind(OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL), OSMESA_RGBA, 8, 8);
    glRasterPos2i(0, 0);
    glCopyPixels(0, 0, 2, 2, GL_DEPTH);
    ct_check("depth copy without depth buffer");
    glCopyPixels(0, 0, 2, 2, GL_STENCIL);
    ct_check("stencil copy without stencil buffer");
    glCopyPixels(0, 0, 2, 2, GL_DEPTH_STENCIL_EXT);
    ct_check("depth-stencil copy without either buffer");
    ct_close(&win);
    return 0;
}
