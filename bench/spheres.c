/* spheres: vertex-bound. A grid of 8 x 6 lit, smooth-shaded spheres of
 * 32 x 32 (2048 triangles each, 98304 a frame) in immediate mode, lit by a
 * directional light and a spotlight, with specular materials. */
#include "bench.h"

static bench_grid grid;

static void setup(int width, int height)
{
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
}

static void draw(void)
{
    bench_grid_draw(&grid);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
