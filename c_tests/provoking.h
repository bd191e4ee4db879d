/* provoking.h: one tile per primitive mode, a different colour at every vertex, so
 * the provoking vertex of each mode shows under GL_FLAT (and, under GL_SMOOTH, how
 * each polygon splits into triangles). Drawn in a 320 x 240 area from the origin of
 * the current modelview; shared by flat_provoking.c and provoking_first.c. */
#ifndef PROVOKING_H
#define PROVOKING_H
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

/* The colour at (x, y) of the area drawn from window pixel (x0, y0), labelled with
 * `what` (when not empty) and the mode. */
static void print_centre(const char *what, int x0, int y0, const char *mode, int x, int y)
{
    unsigned char px[4];
    char label[120];
    glReadPixels(x0 + x, y0 + y, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    if (what[0])
        sprintf(label, "%s: %s at %d,%d", what, mode, x, y);
    else
        sprintf(label, "%s at %d,%d", mode, x, y);
    ct_print_bytes(label, px, 4);
}

/* Points, lines, line strip, line loop and triangles in the top row; triangle strip,
 * fan, quads, quad strip and polygon in the bottom row. */
static void draw_modes(void)
{
    int i;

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
}

/* The colour at the centre of each polygon primitive of draw_modes, the area drawn
 * from window pixel (x0, y0), labelled with `what`. */
static void print_centres(const char *what, int x0, int y0)
{
    print_centre(what, x0, y0, "triangles", 280, 150);
    print_centre(what, x0, y0, "triangles", 280, 188);
    print_centre(what, x0, y0, "triangle_strip", 20, 20);
    print_centre(what, x0, y0, "triangle_strip", 40, 24);
    print_centre(what, x0, y0, "triangle_fan", 106, 66);
    print_centre(what, x0, y0, "triangle_fan", 96, 80);
    print_centre(what, x0, y0, "quads", 160, 25);
    print_centre(what, x0, y0, "quads", 160, 97);
    print_centre(what, x0, y0, "quad_strip", 224, 20);
    print_centre(what, x0, y0, "quad_strip", 224, 64);
    print_centre(what, x0, y0, "polygon", 288, 60);
}

#endif
