/* clear: glClearColor / glClearDepth / glClearStencil, colour, depth and
 * stencil write masks, scissored clears, clear-colour rounding and clamping. */
#include "common.h"

static void print_pixel(const char *label, int x, int y)
{
    unsigned char px[4];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_print_bytes(label, px, 4);
}

static void print_depth_stencil(const char *label)
{
    GLuint z;
    GLubyte s;
    glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    glReadPixels(5, 5, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &s);
    printf("%s: depth 0x%08x stencil 0x%02x\n", label, z, s);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    static const float sweep[] = { 0.0f, 0.001f, 0.00196f, 0.00197f, 0.1f, 0.2f,
                                   0.25f, 0.498f, 0.5f, 0.502f, 0.75f, 0.999f, 1.0f };
    float f[4];
    int i, tx, ty;

    /* Rounding of the clear colour to 8 bits. */
    for (i = 0; i < (int)(sizeof sweep / sizeof sweep[0]); i++) {
        unsigned char px[4];
        char label[64];
        glClearColor(sweep[i], 1.0f - sweep[i], sweep[i], 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
        sprintf(label, "clear %.5f", sweep[i]);
        ct_print_bytes(label, px, 4);
    }

    /* Out-of-range clear colours clamp (also in the query). */
    glClearColor(1.5f, -0.5f, 2.0f, -1.0f);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, f);
    ct_print_floats("clamped clear value", f, 4);
    glClear(GL_COLOR_BUFFER_BIT);
    print_pixel("clamped clear", 10, 10);

    /* Colour mask applies to glClear. */
    glClearColor(0.2f, 0.4f, 0.6f, 0.8f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    print_pixel("base", 100, 100);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    print_pixel("mask r_b_", 100, 100);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    print_pixel("mask none", 100, 100);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    ct_check("after masked clears");

    /* Depth: clear value, depth mask. */
    glClearDepth(0.5);
    glClearStencil(0x1A5);
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    print_depth_stencil("depth 0.5 stencil 0x1a5");
    glDepthMask(GL_FALSE);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    print_depth_stencil("depth mask off");
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    print_depth_stencil("depth 1.0");
    glClearDepth(0.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    print_depth_stencil("depth 0.0");
    glClearDepth(-3.0);
    glGetFloatv(GL_DEPTH_CLEAR_VALUE, f);
    ct_print_floats("clamped depth clear value", f, 1);

    /* Stencil write mask. */
    glStencilMask(0x0F);
    glClearStencil(0);
    glClear(GL_STENCIL_BUFFER_BIT);
    print_depth_stencil("stencil mask 0x0f");
    glStencilMask(0xFF);
    ct_check("after depth/stencil clears");

    /* The image: a grid of scissored clears under different colour masks. */
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);
    for (ty = 0; ty < 4; ty++) {
        for (tx = 0; tx < 6; tx++) {
            int m = ty * 6 + tx;
            glScissor(8 + tx * 52, 8 + ty * 57, 44, 49);
            glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
            glClearColor(tx / 5.0f, ty / 3.0f, 0.5f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            glScissor(16 + tx * 52, 16 + ty * 57, 28, 33);
            glColorMask((m & 1) != 0, (m & 2) != 0, (m & 4) != 0, (m & 8) != 0);
            glClearColor(1.0f, 1.0f, 0.0f, 0.0f);
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
    print_pixel("tile 0 inner", 20, 20);
    print_pixel("tile 23 inner", 20 + 5 * 52, 20 + 3 * 57);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
