/* spheres_textured: the spheres of `spheres`, textured: a 64 x 64 mipmapped
 * RGB texture, trilinear, GL_MODULATE, coordinates from GL_SPHERE_MAP texgen. */
#include "bench.h"

static bench_grid grid;

static void setup(int width, int height)
{
    GLuint texture;

    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);

    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    bench_sphere_mapped_checker();
}

static void draw(void)
{
    bench_grid_draw(&grid);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
