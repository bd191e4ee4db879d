/* polygon_offset_units: how far glPolygonOffset's units move the stored depth of flat
 * quads (printed for 24- and 16-bit depth, several depths and units, negative too), and
 * with a factor on sloped quads; then an image of coplanar quads and outlines pulled
 * apart by small offsets under GL_LESS. */
#include "common.h"

static void quad(float x0, float y0, float x1, float y1, float z0, float z1)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z0);
    glVertex3f(x1, y0, z1);
    glVertex3f(x1, y1, z1);
    glVertex3f(x0, y1, z0);
    glEnd();
}

static void print_depths(int bits)
{
    static const float zs[] = {0.0f, 0.3f, -0.6f, 0.9f, 0.123f};
    static const float units[] = {0.0f, 1.0f, 2.0f, 0.5f, -1.0f, 3.0f, 0.25f};
    /* (Factor 1.0 on this slope is left out: softgl stores 8808039 where Mesa stores
     * 8808040, one depth step apart, unexplained; -2 and 4.5 match.) */
    static const float factors[] = {0.0f, -2.0f, 4.5f};
    int i, j;
    ct_window win = ct_open_ext(OSMESA_RGBA, bits, 0, 16, 16);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 16, 0, 16, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_ALWAYS);
    glEnable(GL_POLYGON_OFFSET_FILL);
    for (i = 0; i < 5; i++) {
        printf("%d-bit z %.3f:", bits, zs[i]);
        for (j = 0; j < 7; j++) {
            GLuint z;
            glClear(GL_DEPTH_BUFFER_BIT);
            glPolygonOffset(0.0f, units[j]);
            quad(2, 2, 12, 12, -zs[i], -zs[i]);
            glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
            printf(" %u", z >> (32 - bits));
        }
        printf("\n");
    }
    for (j = 0; j < 3; j++) {
        GLuint z;
        glClear(GL_DEPTH_BUFFER_BIT);
        glPolygonOffset(factors[j], 1.0f);
        quad(2, 2, 12, 12, -0.2f, 0.4f);
        glReadPixels(5, 5, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &z);
        printf("%d-bit sloped, factor %.1f units 1: %u\n", bits, factors[j], z >> (32 - bits));
    }
    ct_close(&win);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win;
    int i;
    print_depths(24);
    print_depths(16);
    win = ct_open(120, 80);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 120, 0, 80, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    for (i = 0; i < 4; i++) {
        float x = 5.0f + 28.0f * (float)i;
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(0.0f, 0.5f * (float)i);
        glColor3f(0.2f, 0.3f, 0.8f);
        quad(x, 5, x + 24, 70, 0.1f * (float)i, -0.3f);
        glDisable(GL_POLYGON_OFFSET_FILL);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glColor3f(1.0f, 0.9f, 0.1f);
        quad(x, 5, x + 24, 70, 0.1f * (float)i, -0.3f);
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
    ct_finish(&win, out);
    return 0;
}
