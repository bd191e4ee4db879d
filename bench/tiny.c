/* tiny: setup-bound. 250000 lit triangles of 1-3 pixels each, scattered
 * over the window at random depths, in one GL_TRIANGLES batch with one
 * glNormal3f per triangle; pixel-unit glOrtho, depth test on. */
#include "bench.h"

#define TRIANGLES 250000

static int w, h;

static void setup(int width, int height)
{
    static const GLfloat dir0[4] = { -0.3f, 0.5f, 0.8f, 0.0f };
    static const GLfloat pos1[4] = { 0.0f, 0.0f, 200.0f, 1.0f };
    static const GLfloat diffuse1[4] = { 0.5f, 0.4f, 0.3f, 1.0f };
    static const GLfloat diffuse[4] = { 0.3f, 0.7f, 0.9f, 1.0f };
    static const GLfloat specular[4] = { 0.6f, 0.6f, 0.6f, 1.0f };

    w = width;
    h = height;
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)width, 0.0, (double)height, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, dir0);
    glLightfv(GL_LIGHT1, GL_POSITION, pos1);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, diffuse1);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
}

static void draw(void)
{
    unsigned seed = 12345u;
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < TRIANGLES; i++) {
        float x = bench_rand_range(&seed, 0.0f, (float)w - 3.0f);
        float y = bench_rand_range(&seed, 0.0f, (float)h - 3.0f);
        float z = bench_rand_range(&seed, -0.9f, 0.9f);
        float a = bench_rand_range(&seed, 1.0f, 2.5f);
        float b = bench_rand_range(&seed, 1.0f, 2.5f);
        glNormal3f(bench_rand_range(&seed, -0.7f, 0.7f), bench_rand_range(&seed, -0.7f, 0.7f),
                   1.0f);
        glVertex3f(x, y, z);
        glVertex3f(x + a, y + 0.3f * b, z);
        glVertex3f(x + 0.3f * a, y + b, z);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
