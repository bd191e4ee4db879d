/* linestipple_wide: stippled wide lines (widths 2, 3 and 5.5, every major direction) and a
 * stippled line strip under a scissor box and clipped by the viewport edges. */
#include "common.h"

#define W 128
#define H 128

int main(int argc, char **argv)
{
    int i;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);

    glLineWidth(2.0f);
    glLineStipple(1, 0x33CC);
    glBegin(GL_LINES);
    glColor3f(1, 0, 0); glVertex2f(4, 8); glColor3f(1, 1, 0); glVertex2f(120, 20);
    glColor3f(0, 1, 0); glVertex2f(8, 30); glColor3f(0, 1, 1); glVertex2f(30, 120);
    glEnd();
    glLineWidth(3.0f);
    glLineStipple(2, 0x0F3F);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 6; i++) {
        glColor3f(0.2f * i, 0.4f, 1.0f - 0.15f * i);
        glVertex2f(40.0f + 15.3f * i, 40.0f + (i % 2 ? 25.5f : 0.0f));
    }
    glEnd();
    glLineWidth(5.5f);
    glLineStipple(3, 0xE4E4);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 1, 1); glVertex2f(50, 80);
    glColor3f(1, 0, 1); glVertex2f(110, 90);
    glColor3f(0, 1, 0); glVertex2f(90, 122);
    glEnd();

    /* Scissored, and running off the viewport (clipped before stippling). */
    glLineWidth(1.0f);
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, 60, 40, 50);
    glLineStipple(1, 0xF00F);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0.5f, 0); glVertex2f(0.5f, 62.5f);
    glColor3f(0, 0.5f, 1); glVertex2f(60.5f, 100.5f);
    glColor3f(1, 1, 1); glVertex2f(5.5f, 108.5f);
    glEnd();
    glDisable(GL_SCISSOR_TEST);
    glLineStipple(1, 0x0707);
    glBegin(GL_LINES);
    glColor3f(1, 1, 0); glVertex2f(-30.5f, 50.5f); glVertex2f(40.5f, 57.5f);
    glEnd();
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
