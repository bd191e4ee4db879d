/* flat_provoking: GL_FLAT with a different colour at every vertex, one tile
 * per primitive mode, so the provoking vertex of each mode shows (lines: 2nd,
 * triangles 3i, strip/fan i+2, quads 4i, quad strip 2i+2, polygon 1st).
 * Prints the colour at the centre of each flat-shaded polygon primitive. */
#include "common.h"

static const float palette[12][3] = {
    { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 1, 1, 0 }, { 0, 1, 1 }, { 1, 0, 1 },
    { 1, 0.5f, 0 }, { 0.5f, 0, 1 }, { 0, 0.5f, 0 }, { 1, 1, 1 }, { 0.5f, 0.5f, 0.5f },
    { 0.5f, 0.25f, 0 },
};

/* A loop of n vertices around (cx, cy) inside a 64 x 120 tile. */
static void ring(int n, float cx, float cy, float r)
{
    int i;
    for (i = 0; i < n; i++) {
        double a = 0.2 + i * 6.283185307179586 / n;
        glColor3fv(palette[i % 12]);
        glVertex2f(cx + r * (float)cos(a), cy + r * (float)sin(a));
    }
}

/* A zig-zag of n vertices (two columns) for strips. */
static void zigzag(int n, float x0, float y0)
{
    int i;
    for (i = 0; i < n; i++) {
        glColor3fv(palette[i % 12]);
        glVertex2f(x0 + ((i % 2) ? 44.0f : 0.0f), y0 + (i / 2) * 22.0f + ((i % 2) ? 4.0f : 0.0f));
    }
}

static void print_centre(const char *mode, int x, int y)
{
    unsigned char px[4];
    char label[80];
    glReadPixels(x, y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sprintf(label, "%s at %d,%d", mode, x, y);
    ct_print_bytes(label, px, 4);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLint model;
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    glShadeModel(GL_FLAT);
    glGetIntegerv(GL_SHADE_MODEL, &model);
    printf("shade model flat: %s\n", model == GL_FLAT ? "yes" : "no");

    /* Row 1 (top): points, lines, line strip, line loop, triangles. */
    glBegin(GL_POINTS);
    for (i = 0; i < 24; i++) {
        glColor3fv(palette[i % 12]);
        glVertex2f(8.5f + (i % 6) * 9.0f, 140.5f + (i / 6) * 20.0f);
    }
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        glColor3fv(palette[i % 12]);
        glVertex2f(64.0f + 5.0f + (i % 2) * 50.0f, 130.0f + i * 8.0f + (i % 2) * 5.0f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    ring(7, 160.0f, 180.0f, 28.0f);
    glEnd();
    glBegin(GL_LINE_LOOP);
    ring(7, 224.0f, 180.0f, 28.0f);
    glEnd();
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 9; i++) {
        glColor3fv(palette[i]);
        glVertex2f(260.0f + (i % 3 == 1 ? 50.0f : 4.0f) + (i % 3 == 2 ? 20.0f : 0.0f),
                   126.0f + (i / 3) * 38.0f + (i % 3 == 2 ? 34.0f : 0.0f));
    }
    glEnd();

    /* Row 2 (bottom): strip, fan, quads, quad strip, polygon. */
    glBegin(GL_TRIANGLE_STRIP);
    zigzag(10, 10.0f, 8.0f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3fv(palette[11]);
    glVertex2f(96.0f, 60.0f);
    ring(7, 96.0f, 60.0f, 30.0f);
    glEnd();
    glBegin(GL_QUADS);
    for (i = 0; i < 12; i++) {
        int q = i / 4, k = i % 4;
        glColor3fv(palette[i]);
        glVertex2f(134.0f + (k == 1 || k == 2 ? 50.0f : 0.0f),
                   10.0f + q * 36.0f + (k >= 2 ? 30.0f : 0.0f));
    }
    glEnd();
    glBegin(GL_QUAD_STRIP);
    zigzag(10, 202.0f, 8.0f);
    glEnd();
    glBegin(GL_POLYGON);
    ring(7, 288.0f, 60.0f, 28.0f);
    glEnd();

    print_centre("triangles", 280, 150);
    print_centre("triangles", 280, 188);
    print_centre("triangle_strip", 20, 20);
    print_centre("triangle_strip", 40, 24);
    print_centre("triangle_fan", 106, 66);
    print_centre("triangle_fan", 96, 80);
    print_centre("quads", 160, 25);
    print_centre("quads", 160, 97);
    print_centre("quad_strip", 224, 20);
    print_centre("quad_strip", 224, 64);
    print_centre("polygon", 288, 60);

    /* Switching back to smooth in the same frame. */
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    ring(3, 288.0f, 225.0f, 12.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
