/* tex_3d: GL 1.2's 3D textures: an 8x8x8 image whose texels vary along s, t
 * and r, sampled nearest and linear with each wrap mode of r, mipmapped on a
 * floor receding to the horizon, with r from texgen, on lines, points and a
 * pixel rectangle; sub-images and a copy from the framebuffer into a slice;
 * 3D wins over 2D; then queries, the pixel store's image height and skip in
 * glTexImage3D and glGetTexImage, proxies and errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define N 8

static GLubyte texels[N * N * N * 4];

/* Level `level` (size n) of the chain: each slice its own hue, gradients in s
 * and t, a checker so nearest and linear differ. */
static void fill(int n, int level)
{
    int i, j, k;
    for (k = 0; k < n; k++)
        for (j = 0; j < n; j++)
            for (i = 0; i < n; i++) {
                GLubyte *p = texels + 4 * ((k * n + j) * n + i);
                int on = (i + j + k) & 1;
                p[0] = (GLubyte)(30 + i * 220 / n);
                p[1] = (GLubyte)(on ? 40 + j * 200 / n : 20 + level * 40);
                p[2] = (GLubyte)(k * 255 / n);
                p[3] = (GLubyte)(255 - k * 10);
            }
}

static void upload(int mipmaps)
{
    int n = N, level = 0;
    while (n >= 1) {
        fill(n, level);
        glTexImage3D(GL_TEXTURE_3D, level, GL_RGBA, n, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     texels);
        if (!mipmaps)
            break;
        n /= 2;
        level++;
    }
}

/* A quad over the cell with r from r0 (left) to r1 (right). */
static void quad(float r0, float r1, float s1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0, 0, r0); glVertex2f(-0.9f, -0.9f);
    glTexCoord3f(s1, 0, r1); glVertex2f(0.9f, -0.85f);
    glTexCoord3f(s1, s1, r1); glVertex2f(0.8f, 0.9f);
    glTexCoord3f(0, s1, r0); glVertex2f(-0.85f, 0.8f);
    glEnd();
}

