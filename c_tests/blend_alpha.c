/* blend_alpha: glBlendFunc (every factor pair used by real programs), blend
 * equations and colour, glAlphaFunc with each comparison, glLogicOp, over smooth
 * and flat geometry; state queries and errors. */
#include "common.h"

static void quad(float x, float y, float w, float h, const float *c0, const float *c1)
{
    glBegin(GL_QUADS);
    glColor4fv(c0);
    glVertex2f(x, y);
    glColor4fv(c1);
    glVertex2f(x + w, y);
    glColor4fv(c1);
    glVertex2f(x + w, y + h);
    glColor4fv(c0);
    glVertex2f(x, y + h);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    const float red[4] = {1.0f, 0.1f, 0.1f, 0.2f}, blue[4] = {0.1f, 0.2f, 1.0f, 0.9f};
    const float green[4] = {0.2f, 0.9f, 0.3f, 0.6f}, white[4] = {1.0f, 1.0f, 1.0f, 0.5f};
    const GLenum factors[][2] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA}, {GL_ONE, GL_ONE}, {GL_DST_COLOR, GL_ZERO},
        {GL_ONE_MINUS_DST_COLOR, GL_ONE}, {GL_SRC_ALPHA, GL_ONE}, {GL_ZERO, GL_SRC_COLOR},
        {GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA}, {GL_SRC_ALPHA_SATURATE, GL_ONE},
    };
    const GLenum funcs[] = {GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL, GL_GREATER, GL_NOTEQUAL,
                            GL_GEQUAL, GL_ALWAYS};
    const GLenum ops[] = {GL_XOR, GL_AND, GL_OR, GL_INVERT, GL_COPY_INVERTED, GL_NAND};
    GLint v[4];
    int i;

    glClearColor(0.3f, 0.3f, 0.3f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    /* A background to blend over: a horizontal ramp. */
    quad(0, 0, 320, 240, blue, red);
    glEnable(GL_BLEND);
    for (i = 0; i < 8; i++) {
        glBlendFunc(factors[i][0], factors[i][1]);
        quad(10.0f + 38.0f * i, 10.0f, 30.0f, 60.0f, green, white);
    }
    glBlendFunc(GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR);
    glBlendColor(0.25f, 0.5f, 0.75f, 1.0f);
    quad(10, 80, 60, 30, green, white);
    glBlendFunc(GL_ONE, GL_ONE);
    glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
    quad(80, 80, 60, 30, green, white);
    glBlendEquation(GL_MAX);
    quad(150, 80, 60, 30, green, white);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFunc(GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA);
    quad(220, 80, 60, 30, green, white);
    glDisable(GL_BLEND);

    /* Alpha test against 0.5 on an alpha ramp 0..1. */
    glEnable(GL_ALPHA_TEST);
    for (i = 0; i < 8; i++) {
        const float a0[4] = {1.0f, 1.0f, 0.0f, 0.0f}, a1[4] = {0.0f, 1.0f, 1.0f, 1.0f};
        glAlphaFunc(funcs[i], 0.5f);
        quad(10.0f + 38.0f * i, 120.0f, 30.0f, 40.0f, a0, a1);
    }
    glDisable(GL_ALPHA_TEST);

    /* Logic ops. */
    glEnable(GL_COLOR_LOGIC_OP);
    for (i = 0; i < 6; i++) {
        glLogicOp(ops[i]);
        quad(10.0f + 50.0f * i, 170.0f, 40.0f, 50.0f, green, white);
    }
    glDisable(GL_COLOR_LOGIC_OP);

    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glGetIntegerv(GL_BLEND_SRC, v);
    glGetIntegerv(GL_BLEND_DST, v + 1);
    glGetIntegerv(GL_ALPHA_TEST_FUNC, v + 2);
    glGetIntegerv(GL_LOGIC_OP_MODE, v + 3);
    printf("blend %04X %04X alpha func %04X logic op %04X\n", v[0], v[1], v[2], v[3]);
    glBlendFunc(0x1234, GL_ONE);
    ct_check("glBlendFunc bad factor");
    glAlphaFunc(0x1234, 0.5f);
    ct_check("glAlphaFunc bad func");
    glLogicOp(0x1234);
    ct_check("glLogicOp bad op");
    glBlendEquation(0x1234);
    ct_check("glBlendEquation bad mode");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
