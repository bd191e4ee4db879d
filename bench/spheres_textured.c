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
    bench_checker_texture();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);
}

static void draw(void)
{
    bench_grid_draw(&grid);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
