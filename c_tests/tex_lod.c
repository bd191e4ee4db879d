/* tex_lod: GL 1.2's level-of-detail controls (GL_TEXTURE_MIN_LOD, MAX_LOD,
 * BASE_LEVEL, MAX_LEVEL) and GL 1.4's bias (GL_TEXTURE_LOD_BIAS of the texture
 * and of the unit's GL_TEXTURE_FILTER_CONTROL) on floors receding to the
 * horizon, so every level of detail from magnified to far minified shows; each
 * level of the 32x32 chain has its own tint. Eighteen cells of 100x70, each a
 * filter and a setting; then the parameters' values and errors on stdout. */
#include "tex_common.h"

struct cell {
    GLenum min_filter, mag_filter;
    float min_lod, max_lod;
    int base_level, max_level;
    float object_bias, unit_bias;
};

#define CELLS 18

static const struct cell cells[CELLS] = {
    /* Row 0 (top): trilinear. */
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 0, 1000, 0.0f, 0.0f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 1.5f, 1000.0f, 0, 1000, 0.0f, 0.0f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 2.5f, 0, 1000, 0.0f, 0.0f},
    /* Row 1: trilinear, levels limited. */
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, 2.0f, 2.0f, 0, 1000, 0.0f, 0.0f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 2, 1000, 0.0f, 0.0f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, 0.25f, 1000.0f, 1, 3, 0.0f, 0.0f},
    /* Row 2: nearest mipmaps. */
    {GL_NEAREST_MIPMAP_NEAREST, GL_NEAREST, 0.7f, 3.3f, 0, 1000, 0.0f, 0.0f},
    {GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR, -1000.0f, 1000.0f, 1, 4, 0.0f, 0.0f},
    {GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, 3.0f, 1.0f, 0, 1000, 0.0f, 0.0f},
    /* Row 3: no mipmaps (min and mag differ), and a base level past the
     * chain (incomplete: no texturing), and MAX_LEVEL 0. */
    {GL_LINEAR, GL_NEAREST, 1.0f, 1000.0f, 0, 1000, 0.0f, 0.0f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 6, 1000, 0.0f, 0.0f},
    {GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 0, 0, 0.0f, 0.0f},
    /* Row 4: biases, the unit's, the texture's, both. */
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 0, 1000, 0.0f, 1.5f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 0, 1000, -1.0f, 0.25f},
    {GL_LINEAR_MIPMAP_NEAREST, GL_LINEAR, -1000.0f, 1000.0f, 0, 1000, 2.25f, 0.0f},
    /* Row 5: a bias past GL_MAX_TEXTURE_LOD_BIAS; with equal limits; with no
     * mipmaps (min and mag differ); with a maximum and a base level. */
    {GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR, -1000.0f, 1000.0f, 0, 1000, 12.0f, 8.0f},
    {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST, 1.5f, 1.5f, 0, 1000, 1.0f, 0.0f},
    {GL_LINEAR, GL_NEAREST, -1000.0f, 1000.0f, 0, 1000, 0.0f, -0.75f},
};


static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-2.0f, -0.5f, -0.6f);
    glTexCoord2f(3, 0); glVertex3f(2.0f, -0.5f, -0.6f);
    glTexCoord2f(3, 36); glVertex3f(2.0f, -0.5f, -60.0f);
    glTexCoord2f(0, 36); glVertex3f(-2.0f, -0.5f, -60.0f);
    glEnd();
}

static void print_params(const char *what)
{
    GLfloat f[2];
    GLint i[2];
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &f[0]);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, &f[1]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, &i[0]);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, &i[1]);
    printf("%s: min lod %g, max lod %g, base level %d, max level %d, error 0x%x\n", what,
           f[0], f[1], i[0], i[1], glGetError());
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(300, 420);
    GLuint tex[CELLS], probe;
    GLint value;
    int c;

    glClearColor(0.2f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(CELLS, tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.35, 0.35, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    for (c = 0; c < CELLS; c++) {
        const struct cell *k = &cells[c];
        glBindTexture(GL_TEXTURE_2D, tex[c]);
        tex_upload_mipmaps(32);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)k->min_filter);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint)k->mag_filter);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, k->min_lod);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, k->max_lod);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, k->base_level);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, k->max_level);
        glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, k->object_bias);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, k->unit_bias);
        glViewport((c % 3) * 100, 350 - (c / 3) * 70, 100, 70);
        floor_quad();
    }
    ct_check("drawn");

    /* The values as set and as queried, and the errors. */
    glGenTextures(1, &probe);
    glBindTexture(GL_TEXTURE_2D, probe);
    print_params("defaults");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, -2.75f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 7);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 2.6f);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 9);
    print_params("set");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, -1);
    print_params("negative base level");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, -1);
    print_params("negative max level");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_LOD, &value);
    printf("min lod as an integer: %d\n", value);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 5);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_MAX_LOD, 0.5f);
    glPopAttrib();
    print_params("after push, change, pop");

    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, -30.0f);
    glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 20.0f);
    {
        GLfloat bias[3];
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_LOD_BIAS, &bias[0]);
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias[1]);
        glGetFloatv(GL_MAX_TEXTURE_LOD_BIAS, &bias[2]);
        printf("biases: texture %g, unit %g, max %g, error 0x%x\n", bias[0], bias[1],
               bias[2], glGetError());
        glPushAttrib(GL_TEXTURE_BIT);
        glTexEnvf(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, 1.0f);
        glPopAttrib();
        glGetTexEnvfv(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_LOD_BIAS, &bias[1]);
        printf("unit bias after push, change, pop: %g\n", bias[1]);
    }
    glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_LOD_BIAS, 1.0f);
    printf("bias of GL_TEXTURE_ENV: error 0x%x\n", glGetError());
    glTexEnvi(GL_TEXTURE_FILTER_CONTROL, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    printf("mode of GL_TEXTURE_FILTER_CONTROL: error 0x%x\n", glGetError());

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
