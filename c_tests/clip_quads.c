/* clip_quads: smooth- and flat-shaded GL_QUADS, GL_QUAD_STRIP and GL_POLYGON
 * with a distinct colour at each vertex, crossing each plane of the view
 * volume and pairs of them, one to a sub-viewport (clip_quads.h); then
 * quads of one glBegin/glEnd and of many, where one clipped quad decides how
 * Mesa splits the others. */
#include "clip_quads.h"

static void grid_quad(float x, float y, float size)
{
    float corners[4][2] = {{1, 1}, {14, 2}, {15, 15}, {2, 13}};
    float col[3];
    int k;
    for (k = 0; k < 4; k++) {
        cq_color(k, col);
        glColor3fv(col);
        glVertex2f(x + corners[k][0] * size / 16.0f, y + corners[k][1] * size / 16.0f);
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    static const GLenum modes[3] = {GL_QUADS, GL_QUAD_STRIP, GL_POLYGON};
    ct_window win = ct_open(320, 400);
    int c, m, flat, i;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Rows 0-5: each mode smooth then flat; columns: the clip cases. */
    for (m = 0; m < 3; m++) {
        for (flat = 0; flat < 2; flat++) {
            glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
            for (c = 0; c < CQ_CASES; c++) {
                cq_cell(c, 2 * m + flat);
                cq_draw(c, modes[m]);
            }
        }
    }
    glShadeModel(GL_SMOOTH);

    /* Rows 6-7 (y 240-319): twenty 16-pixel quads in one glBegin/glEnd, the
     * last one crossing the right side; then twenty, each in its own
     * glBegin/glEnd, the first one crossing the right side. */
    ct_pixel_projection(0, 240, 320, 80);
    glBegin(GL_QUADS);
    for (i = 0; i < 20; i++)
        grid_quad(i == 19 ? 312.0f : (float)(i % 20) * 16.0f, 0.0f, 16.0f);
    glEnd();
    for (i = 0; i < 20; i++) {
        glBegin(GL_QUADS);
        grid_quad(i == 0 ? 312.0f : (float)(i % 20) * 16.0f, 20.0f, 16.0f);
        glEnd();
    }
    /* And twenty unclipped ones, which Mesa splits the other way. */
    glBegin(GL_QUADS);
    for (i = 0; i < 20; i++)
        grid_quad((float)i * 16.0f, 40.0f, 16.0f);
    glEnd();

    /* Rows 8-9 (y 320-399): 1100 quads in one glBegin/glEnd over 100 places,
     * the last one clipped: Mesa decides per 4096 vertices (1024 quads), so
     * the quads drawn last at places 24-99 are split one way, the rest the
     * other. */
    ct_pixel_projection(0, 320, 320, 80);
    glBegin(GL_QUADS);
    for (i = 0; i < 1100; i++) {
        int place = i % 100;
        float x = (float)(place % 20) * 16.0f, y = (float)(place / 20) * 16.0f;
        grid_quad(i == 1099 ? 312.0f : x, y, 16.0f);
    }
    glEnd();

    ct_finish(&win, out);
    return 0;
}
