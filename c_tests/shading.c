/* shading: the same primitives smooth (left) and flat (right); vertex colours
 * outside [0,1] clamp per vertex before interpolation; gradients checked by
 * reading back the 8-bit ramp of a smooth quad (values clear of rounding ties). */
#include "common.h"

static void scene(float x0)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(x0 + 10.0f, 130.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(x0 + 150.0f, 140.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(x0 + 70.0f, 230.0f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i < 6; i++) {
        glColor3f(i / 5.0f, 1.0f - i / 5.0f, 0.5f);
        glVertex2f(x0 + 10.0f + i * 28.0f, 70.0f);
        glColor3f(0.5f, i / 5.0f, 1.0f - i / 5.0f);
        glVertex2f(x0 + 10.0f + i * 28.0f, 120.0f);
    }
    glEnd();
    /* Out-of-range colours: clamped per vertex, then interpolated. */
    glBegin(GL_TRIANGLES);
    glColor3f(3.0f, -2.0f, 0.5f);
    glVertex2f(x0 + 10.0f, 10.0f);
    glColor3f(-1.0f, 2.0f, 0.5f);
    glVertex2f(x0 + 150.0f, 10.0f);
    glColor4f(0.5f, 0.5f, 5.0f, -1.0f);
    glVertex2f(x0 + 80.0f, 60.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    unsigned char row[256 * 4];
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    scene(0.0f);
    glShadeModel(GL_FLAT);
    scene(160.0f);
    glShadeModel(GL_SMOOTH);

    /* A ramp 255 pixels long starting 0.75 pixel left of pixel 32's centre:
     * pixel 32 + i gets (i + 0.75) / 255, which is i + 1 in 8 bits with a
     * margin of 1/4 either side. */
    glBegin(GL_QUADS);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(31.75f, 0.0f);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(286.75f, 0.0f);
    glVertex2f(286.75f, 4.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(31.75f, 4.0f);
    glEnd();
    glReadPixels(32, 2, 255, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    for (i = 0; i < 255; i += 16)
        ct_print_bytes("ramp", row + i * 4, (i + 16 <= 255 ? 16 : 255 - i) * 4);

    glShadeModel(GL_LINE);
    ct_check("glShadeModel(GL_LINE)");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
