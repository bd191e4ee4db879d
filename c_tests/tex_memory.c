/* tex_memory: the memory a texture may take (llvmpipe's 2 GiB, mipmaps counted).
 * Proxy images of every target and of formats of 1 to 8 bytes a texel, near the
 * limit: which keep their size and which are emptied. Then real images too large
 * for it (glTexImage2D / 3D, a cube map face, glCopyTexImage2D): GL_OUT_OF_MEMORY
 * and the texture as it was, which the quad drawn last shows. Nothing here
 * allocates a large image: every real image asked for is refused. */
#include "tex_common.h"

static void proxy(const char *label, GLenum target, GLenum internal, int w, int h, int d)
{
    GLint size[3];
    GLenum query = target;
    if (target == GL_PROXY_TEXTURE_3D)
        glTexImage3D(target, 0, (GLint)internal, w, h, d, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    else if (target == GL_PROXY_TEXTURE_1D)
        glTexImage1D(target, 0, (GLint)internal, w, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    else if (internal == GL_DEPTH_COMPONENT16 || internal == GL_DEPTH_COMPONENT24)
        glTexImage2D(target, 0, (GLint)internal, w, h, 0, GL_DEPTH_COMPONENT, GL_FLOAT,
                     NULL);
    else
        glTexImage2D(target, 0, (GLint)internal, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(query, 0, GL_TEXTURE_WIDTH, &size[0]);
    glGetTexLevelParameteriv(query, 0, GL_TEXTURE_HEIGHT, &size[1]);
    glGetTexLevelParameteriv(query, 0, GL_TEXTURE_DEPTH, &size[2]);
    ct_print_ints(label, size, 3);
    ct_errors("  errors");
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    unsigned char px[8 * 8 * 4];
    GLuint tex;
    GLint level_size;

    proxy("2d rgba8 16384", GL_PROXY_TEXTURE_2D, GL_RGBA8, 16384, 16384, 1);
    proxy("2d rgba16 16384", GL_PROXY_TEXTURE_2D, GL_RGBA16, 16384, 16384, 1);
    proxy("2d rgba16 16384x12288", GL_PROXY_TEXTURE_2D, GL_RGBA16, 16384, 12288, 1);
    proxy("2d rgba16 16384x12284", GL_PROXY_TEXTURE_2D, GL_RGBA16, 16384, 12284, 1);
    proxy("2d rgba16 16384x12000", GL_PROXY_TEXTURE_2D, GL_RGBA16, 16384, 12000, 1);
    proxy("2d rgb8 16384", GL_PROXY_TEXTURE_2D, GL_RGB8, 16384, 16384, 1);
    proxy("2d rgb16 16384x8192", GL_PROXY_TEXTURE_2D, GL_RGB16, 16384, 8192, 1);
    proxy("2d rgb16 16384x16384", GL_PROXY_TEXTURE_2D, GL_RGB16, 16384, 16384, 1);
    proxy("2d depth24 16384", GL_PROXY_TEXTURE_2D, GL_DEPTH_COMPONENT24, 16384, 16384, 1);
    proxy("2d la16 16384", GL_PROXY_TEXTURE_2D, GL_LUMINANCE16_ALPHA16, 16384, 16384, 1);
    proxy("rect rgba16 16384", GL_PROXY_TEXTURE_RECTANGLE_ARB, GL_RGBA16, 16384, 16384, 1);
    proxy("rect rgba16 16383", GL_PROXY_TEXTURE_RECTANGLE_ARB, GL_RGBA16, 16383, 16384, 1);
    proxy("cube rgba8 8192", GL_PROXY_TEXTURE_CUBE_MAP, GL_RGBA8, 8192, 8192, 1);
    proxy("cube rgba8 8000", GL_PROXY_TEXTURE_CUBE_MAP, GL_RGBA8, 8000, 8000, 1);
    proxy("cube rgb5 8192", GL_PROXY_TEXTURE_CUBE_MAP, GL_RGB5, 8192, 8192, 1);
    proxy("cube depth16 8192", GL_PROXY_TEXTURE_CUBE_MAP, GL_DEPTH_COMPONENT16, 8192, 8192, 1);
    proxy("3d i8 1024", GL_PROXY_TEXTURE_3D, GL_INTENSITY8, 1024, 1024, 1024);
    proxy("3d i8 1024x1024x2048", GL_PROXY_TEXTURE_3D, GL_INTENSITY8, 1024, 1024, 2048);
    proxy("3d la8 1024", GL_PROXY_TEXTURE_3D, GL_LUMINANCE8_ALPHA8, 1024, 1024, 1024);
    proxy("3d rgba4 512x1024x1024", GL_PROXY_TEXTURE_3D, GL_RGBA4, 512, 1024, 1024);
    proxy("3d rgba8 2048", GL_PROXY_TEXTURE_3D, GL_RGBA8, 2048, 2048, 2048);
    proxy("3d rgba8 1x2048x2048", GL_PROXY_TEXTURE_3D, GL_RGBA8, 1, 2048, 2048);
    proxy("3d r3g3b2 2048x1024x1024", GL_PROXY_TEXTURE_3D, GL_R3_G3_B2, 2048, 1024, 1024);
    proxy("1d rgba16 16384", GL_PROXY_TEXTURE_1D, GL_RGBA16, 16384, 1, 1);

    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    tex_checker(px, 8, 8, 2);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_errors("small image");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 NULL);
    ct_errors("2d rgba16 16384");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16, 0, 0, 16384, 16384, 0);
    ct_errors("copy rgba16 16384");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &level_size);
    ct_print_ints("width after", &level_size, 1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex + 1);
    glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Y, 0, GL_RGBA8, 8192, 8192, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, NULL);
    ct_errors("cube rgba8 8192");
    glBindTexture(GL_TEXTURE_3D, tex + 2);
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 2048, 2048, 2048, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 NULL);
    ct_errors("3d rgba8 2048");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA8, 4096, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_errors("3d rgba8 4096 wide");

    ct_pixel_ortho(64, 64);
    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0);
    glVertex2f(8, 8);
    glTexCoord2f(1, 0);
    glVertex2f(56, 8);
    glTexCoord2f(1, 1);
    glVertex2f(56, 56);
    glTexCoord2f(0, 1);
    glVertex2f(8, 56);
    glEnd();
    ct_errors("draw");
    ct_finish(&win, out);
    return 0;
}
