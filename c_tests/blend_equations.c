/* blend_equations: GL 1.4's blending beyond glBlendFunc, as the extensions
 * EXT_blend_color, EXT_blend_minmax, EXT_blend_subtract and
 * EXT_blend_func_separate name it: each equation with several factor pairs,
 * the constant-colour and constant-alpha factors, separate RGB and alpha
 * factors, over a background with varying colour and alpha; then the state
 * queries and errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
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
    const float green[4] = {0.2f, 0.9f, 0.3f, 0.6f}, white[4] = {1.0f, 1.0f, 1.0f, 0.35f};
    const GLenum equations[5] = {GL_FUNC_ADD, GL_FUNC_SUBTRACT, GL_FUNC_REVERSE_SUBTRACT,
                                 GL_MIN, GL_MAX};
    const GLenum factors[6][2] = {
        {GL_ONE, GL_ONE},
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA},
        {GL_CONSTANT_COLOR, GL_ONE_MINUS_CONSTANT_COLOR},
        {GL_CONSTANT_ALPHA, GL_ONE_MINUS_CONSTANT_ALPHA},
        {GL_DST_COLOR, GL_SRC_COLOR},
        {GL_ONE_MINUS_DST_ALPHA, GL_CONSTANT_COLOR},
    };
    const GLenum separate[4][4] = {
        {GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO},
        {GL_ONE, GL_ONE, GL_ZERO, GL_ONE_MINUS_SRC_ALPHA},
        {GL_CONSTANT_COLOR, GL_DST_ALPHA, GL_CONSTANT_ALPHA, GL_ONE},
        {GL_ONE_MINUS_DST_COLOR, GL_ZERO, GL_SRC_ALPHA_SATURATE, GL_DST_ALPHA},
    };
    GLint v[6];
    GLfloat color[4];
    int e, f;

    glClearColor(0.3f, 0.3f, 0.3f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    quad(0, 0, 320, 240, blue, red);
    glEnable(GL_BLEND);
    glBlendColor(0.25f, 0.5f, 0.75f, 0.4f);
    /* Rows 0-4: the equations; columns: the factor pairs. */
    for (e = 0; e < 5; e++) {
        glBlendEquation(equations[e]);
        for (f = 0; f < 6; f++) {
            glBlendFunc(factors[f][0], factors[f][1]);
            quad(5.0f + 52.0f * f, 5.0f + 36.0f * e, 46.0f, 30.0f, green, white);
        }
    }
    /* Row 5: separate RGB and alpha factors, added then reverse-subtracted;
     * a second constant colour. */
    glBlendColor(0.9f, 0.1f, 0.6f, 0.8f);
    for (f = 0; f < 4; f++) {
        glBlendFuncSeparate(separate[f][0], separate[f][1], separate[f][2], separate[f][3]);
        glBlendEquation(GL_FUNC_ADD);
        quad(5.0f + 78.0f * f, 185.0f, 34.0f, 30.0f, green, white);
        glBlendEquation(GL_FUNC_REVERSE_SUBTRACT);
        quad(41.0f + 78.0f * f, 185.0f, 34.0f, 30.0f, white, green);
    }
    glBlendEquation(GL_FUNC_ADD);
    glDisable(GL_BLEND);
    ct_check("drawn");

    /* The state as queried, and the errors. */
    glBlendFuncSeparate(GL_SRC_COLOR, GL_DST_COLOR, GL_ONE_MINUS_SRC_ALPHA, GL_CONSTANT_ALPHA);
    glBlendEquation(GL_MIN);
    glBlendColor(-0.5f, 0.25f, 2.0f, 0.75f);
    glGetIntegerv(GL_BLEND_SRC_RGB, &v[0]);
    glGetIntegerv(GL_BLEND_DST_RGB, &v[1]);
    glGetIntegerv(GL_BLEND_SRC_ALPHA, &v[2]);
    glGetIntegerv(GL_BLEND_DST_ALPHA, &v[3]);
    glGetIntegerv(GL_BLEND_EQUATION, &v[4]);
    glGetIntegerv(GL_BLEND_SRC, &v[5]);
    glGetFloatv(GL_BLEND_COLOR, color);
    printf("factors 0x%x 0x%x 0x%x 0x%x, equation 0x%x, src 0x%x\n", v[0], v[1], v[2], v[3],
           v[4], v[5]);
    printf("colour %g %g %g %g\n", color[0], color[1], color[2], color[3]);
    ct_check("queries");
    glBlendFuncSeparate(GL_ONE, GL_ONE, 0x1234, GL_ONE);
    ct_check("bad alpha factor");
    glBlendEquation(GL_LOGIC_OP);
    ct_check("GL_LOGIC_OP as an equation");
    glBegin(GL_TRIANGLES);
    glBlendColor(1, 1, 1, 1);
    glBlendEquation(GL_MAX);
    glEnd();
    ct_check("inside glBegin/glEnd");
    glGetIntegerv(GL_BLEND_EQUATION, &v[4]);
    printf("equation still 0x%x\n", v[4]);
    ct_finish(&win, out);
    return 0;
}
