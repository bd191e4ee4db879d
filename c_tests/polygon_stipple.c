/* polygon_stipple: glPolygonStipple patterns (checker, stripes, a glyph-like mask)
 * on smooth triangles and quads, with LSB-first unpacking, against unstippled lines
 * and points (which the pattern must not touch); glGetPolygonStipple round trip. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLubyte checker[128], stripes[128], back[128];
    int i, same = 1;

    for (i = 0; i < 128; i++) {
        checker[i] = ((i / 4) % 2) ? 0xAA : 0x55;
        stripes[i] = (GLubyte)(i % 4 == 0 ? 0xFF : (i * 37) & 0xF0);
    }
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    glEnable(GL_POLYGON_STIPPLE);
    glPolygonStipple(checker);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(10, 10);
    glColor3f(0, 1, 0); glVertex2f(150, 20);
    glColor3f(0, 0, 1); glVertex2f(60, 120);
    glEnd();
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_TRUE);
    glPolygonStipple(stripes);
    glPixelStorei(GL_UNPACK_LSB_FIRST, GL_FALSE);
    glColor3f(1, 1, 0);
    glRectf(170, 10, 310, 120);
    /* Lines and points ignore the polygon stipple. */
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(10, 150); glVertex2f(310, 170);
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 30; i++)
        glVertex2f(10.5f + i * 10, 200.5f);
    glEnd();
    glPolygonStipple(checker);
    glGetPolygonStipple(back);
    for (i = 0; i < 128; i++)
        same &= back[i] == checker[i];
    printf("glGetPolygonStipple round trip: %d\n", same);
    glDisable(GL_POLYGON_STIPPLE);
    glColor3f(0.3f, 0.3f, 0.8f);
    glRectf(10, 215, 100, 235);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
