/* tex_combine: GL 1.3's GL_COMBINE environment (ARB_texture_env_combine) with
 * other units as sources (ARB_texture_env_crossbar) and the dot products
 * (ARB_texture_env_dot3, EXT_texture_env_dot3): each function, source, operand
 * and scale in a cell of its own, RGB and alpha apart, two units chained; then
 * the parameters' defaults, set values and errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define CELLS_X 6
#define CELL 40

static GLuint tex[2];
static int cell_index;

static void make_textures(void)
{
    static GLubyte a[8 * 8 * 4], b[8 * 8 * 4];
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *p = a + 4 * (j * 8 + i), *q = b + 4 * (j * 8 + i);
            p[0] = (GLubyte)(20 + i * 30);
            p[1] = (GLubyte)(240 - j * 25);
            p[2] = (GLubyte)((i + j) & 1 ? 200 : 60);
            p[3] = (GLubyte)(40 + (i + j) * 14);
            q[0] = (GLubyte)(128 + (i - j) * 12);
            q[1] = (GLubyte)(90 + j * 20);
            q[2] = (GLubyte)(255 - i * 20);
            q[3] = (GLubyte)((i * j) & 1 ? 230 : 100);
        }
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, a);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, b);
}

/* Unit 0 (and unit 1 when `two`) texturing a quad in the next cell. */
static void cell(int two)
{
    int x = (cell_index % CELLS_X) * CELL, y = (cell_index / CELLS_X) * CELL;
    cell_index++;
    glViewport(x, y, CELL, CELL);
    glActiveTexture(GL_TEXTURE1);
    if (two)
        glEnable(GL_TEXTURE_2D);
    else
        glDisable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.2f, 0.3f, 0.9f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 0);
    glVertex2f(-0.9f, -0.9f);
    glColor4f(0.2f, 0.9f, 0.4f, 0.2f);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 0);
    glVertex2f(0.9f, -0.9f);
    glColor4f(0.3f, 0.4f, 1.0f, 0.6f);
    glMultiTexCoord2f(GL_TEXTURE0, 1, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 1, 1);
    glVertex2f(0.9f, 0.9f);
    glColor4f(0.8f, 0.8f, 0.1f, 1.0f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 1);
    glMultiTexCoord2f(GL_TEXTURE1, 0, 1);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
}

static void env(GLenum pname, GLint value)
{
    glTexEnvi(GL_TEXTURE_ENV, pname, value);
}

/* Unit 0: RGB and alpha both `function` of (a0, a1, a2) with colour operands. */
static void combine(GLenum function, GLenum s0, GLenum s1, GLenum s2)
{
    env(GL_TEXTURE_ENV_MODE, GL_COMBINE);
    env(GL_COMBINE_RGB, (GLint)function);
    env(GL_COMBINE_ALPHA, (GLint)(function == GL_DOT3_RGB || function == GL_DOT3_RGBA ||
                                         function == GL_DOT3_RGB_EXT ||
                                         function == GL_DOT3_RGBA_EXT
                                     ? GL_MODULATE
                                     : function));
    env(GL_SOURCE0_RGB, (GLint)s0);
    env(GL_SOURCE1_RGB, (GLint)s1);
    env(GL_SOURCE2_RGB, (GLint)s2);
    env(GL_SOURCE0_ALPHA, (GLint)s0);
    env(GL_SOURCE1_ALPHA, (GLint)s1);
    env(GL_SOURCE2_ALPHA, (GLint)s2);
}

