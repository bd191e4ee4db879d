/* spheres_textured: the spheres of `spheres`, textured: a 64 x 64 mipmapped
 * RGB texture, trilinear, GL_MODULATE, coordinates from GL_SPHERE_MAP texgen. */
#include "bench.h"

static bench_grid grid;

static void setup(int width, int height)
{
    static GLubyte texels[64 * 64 * 3];
    GLuint texture;
    int level, size, s, t;

    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);

    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    for (level = 0, size = 64; size >= 1; level++, size /= 2) {
        for (t = 0; t < size; t++) {
            for (s = 0; s < size; s++) {
                GLubyte *p = texels + 3 * (t * size + s);
                int check = ((s * 8 / size) ^ (t * 8 / size)) & 1;
                p[0] = (GLubyte)(check ? 250 : 60 + 2 * s);
                p[1] = (GLubyte)(check ? 230 : 90 + 2 * t);
                p[2] = (GLubyte)(check ? 200 : 160);
            }
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE,
                     texels);
    }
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
