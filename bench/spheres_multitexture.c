/* spheres_multitexture: spheres_textured with a second unit (GL 1.3): unit 0 the
 * 64 x 64 mipmapped RGB texture, trilinear, sphere-map texgen, GL_MODULATE; unit 1
 * a 32 x 32 mipmapped luminance stripe texture, bilinear-nearest-mip, object-linear
 * texgen, GL_COMBINE (GL_MODULATE of the previous unit and the texel, scaled by 2). */
#define GL_GLEXT_PROTOTYPES 1
#include "bench.h"

static bench_grid grid;

static void luminance_stripes(void)
{
    static GLubyte texels[32 * 32];
    int level, size, s, t;
    for (level = 0, size = 32; size >= 1; level++, size /= 2) {
        for (t = 0; t < size; t++)
            for (s = 0; s < size; s++)
                texels[t * size + s] = (GLubyte)(((s * 4 / size) & 1) ? 200 : 90 + 3 * t);
        glTexImage2D(GL_TEXTURE_2D, level, GL_LUMINANCE, size, size, 0, GL_LUMINANCE,
                     GL_UNSIGNED_BYTE, texels);
    }
}

static void setup(int width, int height)
{
    static const GLfloat plane_s[4] = {0.5f, 0.0f, 0.25f, 0.0f};
    static const GLfloat plane_t[4] = {0.0f, 0.5f, 0.0f, 0.0f};
    GLuint textures[2];

    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
    glGenTextures(2, textures);

    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, textures[0]);
    bench_sphere_mapped_checker();

    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, textures[1]);
    luminance_stripes();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane_s);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, plane_t);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    glTexEnvf(GL_TEXTURE_ENV, GL_RGB_SCALE, 2.0f);
    glEnable(GL_TEXTURE_2D);
    glActiveTexture(GL_TEXTURE0);
}

static void draw(void)
{
    bench_grid_draw(&grid);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
