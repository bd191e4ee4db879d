/* spheres_list: the spheres scene with each sphere drawn by glCallList of one display
 * list compiled once (the sphere's strips of glNormal3f/glVertex3f). */
#include "bench.h"

static bench_grid grid;
static GLuint sphere_list;

static void call_sphere(const bench_grid *g, int k)
{
    (void)g;
    (void)k;
    glCallList(sphere_list);
}

static void setup(int width, int height)
{
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
    sphere_list = glGenLists(1);
    glNewList(sphere_list, GL_COMPILE);
    bench_sphere_draw(&grid.sphere, NULL);
    glEndList();
}

static void draw(void)
{
    bench_grid_draw_each(&grid, call_sphere);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
