/* depth_func: all 8 glDepthFunc values (one 80x80 tile each) against a depth
 * ramp and against an exactly equal cleared depth; glDepthMask, disabled
 * depth test not writing depth, glDepthRange (sub-range, reversed, clamped).
 * Prints depth readback (GL_UNSIGNED_INT) of constant-depth surfaces only:
 * llvmpipe's depth on a slope varies by 1 ulp with the screen position. */
#include "common.h"

static const GLenum funcs[8] = { GL_NEVER, GL_LESS, GL_EQUAL, GL_LEQUAL,
                                 GL_GREATER, GL_NOTEQUAL, GL_GEQUAL, GL_ALWAYS };
static const char *func_names[8] = { "NEVER", "LESS", "EQUAL", "LEQUAL",
                                     "GREATER", "NOTEQUAL", "GEQUAL", "ALWAYS" };

static void tile(int tx, int ty)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(tx * 80, ty * 80, 80, 80);
    ct_pixel_projection(tx * 80, ty * 80, 80, 80);
}

/* Quad from x0 to x1, y0 to y1; z goes from zl (left) to zr (right) in
 * object space, which with glOrtho(..., -1, 1) is window depth (1 - z) / 2. */
static void quad(float x0, float y0, float x1, float y1, float zl, float zr)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, zl);
    glVertex3f(x1, y0, zr);
    glVertex3f(x1, y1, zr);
    glVertex3f(x0, y1, zl);
    glEnd();
}

static void print_depth(const char *label, int x, int y)
{
    GLuint z;
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
    printf("%s depth at %d,%d: 0x%08x\n", label, x, y, z);
}

static void print_colour(const char *label, int x, int y)
{
    unsigned char px[4];
    char text[80];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sprintf(text, "%s colour at %d,%d", label, x, y);
    ct_print_bytes(text, px, 4);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLfloat range[2];
    GLboolean mask;
    GLint func;
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGetIntegerv(GL_DEPTH_FUNC, &func);
    printf("default depth func LESS: %s\n", func == GL_LESS ? "yes" : "no");
    glEnable(GL_DEPTH_TEST);

    for (i = 0; i < 8; i++) {
        int tx = i % 4, ty = 2 - i / 4;
        tile(tx, ty);
        glClearColor(0.3f, 0.3f, 0.3f, 1.0f);
        glClearDepth(0.5);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        /* Top half: a depth ramp from window depth 0 (left) to 1 (right). */
        glDepthFunc(GL_ALWAYS);
        glColor3f(0.0f, 0.0f, 0.6f);
        quad(0.0f, 40.0f, 80.0f, 80.0f, 1.0f, -1.0f);
        /* Whole tile at window depth 0.5 with the function under test. */
        glDepthFunc(funcs[i]);
        glGetIntegerv(GL_DEPTH_FUNC, &func);
        glColor3f(1.0f, 0.2f, 0.2f);
        quad(0.0f, 0.0f, 80.0f, 80.0f, 0.0f, 0.0f);
        /* Bottom band: a ramp the other way, near on the right. */
        glColor3f(1.0f, 1.0f, 1.0f);
        quad(0.0f, 0.0f, 80.0f, 20.0f, -1.0f, 1.0f);
        printf("%s: query %s\n", func_names[i], func == (GLint)funcs[i] ? "ok" : "wrong");
        print_colour(func_names[i], tx * 80 + 10, ty * 80 + 30);
        print_colour(func_names[i], tx * 80 + 20, ty * 80 + 60);
        print_colour(func_names[i], tx * 80 + 60, ty * 80 + 60);
        print_depth(func_names[i], tx * 80 + 10, ty * 80 + 30);
    }

    /* Bottom row, tile 0: glDepthMask(GL_FALSE) keeps the depth buffer. */
    tile(0, 0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_FALSE);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
    printf("depth writemask after glDepthMask(GL_FALSE): %d\n", mask);
    glColor3f(1.0f, 0.0f, 0.0f);
    quad(5.0f, 5.0f, 75.0f, 75.0f, 0.8f, 0.8f);
    glColor3f(0.0f, 1.0f, 0.0f);
    quad(20.0f, 20.0f, 60.0f, 60.0f, -0.8f, -0.8f);
    print_depth("mask off", 40, 40);
    glDepthMask(GL_TRUE);
    /* Tile 1: depth test disabled does not write depth either. */
    tile(1, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1.0f, 0.0f, 1.0f);
    quad(5.0f, 5.0f, 75.0f, 75.0f, 0.8f, 0.8f);
    print_depth("test off", 120, 40);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.0f, 1.0f, 1.0f);
    quad(20.0f, 20.0f, 60.0f, 60.0f, -0.8f, -0.8f);

    /* Tile 2: glDepthRange(0.25, 0.75): a ramp, and three flat quads at
     * the near plane, the middle and the far plane (depths read back). */
    tile(2, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthRange(0.25, 0.75);
    glGetFloatv(GL_DEPTH_RANGE, range);
    ct_print_floats("depth range", range, 2);
    glColor3f(1.0f, 1.0f, 0.0f);
    quad(0.0f, 40.0f, 80.0f, 80.0f, 1.0f, -1.0f);
    glColor3f(0.0f, 0.8f, 0.0f);
    quad(0.0f, 0.0f, 26.0f, 40.0f, 1.0f, 1.0f);
    quad(26.0f, 0.0f, 53.0f, 40.0f, 0.0f, 0.0f);
    quad(53.0f, 0.0f, 80.0f, 40.0f, -1.0f, -1.0f);
    print_depth("range 0.25..0.75 near", 170, 20);
    print_depth("range 0.25..0.75 middle", 200, 20);
    print_depth("range 0.25..0.75 far", 230, 20);

    /* Tile 3: reversed range: with GL_LESS the far object wins. */
    tile(3, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthRange(1.0, 0.0);
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(5.0f, 5.0f, 75.0f, 75.0f, -0.5f, -0.5f);
    glColor3f(1.0f, 0.5f, 0.0f);
    quad(20.0f, 20.0f, 60.0f, 60.0f, 0.5f, 0.5f);
    print_colour("reversed range", 280, 40);
    print_depth("reversed range", 280, 40);
    glDepthRange(-1.0, 2.0);
    glGetFloatv(GL_DEPTH_RANGE, range);
    ct_print_floats("clamped depth range", range, 2);
    glDepthRange(0.0, 1.0);
    glDisable(GL_SCISSOR_TEST);
    glDepthFunc(GL_NEVER + 8);
    ct_check("glDepthFunc(invalid)");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
