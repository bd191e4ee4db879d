/* tiny_huge: sub-pixel triangles (some cover a pixel centre, most none), a
 * grid of 0.3-pixel triangles, triangles with coordinates of 1e6 and 1e30
 * (object space and via glScale), long thin slivers across the window. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    unsigned seed = 4242u;
    int i, j;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    /* Random sub-pixel triangles (each side < 1 pixel). */
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 4000; i++) {
        float x = ct_rand_range(&seed, 2.0f, 150.0f);
        float y = ct_rand_range(&seed, 2.0f, 110.0f);
        glColor3f(ct_randf(&seed), ct_randf(&seed), 1.0f);
        glVertex2f(x, y);
        glVertex2f(x + ct_randf(&seed) * 0.9f, y + ct_randf(&seed) * 0.3f);
        glVertex2f(x + ct_randf(&seed) * 0.3f, y + ct_randf(&seed) * 0.9f);
    }
    glEnd();

    /* A 0.3-pixel triangle around every pixel centre of a 20x20 block,
     * shifted by j/20 so that some contain the centre and some do not. */
    glBegin(GL_TRIANGLES);
    for (j = 0; j < 20; j++) {
        for (i = 0; i < 20; i++) {
            float cx = 170.5f + i * 2.0f - 0.15f + j * 0.015f;
            float cy = 10.5f + j * 2.0f - 0.15f + i * 0.015f;
            glColor3f(1.0f, 1.0f, 0.0f);
            glVertex2f(cx, cy);
            glVertex2f(cx + 0.3f, cy);
            glVertex2f(cx, cy + 0.3f);
        }
    }
    glEnd();

    /* Huge triangles: coordinates around 1e6 in object space, clipped down
     * to a wedge. */
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 0.6f, 0.0f);
    glVertex2f(100.0f, 130.0f);
    glColor3f(0.0f, 0.0f, 0.8f);
    glVertex2f(1.0e6f, 130.5f);
    glColor3f(0.8f, 0.0f, 0.0f);
    glVertex2f(1.0e6f, 1.0e6f);
    glEnd();

    /* 1e30: object coordinates, and a small triangle scaled up by 1e30. */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.5f, 0.0f);
    glVertex2f(10.0f, 230.0f);
    glVertex2f(-1.0e30f, 230.0f);
    glVertex2f(10.0f, -1.0e30f);
    glEnd();
    glPushMatrix();
    glTranslatef(200.0f, 200.0f, 0.0f);
    glScalef(1.0e30f, 1.0e30f, 1.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(0.5f, 0.0f, 1.0f);
    glVertex2f(0.0f, 0.0f);
    glVertex2f(1.0f, 0.1f);
    glVertex2f(1.0f, 0.3f);
    glEnd();
    glPopMatrix();

    /* Long slivers spanning the window, 0.2 to 1.2 pixels thick. */
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        float y = 150.0f + i * 7.0f;
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f(-50.0f, y);
        glVertex2f(400.0f, y + 3.0f);
        glVertex2f(-50.0f, y + 0.2f * (i + 1));
    }
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
