/* viewport_scissor: a 301x203 window with several viewports in one frame
 * (a 3x2 grid, one partly outside the window, one larger than the window
 * behind everything), glScissor with GL_SCISSOR_TEST for drawing and for
 * glClear (inside, partly outside, empty), and the viewport/scissor queries. */
#include "common.h"

static void ndc_projection(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* A triangle larger than the view volume and a border loop inside it. */
static void contents(float shade)
{
    glBegin(GL_TRIANGLES);
    glColor3f(shade, 0.0f, 0.0f);
    glVertex2f(-1.5f, -1.2f);
    glColor3f(0.0f, shade, 0.0f);
    glVertex2f(1.4f, -1.6f);
    glColor3f(0.0f, 0.0f, shade);
    glVertex2f(0.2f, 1.7f);
    glEnd();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(-0.9f, -0.9f);
    glVertex2f(0.9f, -0.9f);
    glVertex2f(0.9f, 0.9f);
    glVertex2f(-0.9f, 0.9f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(-0.2f, -0.2f);
    glVertex2f(0.2f, -0.2f);
    glVertex2f(0.2f, 0.2f);
    glVertex2f(-0.2f, 0.2f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(301, 203);
    GLint v[4];
    int i;

    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("initial viewport", v, 4);
    glGetIntegerv(GL_SCISSOR_BOX, v);
    ct_print_ints("initial scissor box", v, 4);
    printf("scissor test enabled: %d\n", glIsEnabled(GL_SCISSOR_TEST));

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ndc_projection();

    /* A viewport larger than the window, drawn first (dim). */
    glViewport(-100, -50, 501, 303);
    contents(0.3f);

    /* A 3x2 grid of viewports. */
    for (i = 0; i < 6; i++) {
        glViewport(10 + (i % 3) * 97, 110 - (i / 3) * 100, 87 + i, 83 - i);
        contents(1.0f);
    }
    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("last grid viewport", v, 4);

    /* A viewport hanging off the right and bottom of the window. */
    glViewport(250, -30, 80, 70);
    contents(0.8f);

    /* Scissored clear and scissored drawing. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(20, 20, 40, 30);
    glClearColor(0.0f, 0.3f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 301, 203);
    glScissor(120, 30, 50, 40);
    contents(0.6f);
    /* Partly outside the window: clipped to it. */
    glScissor(280, 180, 100, 100);
    glClearColor(1.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    /* Empty scissor: nothing drawn or cleared. */
    glScissor(150, 150, 0, 10);
    glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    contents(1.0f);
    glGetIntegerv(GL_SCISSOR_BOX, v);
    ct_print_ints("scissor box", v, 4);
    printf("scissor test enabled: %d\n", glIsEnabled(GL_SCISSOR_TEST));
    glScissor(0, 0, -1, 5);
    ct_check("glScissor(negative width)");
    glViewport(0, 0, 5, -1);
    ct_check("glViewport(negative height)");
    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("viewport after error", v, 4);
    glDisable(GL_SCISSOR_TEST);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
