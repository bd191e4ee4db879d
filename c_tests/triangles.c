/* triangles: GL_TRIANGLES with smooth colours: all orientations, thin
 * slivers, edges through pixel centres, axis-aligned right triangles, an
 * incomplete trailing triangle (ignored). Uses an OSMESA_BGRA context made
 * with OSMesaCreateContext (glReadPixels still returns RGBA). */
#include "common.h"

static void tri(float x0, float y0, float x1, float y1, float x2, float y2)
{
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(x0, y0);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(x1, y1);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(x2, y2);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_bind(OSMesaCreateContext(OSMESA_BGRA, NULL), OSMESA_BGRA, 320, 240);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    glBegin(GL_TRIANGLES);
    /* Large triangles, both windings. */
    tri(10.0f, 10.0f, 110.0f, 20.0f, 40.0f, 110.0f);
    tri(120.0f, 110.0f, 210.0f, 10.0f, 220.0f, 100.0f);
    /* Fan of 12 triangles around a centre, alternating winding. */
    for (i = 0; i < 12; i++) {
        double a0 = i * 6.283185307179586 / 12.0;
        double a1 = (i + 1) * 6.283185307179586 / 12.0;
        float cx = 270.0f, cy = 60.0f;
        if (i % 2)
            tri(cx, cy, cx + 45.0f * (float)cos(a0), cy + 45.0f * (float)sin(a0),
                cx + 45.0f * (float)cos(a1), cy + 45.0f * (float)sin(a1));
        else
            tri(cx, cy, cx + 45.0f * (float)cos(a1), cy + 45.0f * (float)sin(a1),
                cx + 45.0f * (float)cos(a0), cy + 45.0f * (float)sin(a0));
    }
    /* Slivers: very thin triangles in several directions. */
    for (i = 0; i < 10; i++) {
        float x = 10.0f + i * 9.0f;
        tri(x, 120.0f, x + 0.6f, 120.0f, x + 6.0f, 230.0f);
        tri(100.0f, 125.0f + i * 10.0f, 200.0f, 125.3f + i * 10.0f,
            100.0f, 125.0f + i * 10.0f + 0.4f * i);
    }
    /* Right triangles with edges exactly on pixel edges and on centres. */
    tri(210.0f, 120.0f, 250.0f, 120.0f, 210.0f, 160.0f);
    tri(250.0f, 160.0f, 210.0f, 160.0f, 250.0f, 120.0f);
    tri(260.5f, 120.5f, 300.5f, 120.5f, 260.5f, 160.5f);
    tri(300.5f, 160.5f, 260.5f, 160.5f, 300.5f, 120.5f);
    /* Triangles partly outside the window. */
    tri(200.0f, 170.0f, 340.0f, 200.0f, 250.0f, 260.0f);
    tri(-30.0f, 235.0f, 20.0f, 180.0f, 60.0f, 250.0f);
    /* Degenerate triangles: a line and a point, must draw nothing. */
    tri(220.0f, 175.0f, 260.0f, 175.0f, 300.0f, 175.0f);
    tri(230.0f, 180.0f, 230.0f, 180.0f, 230.0f, 180.0f);
    /* Two trailing vertices: ignored. */
    glVertex2f(0.0f, 0.0f);
    glVertex2f(320.0f, 0.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
