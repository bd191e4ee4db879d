/* fill_rule: the tie rule for pixel centres exactly on an edge. Each shape is
 * drawn alone on a cleared window and the count and bounding box of drawn
 * pixels are printed: squares with corners on pixel centres (both diagonals,
 * both windings), edges on centres in every direction, 45-degree edges
 * through centres, and vertices 1/512 and 1/1024 of a pixel off a centre
 * (sub-pixel snapping to 1/256). The last frame of shapes is the image. */
#include "common.h"

static void report(const char *label)
{
    static unsigned char px[64 * 64 * 4];
    int x, y, n = 0, x0 = 99, y0 = 99, x1 = -1, y1 = -1;
    glReadPixels(0, 0, 64, 64, GL_RGBA, GL_UNSIGNED_BYTE, px);
    for (y = 0; y < 64; y++) {
        for (x = 0; x < 64; x++) {
            if (px[(y * 64 + x) * 4 + 1] != 0) {
                n++;
                x0 = x < x0 ? x : x0;
                y0 = y < y0 ? y : y0;
                x1 = x > x1 ? x : x1;
                y1 = y > y1 ? y : y1;
            }
        }
    }
    printf("%-34s %4d pixels, x %d..%d, y %d..%d\n", label, n, x0, x1, y0, y1);
    glClear(GL_COLOR_BUFFER_BIT);
}

static void tri(float ax, float ay, float bx, float by, float cx, float cy)
{
    glBegin(GL_TRIANGLES);
    glVertex2f(ax, ay);
    glVertex2f(bx, by);
    glVertex2f(cx, cy);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    static const float offs[] = { 0.0f, 1.0f / 1024.0f, -1.0f / 1024.0f, 1.0f / 512.0f,
                                  -1.0f / 512.0f, 3.0f / 1024.0f, -3.0f / 1024.0f,
                                  1.0f / 256.0f, -1.0f / 256.0f };
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 64, 64);
    glColor3f(0.0f, 1.0f, 0.0f);

    tri(10.5f, 10.5f, 20.5f, 10.5f, 20.5f, 20.5f);
    report("lower-right half (ccw)");
    tri(10.5f, 10.5f, 20.5f, 20.5f, 10.5f, 20.5f);
    report("upper-left half (ccw)");
    tri(10.5f, 10.5f, 20.5f, 20.5f, 20.5f, 10.5f);
    report("lower-right half (cw)");
    tri(10.5f, 10.5f, 20.5f, 10.5f, 20.5f, 20.5f);
    tri(10.5f, 10.5f, 20.5f, 20.5f, 10.5f, 20.5f);
    report("square, diagonal a-c");
    tri(10.5f, 10.5f, 20.5f, 10.5f, 10.5f, 20.5f);
    tri(20.5f, 10.5f, 20.5f, 20.5f, 10.5f, 20.5f);
    report("square, diagonal b-d");
    glRectf(10.5f, 10.5f, 20.5f, 20.5f);
    report("glRectf on centres");
    glRectf(20.5f, 20.5f, 10.5f, 10.5f);
    report("glRectf on centres, reversed");
    glRectf(10.0f, 10.0f, 20.0f, 20.0f);
    report("glRectf on pixel edges");

    /* One edge on centres in each direction; the rest well inside. */
    tri(10.5f, 10.5f, 30.5f, 10.5f, 20.0f, 30.0f);
    report("bottom edge on centres");
    tri(10.5f, 30.5f, 20.0f, 10.0f, 30.5f, 30.5f);
    report("top edge on centres");
    tri(10.5f, 10.5f, 30.0f, 20.0f, 10.5f, 30.5f);
    report("left edge on centres");
    tri(30.5f, 10.5f, 30.5f, 30.5f, 10.0f, 20.0f);
    report("right edge on centres");
    tri(10.5f, 10.5f, 30.5f, 30.5f, 30.5f, 10.5f);
    report("45 degrees, below-right of diagonal");
    tri(10.5f, 10.5f, 10.5f, 30.5f, 30.5f, 30.5f);
    report("45 degrees, above-left of diagonal");
    tri(10.5f, 30.5f, 30.5f, 10.5f, 30.5f, 30.5f);
    report("-45 degrees, above-right");
    tri(10.5f, 30.5f, 10.5f, 10.5f, 30.5f, 10.5f);
    report("-45 degrees, below-left");
    /* Shallow and steep edges through a row of centres (slope 1/2, 2). */
    tri(10.5f, 10.5f, 50.5f, 30.5f, 50.5f, 10.5f);
    report("slope 1/2, below");
    tri(10.5f, 10.5f, 50.5f, 30.5f, 10.5f, 30.5f);
    report("slope 1/2, above");
    tri(10.5f, 10.5f, 30.5f, 50.5f, 30.5f, 10.5f);
    report("slope 2, right");
    tri(10.5f, 10.5f, 30.5f, 50.5f, 10.5f, 50.5f);
    report("slope 2, left");

    /* Sub-pixel snapping: squares whose left/bottom edge is off a centre. */
    for (i = 0; i < (int)(sizeof offs / sizeof offs[0]); i++) {
        char label[64];
        sprintf(label, "square offset %+.6f", offs[i]);
        glRectf(10.5f + offs[i], 10.5f + offs[i], 20.5f + offs[i], 20.5f + offs[i]);
        report(label);
    }

    /* Final image: the shapes side by side in different colours. */
    for (i = 0; i < 4; i++) {
        float x = 2.5f + i * 15.0f;
        glColor3f(i == 0 ? 1.0f : 0.3f, i == 1 ? 1.0f : 0.3f, i >= 2 ? 1.0f : 0.3f);
        tri(x, 2.5f, x + 12.0f, 2.5f, x + 12.0f, 14.5f);
        glColor3f(1.0f, 1.0f, 1.0f);
        tri(x, 2.5f, x + 12.0f, 14.5f, x, 14.5f);
        glColor3f(0.5f, 0.5f, 0.0f);
        glRectf(x + offs[i], 20.5f, x + 12.0f + offs[i], 32.5f);
    }
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
