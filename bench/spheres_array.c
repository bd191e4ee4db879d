/* spheres_array: the spheres scene from vertex arrays: each sphere's strips laid out
 * once (a unit sphere: the normal is the position), drawn with glDrawArrays per strip
 * from one array used as both glVertexPointer and glNormalPointer. */
#include "bench.h"

static bench_grid grid;
static GLfloat *strips; /* stacks strips of 2 * (slices + 1) xyz */

static void setup(int width, int height)
{
    size_t bytes;
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
    strips = bench_sphere_strips(&grid.sphere, &bytes);
    glVertexPointer(3, GL_FLOAT, 0, strips);
    glNormalPointer(GL_FLOAT, 0, strips);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
}

static void draw(void)
{
    bench_grid_draw_each(&grid, bench_grid_sphere_arrays);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