static void reset_unit(void)
{
    int k;
    env(GL_TEXTURE_ENV_MODE, GL_MODULATE);
    env(GL_COMBINE_RGB, GL_MODULATE);
    env(GL_COMBINE_ALPHA, GL_MODULATE);
    env(GL_SOURCE0_RGB, GL_TEXTURE);
    env(GL_SOURCE1_RGB, GL_PREVIOUS);
    env(GL_SOURCE2_RGB, GL_CONSTANT);
    env(GL_SOURCE0_ALPHA, GL_TEXTURE);
    env(GL_SOURCE1_ALPHA, GL_PREVIOUS);
    env(GL_SOURCE2_ALPHA, GL_CONSTANT);
    for (k = 0; k < 2; k++)
        env(GL_OPERAND0_RGB + k, GL_SRC_COLOR);
    env(GL_OPERAND2_RGB, GL_SRC_ALPHA);
    for (k = 0; k < 3; k++)
        env(GL_OPERAND0_ALPHA + k, GL_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 1.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
}

static void print_env(const char *what)
{
    static const GLenum pnames[] = {GL_TEXTURE_ENV_MODE, GL_COMBINE_RGB, GL_COMBINE_ALPHA,
                                    GL_SOURCE0_RGB,      GL_SOURCE1_RGB, GL_SOURCE2_RGB,
                                    GL_SOURCE0_ALPHA,    GL_SOURCE1_ALPHA, GL_SOURCE2_ALPHA,
                                    GL_OPERAND0_RGB,     GL_OPERAND1_RGB, GL_OPERAND2_RGB,
                                    GL_OPERAND0_ALPHA,   GL_OPERAND1_ALPHA, GL_OPERAND2_ALPHA};
    unsigned k;
    GLfloat scale[2];
    printf("%s:", what);
    for (k = 0; k < sizeof pnames / sizeof pnames[0]; k++) {
        GLint v;
        glGetTexEnviv(GL_TEXTURE_ENV, pnames[k], &v);
        printf(" 0x%X", v);
    }
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_RGB_SCALE, &scale[0]);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_ALPHA_SCALE, &scale[1]);
    printf(" scales %g %g\n", scale[0], scale[1]);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(CELLS_X * CELL, 4 * CELL);
    static const GLfloat constant[4] = {0.3f, 0.7f, 0.55f, 0.4f};

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    make_textures();
    print_env("defaults");

    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, constant);
    glEnable(GL_TEXTURE_2D);

    /* Row 0: the functions on unit 0. */
    combine(GL_REPLACE, GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT);
    cell(0);
    combine(GL_MODULATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    cell(0);
    combine(GL_ADD, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    cell(0);
    combine(GL_ADD_SIGNED, GL_TEXTURE, GL_PREVIOUS, GL_CONSTANT);
    cell(0);
    combine(GL_INTERPOLATE, GL_TEXTURE, GL_CONSTANT, GL_PRIMARY_COLOR);
    cell(0);
    combine(GL_SUBTRACT, GL_TEXTURE, GL_CONSTANT, GL_PREVIOUS);
    cell(0);

    /* Row 1: dot products and scales. */
    combine(GL_DOT3_RGB, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    cell(0);
    combine(GL_DOT3_RGBA, GL_TEXTURE, GL_CONSTANT, GL_CONSTANT);
    cell(0);
    combine(GL_DOT3_RGB_EXT, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 4.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
    cell(0);
    combine(GL_DOT3_RGBA_EXT, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    cell(0);
    combine(GL_DOT3_RGB, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 1.0f);
    cell(0);
    combine(GL_MODULATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 4.0f);
    cell(0);
    reset_unit();

    /* Row 2: operands, and RGB apart from alpha. */
    combine(GL_MODULATE, GL_TEXTURE, GL_PRIMARY_COLOR, GL_CONSTANT);
    env(GL_OPERAND0_RGB, GL_ONE_MINUS_SRC_COLOR);
    env(GL_OPERAND1_RGB, GL_SRC_ALPHA);
    env(GL_OPERAND0_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    cell(0);
    combine(GL_ADD, GL_TEXTURE, GL_CONSTANT, GL_CONSTANT);
    env(GL_COMBINE_ALPHA, GL_SUBTRACT);
    env(GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
    env(GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    cell(0);
    combine(GL_INTERPOLATE, GL_PRIMARY_COLOR, GL_TEXTURE, GL_TEXTURE);
    env(GL_COMBINE_ALPHA, GL_REPLACE);
    env(GL_SOURCE0_ALPHA, GL_CONSTANT);
    env(GL_OPERAND2_RGB, GL_ONE_MINUS_SRC_COLOR);
    cell(0);
    combine(GL_ADD_SIGNED, GL_TEXTURE, GL_TEXTURE, GL_CONSTANT);
    env(GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_ALPHA);
    env(GL_OPERAND1_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 2.0f);
    cell(0);
    /* GL_COMBINE state kept while the mode is another. */
    env(GL_TEXTURE_ENV_MODE, GL_DECAL);
    cell(0);
    reset_unit();

    /* Row 3: two units. Unit 0 MODULATE (legacy), unit 1 combining. */
    glActiveTexture(GL_TEXTURE1);
    combine(GL_INTERPOLATE, GL_PREVIOUS, GL_TEXTURE0, GL_TEXTURE);
    env(GL_OPERAND2_RGB, GL_SRC_ALPHA);
    glActiveTexture(GL_TEXTURE0);
    cell(1);
    /* Unit 0 combining from unit 1's texel (crossbar), unit 1 replacing with the
     * primary colour's inverse. */
    combine(GL_MODULATE, GL_TEXTURE1, GL_PRIMARY_COLOR, GL_CONSTANT);
    glActiveTexture(GL_TEXTURE1);
    combine(GL_ADD, GL_PREVIOUS, GL_PRIMARY_COLOR, GL_CONSTANT);
    env(GL_OPERAND1_RGB, GL_ONE_MINUS_SRC_COLOR);
    glActiveTexture(GL_TEXTURE0);
    cell(1);
    /* A source unit that does not texture reads zero. */
    combine(GL_ADD, GL_TEXTURE2, GL_PRIMARY_COLOR, GL_CONSTANT);
    cell(0);
    combine(GL_SUBTRACT, GL_PRIMARY_COLOR, GL_TEXTURE1, GL_CONSTANT);
    cell(0);
    /* GL_ZERO and GL_ONE as sources (NV_texture_env_combine4's; Mesa takes them). */
    combine(GL_INTERPOLATE, GL_TEXTURE, GL_ONE, GL_PRIMARY_COLOR);
    env(GL_SOURCE1_ALPHA, GL_ZERO);
    cell(0);
    glActiveTexture(GL_TEXTURE1);
    print_env("unit 1");
    glActiveTexture(GL_TEXTURE0);
    print_env("unit 0");

    /* Errors. */
    ct_check("before errors");
    env(GL_COMBINE_RGB, GL_DECAL);
    ct_check("GL_COMBINE_RGB GL_DECAL");
    env(GL_COMBINE_ALPHA, GL_DOT3_RGB);
    ct_check("GL_COMBINE_ALPHA GL_DOT3_RGB");
    env(GL_COMBINE_ALPHA, GL_DOT3_RGBA_EXT);
    ct_check("GL_COMBINE_ALPHA GL_DOT3_RGBA_EXT");
    env(GL_SOURCE0_RGB, GL_TEXTURE0 + 8);
    ct_check("GL_SOURCE0_RGB GL_TEXTURE8");
    env(GL_SOURCE1_ALPHA, GL_ONE);
    ct_check("GL_SOURCE1_ALPHA GL_ONE (Mesa takes it)");
    env(GL_SOURCE1_ALPHA, GL_BLEND);
    ct_check("GL_SOURCE1_ALPHA GL_BLEND");
    env(GL_OPERAND0_ALPHA, GL_SRC_COLOR);
    ct_check("GL_OPERAND0_ALPHA GL_SRC_COLOR");
    env(GL_OPERAND2_RGB, GL_ZERO);
    ct_check("GL_OPERAND2_RGB GL_ZERO");
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 3.0f);
    ct_check("GL_RGB_SCALE 3");
    glTexEnvf(GL_TEXTURE_ENV, GL_ALPHA_SCALE, 0.5f);
    ct_check("GL_ALPHA_SCALE 0.5");
    print_env("after errors");
    ct_finish(&win, out);
    return 0;
}
