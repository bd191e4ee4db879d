/* fill: fill-bound. 16 overlapping full-screen quads with smooth vertex
 * colours, each at its own depth and drawn back to front, so with the depth
 * test (GL_LESS) every fragment of every quad passes and is written. */
#include "bench.h"

#define LAYERS 16

static void setup(int width, int height)
{
    glViewport(0, 0, width, height);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void draw(void)
{
    int k;
    glBegin(GL_QUADS);
    for (k = 0; k < LAYERS; k++) {
        float z = 0.9f - 1.8f * (float)k / (float)(LAYERS - 1);
        float t = (float)k / (float)(LAYERS - 1);
        glColor3f(t, 0.2f, 1.0f - t);
        glVertex3f(-1.0f, -1.0f, z);
        glColor3f(1.0f - t, t, 0.3f);
        glVertex3f(1.0f, -1.0f, z);
        glColor3f(0.5f, 1.0f - t, t);
        glVertex3f(1.0f, 1.0f, z);
        glColor3f(t, t, t);
        glVertex3f(-1.0f, 1.0f, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