static void cell(int c)
{
    glViewport((c % 6) * 50, 250 - (c / 6) * 50, 50, 50);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(300, 300);
    static const GLenum wraps[4] = {GL_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP, GL_CLAMP_TO_BORDER};
    static const GLfloat border[4] = {1.0f, 0.0f, 1.0f, 1.0f};
    static const GLfloat s_plane[4] = {0.6f, 0.1f, 0.0f, 0.5f};
    static const GLfloat t_plane[4] = {0.0f, 0.7f, 0.2f, 0.5f};
    static const GLfloat r_plane[4] = {0.3f, -0.4f, 0.0f, 0.45f};
    static const GLubyte white2d[4] = {255, 255, 255, 255};
    GLuint tex[3];
    GLint v[4];
    int c = 0, w;

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_3D, tex[0]);
    upload(0);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameterfv(GL_TEXTURE_3D, GL_TEXTURE_BORDER_COLOR, border);
    glEnable(GL_TEXTURE_3D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Row 0: nearest, then linear, r across the cell; linear with each wrap of r
     * for r from -0.6 to 1.7. */
    cell(c++);
    quad(0.0f, 1.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    cell(c++);
    quad(0.0f, 1.0f, 1.0f);
    for (w = 0; w < 4; w++) {
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, (GLint)wraps[w]);
        cell(c++);
        quad(-0.6f, 1.7f, 1.0f);
    }
    /* Row 1: the same wraps, nearest; then s and t wrapping too. */
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (w = 0; w < 4; w++) {
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, (GLint)wraps[w]);
        cell(c++);
        quad(-0.6f, 1.7f, 1.0f);
    }
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    cell(c++);
    quad(0.1f, 0.8f, 2.5f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_CLAMP);
    cell(c++);
    quad(0.1f, 0.8f, 2.5f);
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_WRAP_S, GL_REPEAT);

    /* Row 2: mipmapped floors (trilinear, nearest-nearest, linear-nearest),
     * r rising into the distance. */
    glBindTexture(GL_TEXTURE_3D, tex[1]);
    upload(1);
    {
        static const GLenum filters[3] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                          GL_LINEAR_MIPMAP_NEAREST};
        int f;
        for (f = 0; f < 3; f++) {
            glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, (GLint)filters[f]);
            glViewport(f * 100, 150, 100, 50);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glFrustum(-0.5, 0.5, -0.35, 0.35, 0.5, 100.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glBegin(GL_QUADS);
            glTexCoord3f(0, 0, 0); glVertex3f(-2.0f, -0.5f, -0.6f);
            glTexCoord3f(3, 0, 0); glVertex3f(2.0f, -0.5f, -0.6f);
            glTexCoord3f(3, 30, 4); glVertex3f(2.0f, -0.5f, -60.0f);
            glTexCoord3f(0, 30, 4); glVertex3f(-2.0f, -0.5f, -60.0f);
            glEnd();
        }
    }
    c = 18;

    /* Row 3: texgen of s, t, r (object linear) on a rotated quad; lines and
     * points; a pixel rectangle textured at the raster position's r; 3D over
     * 2D, then 2D alone. */
    glBindTexture(GL_TEXTURE_3D, tex[0]);
    cell(c++);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, s_plane);
    glTexGenfv(GL_T, GL_OBJECT_PLANE, t_plane);
    glTexGenfv(GL_R, GL_OBJECT_PLANE, r_plane);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glRotatef(25.0f, 0.0f, 0.0f, 1.0f);
    quad(0.0f, 0.0f, 1.0f);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    cell(c++);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glTexCoord3f(0.1f, 0.2f, 0.0f); glVertex2f(-0.9f, -0.7f);
    glTexCoord3f(0.9f, 0.6f, 1.0f); glVertex2f(0.9f, 0.3f);
    glTexCoord3f(0.3f, 0.9f, 0.9f); glVertex2f(-0.8f, 0.8f);
    glTexCoord3f(0.7f, 0.1f, 0.2f); glVertex2f(0.7f, -0.9f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    glTexCoord3f(0.2f, 0.3f, 0.1f); glVertex2f(-0.5f, 0.5f);
    glTexCoord3f(0.6f, 0.6f, 0.55f); glVertex2f(0.5f, 0.5f);
    glTexCoord3f(0.8f, 0.2f, 0.95f); glVertex2f(0.0f, -0.4f);
    glEnd();
    glPointSize(1.0f);
    cell(c++);
    glTexCoord3f(0.4f, 0.6f, 0.7f);
    glRasterPos2f(-0.8f, -0.8f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white2d);
    glPixelZoom(30.0f, 30.0f);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white2d);
    glPixelZoom(1.0f, 1.0f);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white2d);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    cell(c++);
    quad(0.3f, 0.6f, 1.0f);
    glDisable(GL_TEXTURE_3D);
    cell(c++);
    quad(0.3f, 0.6f, 1.0f);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_3D);

    /* Row 4: a sub-image (slices 2-3, a corner), then a copy of the framebuffer
     * into slice 5, drawn at r of those slices. */
    c = 24;
    {
        GLubyte box[4 * 4 * 2 * 4];
        int i;
        for (i = 0; i < 4 * 4 * 2; i++) {
            box[4 * i] = 255;
            box[4 * i + 1] = (GLubyte)(i * 8);
            box[4 * i + 2] = 0;
            box[4 * i + 3] = 255;
        }
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexSubImage3D(GL_TEXTURE_3D, 0, 2, 3, 2, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, box);
        cell(c++);
        quad(2.5f / N, 3.5f / N, 1.0f);
        glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 5, 60, 255, 6, 6);
        cell(c++);
        quad(5.5f / N, 5.5f / N, 1.0f);
    }
    ct_check("drawn");

    /* Queries. */
    glGetIntegerv(GL_TEXTURE_BINDING_3D, &v[0]);
    glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &v[1]);
    printf("binding %s, max size %d\n", v[0] == (GLint)tex[0] ? "tex[0]" : "other", v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &v[0]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_HEIGHT, &v[1]);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &v[2]);
    glGetTexParameteriv(GL_TEXTURE_3D, GL_TEXTURE_WRAP_R, &v[3]);
    printf("level 0: %dx%dx%d, wrap r 0x%x\n", v[0], v[1], v[2], v[3]);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH, &v[0]);
    printf("a 2D image's depth: %d\n", v[0]);
    ct_check("queries");

    /* Image height and skip: 2x2x2 from a buffer of 3-row slices, one skipped. */
    {
        GLubyte in[4 * 2 * 3 * 3], back[4 * 2 * 3 * 3 + 8];
        unsigned i;
        for (i = 0; i < sizeof in; i++)
            in[i] = (GLubyte)(i * 3 + 1);
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 3);
        glPixelStorei(GL_UNPACK_SKIP_IMAGES, 1);
        glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, in);
        glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
        glPixelStorei(GL_UNPACK_SKIP_IMAGES, 0);
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("packed:");
        for (i = 0; i < 32; i++)
            printf(" %d", back[i]);
        printf("\n");
        memset(back, 0, sizeof back);
        glPixelStorei(GL_PACK_IMAGE_HEIGHT, 3);
        glPixelStorei(GL_PACK_SKIP_IMAGES, 1);
        glGetTexImage(GL_TEXTURE_3D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
        glPixelStorei(GL_PACK_SKIP_IMAGES, 0);
        printf("with image height 3, one skipped:");
        for (i = 0; i < sizeof back; i++)
            printf(" %d", back[i]);
        printf("\n");
        ct_check("image height and skip");
    }

    /* Proxies and errors. */
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 64, 32, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &v[0]);
    glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 4096, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &v[1]);
    printf("proxy depth %d, too wide: width %d\n", v[0], v[1]);
    ct_check("proxies");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4, 4, -1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_check("negative depth");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 4096, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_check("past the maximum size");
    glTexImage3D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_check("glTexImage3D of GL_TEXTURE_2D");
    glTexSubImage3D(GL_TEXTURE_3D, 0, 1, 1, 1, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    ct_check("sub-image outside");
    glCopyTexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, 2, 0, 0, 1, 1);
    ct_check("copy into a slice past the depth");
    glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_RGBA, 0, 0, 4, 4, 0);
    ct_check("glCopyTexImage2D of GL_TEXTURE_3D");
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    ct_check("binding a 3D texture to GL_TEXTURE_2D");
    glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA, 2, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, (void *)0);
    glGetTexLevelParameteriv(GL_TEXTURE_3D, 0, GL_TEXTURE_DEPTH, &v[0]);
    printf("NULL image: depth %d\n", v[0]);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
