/* flat_colormat: the spheres scene with glShadeModel(GL_FLAT) and
 * GL_COLOR_MATERIAL (ambient and diffuse follow glColor, one per strip). */
#include "bench.h"

static bench_grid grid;

static void setup(int width, int height)
{
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_FLAT);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    grid = bench_grid_make(8, 6, 32, 32, 1);
}

static void draw(void)
{
    bench_grid_draw(&grid);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
