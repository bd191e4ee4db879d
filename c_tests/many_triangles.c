/* many_triangles: a 640x480 window (not a multiple of 64 in height) with
 * 6000 random depth-tested smooth triangles of every size from sub-pixel to
 * half the window, under a perspective projection, plus random lines and
 * points; exercises binning and tile boundaries. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(640, 480);
    unsigned seed = 99u;
    int i, k;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6000; i++) {
        float z = ct_rand_range(&seed, -19.0f, -1.5f);
        float size = (i % 10 == 0) ? 0.8f * -z : (i % 3 == 0) ? 0.002f * -z : 0.05f * -z;
        float cx = ct_rand_range(&seed, -1.1f, 1.1f) * -z;
        float cy = ct_rand_range(&seed, -0.85f, 0.85f) * -z;
        for (k = 0; k < 3; k++) {
            glColor3f(ct_randf(&seed), ct_randf(&seed), ct_randf(&seed));
            glVertex3f(cx + ct_rand_range(&seed, -size, size), cy + ct_rand_range(&seed, -size, size),
                       z + ct_rand_range(&seed, -1.0f, 1.0f));
        }
    }
    glEnd();
    glBegin(GL_LINES);
    for (i = 0; i < 300; i++) {
        for (k = 0; k < 2; k++) {
            float z = ct_rand_range(&seed, -10.0f, -1.2f);
            glColor3f(1.0f, ct_randf(&seed), 0.0f);
            glVertex3f(ct_rand_range(&seed, -1.0f, 1.0f) * -z, ct_rand_range(&seed, -0.75f, 0.75f) * -z, z);
        }
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 2000; i++) {
        float z = ct_rand_range(&seed, -10.0f, -1.2f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex3f(ct_rand_range(&seed, -1.0f, 1.0f) * -z, ct_rand_range(&seed, -0.75f, 0.75f) * -z, z);
    }
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
