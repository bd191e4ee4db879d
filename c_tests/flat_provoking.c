/* flat_provoking: GL_FLAT with a different colour at every vertex, one tile
 * per primitive mode, so the provoking vertex of each mode shows (lines: 2nd,
 * triangles 3i, strip/fan i+2, quads 4i, quad strip 2i+2, polygon 1st).
 * Prints the colour at the centre of each flat-shaded polygon primitive. */
#include "provoking.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLint model;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    glShadeModel(GL_FLAT);
    glGetIntegerv(GL_SHADE_MODEL, &model);
    printf("shade model flat: %s\n", model == GL_FLAT ? "yes" : "no");

    draw_modes();
    print_centres("", 0, 0);

    /* Switching back to smooth in the same frame. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    ring(3, 288.0f, 225.0f, 12.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
