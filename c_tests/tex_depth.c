/* tex_depth: GL 1.4's depth textures (ARB_depth_texture) without comparison:
 * depth images from float, unsigned short, unsigned int and unsigned byte data
 * in each depth internal format, sampled as GL_LUMINANCE, GL_INTENSITY,
 * GL_ALPHA (and GL_RED, which Mesa takes) under REPLACE, MODULATE and
 * GL_COMBINE, nearest and linear, a 1D depth texture, depth scale and bias,
 * a sub-image, copies from the depth buffer, the border colour, mipmaps and a
 * depth cube map; then glGetTexImage of depth images, the level queries
 * (GL_TEXTURE_DEPTH_SIZE) and the errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define N 8

static GLfloat zf[N * N];
static GLushort zs[N * N];
static GLuint zi[N * N];
static GLubyte zb[N * N];
static GLshort zss[N * N];
static GLint zii[N * N];
static GLbyte zbb[N * N];

/* A depth image with a ramp in s, a ramp in t and a few extremes. */
static void fill(void)
{
    int i, j;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            float d = (float)(i * N + j * 3) / (float)(N * N + 3 * N);
            if (i == 0 && j == 0)
                d = 0.0f;
            if (i == N - 1 && j == N - 1)
                d = 1.0f;
            zf[j * N + i] = d;
            zs[j * N + i] = (GLushort)(d * 65535.0f + 0.5f);
            zi[j * N + i] = (GLuint)(d * 4294967040.0);
            zb[j * N + i] = (GLubyte)(d * 255.0f + 0.5f);
            /* The signed ones run from below 0 (clamped) to the top. */
            zss[j * N + i] = (GLshort)(d * 40000.0f - 7000.0f);
            zii[j * N + i] = (GLint)(d * 2400000000.0 - 300000000.0);
            zbb[j * N + i] = (GLbyte)(d * 150.0f - 20.0f);
        }
}

/* The depth image of type `type`. */
static const void *data_of(GLenum type)
{
    switch (type) {
    case GL_UNSIGNED_SHORT: return zs;
    case GL_UNSIGNED_INT: return zi;
    case GL_UNSIGNED_BYTE: return zb;
    case GL_SHORT: return zss;
    case GL_INT: return zii;
    case GL_BYTE: return zbb;
    default: return zf;
    }
}

static void cell(int c)
{
    glViewport((c % 6) * 50, 250 - (c / 6) * 50, 50, 50);
}

static void filter2d(GLenum target, GLenum min, GLenum mag)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)mag);
}

static void quad(float s0, float s1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, s0); glVertex2f(-0.9f, -0.9f);
    glTexCoord2f(s1, s0); glVertex2f(0.9f, -0.88f);
    glTexCoord2f(s1, s1); glVertex2f(0.88f, 0.9f);
    glTexCoord2f(s0, s1); glVertex2f(-0.9f, 0.86f);
    glEnd();
}

/* A quad receding towards the top, s to `s` and t to 2s (for mipmaps). */
static void receding(float s)
{
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(-1.0f, -1.0f);
    glTexCoord2f(s, 0.0f); glVertex2f(1.0f, -1.0f);
    glTexCoord2f(s, 2.0f * s); glVertex2f(0.3f, 1.0f);
    glTexCoord2f(0.0f, 2.0f * s); glVertex2f(-0.3f, 1.0f);
    glEnd();
}

static void image(GLenum internal, GLenum type, const void *data)
{
    glTexImage2D(GL_TEXTURE_2D, 0, (GLint)internal, N, N, 0, GL_DEPTH_COMPONENT, type, data);
}

static void mode(GLenum m)
{
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, (GLint)m);
}

static void env(GLenum m)
{
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, (GLint)m);
}

static void print_level(const char *what, GLenum target)
{
    GLint w = 0, depth = 0, internal = 0, l = 0, in = 0, r = 0, a = 0;
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_WIDTH, &w);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_DEPTH_SIZE, &depth);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_INTERNAL_FORMAT, &internal);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_LUMINANCE_SIZE, &l);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_INTENSITY_SIZE, &in);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_RED_SIZE, &r);
    glGetTexLevelParameteriv(target, 0, GL_TEXTURE_ALPHA_SIZE, &a);
    printf("%s: width %d depth bits %d internal 0x%04X L %d I %d R %d A %d\n", what, w, depth,
           internal, l, in, r, a);
}

/* Prints the first and last values of level 0 read back as each type. */
static void read_back(const char *what)
{
    GLfloat f[N * N];
    GLushort s[N * N];
    GLuint u[N * N];
    GLubyte b[N * N];
    GLshort ss[N * N];
    GLint ii[N * N];
    int k;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, s);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, b);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_SHORT, ss);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_INT, ii);
    ct_check(what);
    printf("%s:", what);
    for (k = 0; k < N * N; k += 9)
        printf(" [%.6f %u 0x%08X %u %d %d]", f[k], s[k], u[k], b[k], ss[k], ii[k]);
    printf("\n");
}

int main(int argc, char **argv)
{
    const char *path = ct_path(argc, argv);
    ct_window win = ct_open(300, 300);
    GLuint tex[4];
    GLfloat sub[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    int c = 0, level;

    fill();
    glClearColor(0.2f, 0.15f, 0.3f, 0.6f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.9f, 0.6f, 0.3f, 0.8f);

    /* Float data in each internal format, each mode, nearest then linear. */
    {
        static const GLenum formats[4] = {GL_DEPTH_COMPONENT, GL_DEPTH_COMPONENT16,
                                          GL_DEPTH_COMPONENT24, GL_DEPTH_COMPONENT32};
        static const GLenum modes[4] = {GL_LUMINANCE, GL_INTENSITY, GL_ALPHA, GL_RED};
        static const GLenum envs[2] = {GL_REPLACE, GL_MODULATE};
        int f;
        for (f = 0; f < 4; f++) {
            image(formats[f], GL_FLOAT, zf);
            filter2d(GL_TEXTURE_2D, f & 1 ? GL_LINEAR : GL_NEAREST, f & 1 ? GL_LINEAR : GL_NEAREST);
            mode(modes[f]);
            env(envs[0]);
            cell(c++);
            quad(-0.1f, 1.1f);
            env(envs[1]);
            cell(c++);
            quad(0.05f, 0.95f);
        }
    }
    ct_check("float images");

    /* The other types, linear, luminance modulated. */
    mode(GL_LUMINANCE);
    env(GL_MODULATE);
    filter2d(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
    {
        static const struct {
            GLenum internal, type;
        } images[5] = {
            {GL_DEPTH_COMPONENT16, GL_UNSIGNED_SHORT}, {GL_DEPTH_COMPONENT32, GL_UNSIGNED_INT},
            {GL_DEPTH_COMPONENT24, GL_UNSIGNED_BYTE}, {GL_DEPTH_COMPONENT16, GL_UNSIGNED_INT},
            {GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT},
        };
        int k;
        for (k = 0; k < 5; k++) {
            image(images[k].internal, images[k].type, data_of(images[k].type));
            cell(c++);
            quad(0.0f, 1.0f);
        }
    }
    ct_check("integer images");

    /* Depth scale and bias on the way in. */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.3f);
    image(GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    cell(c++);
    quad(0.0f, 1.0f);
    image(GL_DEPTH_COMPONENT16, GL_UNSIGNED_SHORT, zs);
    cell(c++);
    quad(0.0f, 1.0f);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);

    /* A sub-image. */
    image(GL_DEPTH_COMPONENT24, GL_FLOAT, zf);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 3, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, sub);
    filter2d(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    cell(c++);
    quad(0.0f, 1.0f);
    ct_check("sub-image");

    /* The border colour, clamped to [0, 1]; GL_CLAMP filters with it. */
    {
        GLfloat border[4] = {1.5f, 0.0f, 0.0f, 0.0f};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
        filter2d(GL_TEXTURE_2D, GL_LINEAR, GL_LINEAR);
        cell(c++);
        quad(-0.3f, 1.3f);
        border[0] = 0.4f;
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        mode(GL_INTENSITY);
        cell(c++);
        quad(-0.3f, 1.3f);
        mode(GL_LUMINANCE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }

    /* GL_COMBINE with the depth texel. */
    env(GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_SUBTRACT);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PRIMARY_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_MODULATE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_ALPHA, GL_PRIMARY_COLOR);
    mode(GL_ALPHA);
    cell(c++);
    quad(0.0f, 1.0f);
    mode(GL_LUMINANCE);
    env(GL_MODULATE);

    /* Mipmaps on a receding quad. */
    for (level = 0; level <= 3; level++) {
        int n = N >> level, k;
        for (k = 0; k < n * n; k++)
            zf[k] = (float)((k * 7 + level * 13) % 17) / 16.0f;
        glTexImage2D(GL_TEXTURE_2D, level, GL_DEPTH_COMPONENT, n, n, 0, GL_DEPTH_COMPONENT,
                     GL_FLOAT, zf);
    }
    filter2d(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
    cell(c++);
    receding(8.0f);
    fill();
    ct_check("mipmaps");

    /* A 1D depth texture. */
    glDisable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT16, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
    filter2d(GL_TEXTURE_1D, GL_LINEAR, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    glEnable(GL_TEXTURE_1D);
    env(GL_REPLACE);
    cell(c++);
    quad(-0.2f, 1.2f);
    glDisable(GL_TEXTURE_1D);
    ct_check("1D");

    /* A depth cube map (Mesa's compatibility contexts take it). */
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
    {
        int f;
        for (f = 0; f < 6; f++)
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)f, 0, GL_DEPTH_COMPONENT, N, N,
                         0, GL_DEPTH_COMPONENT, GL_FLOAT, zf + f);
    }
    ct_check("cube map faces");
    filter2d(GL_TEXTURE_CUBE_MAP, GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_CUBE_MAP);
    cell(c++);
    glBegin(GL_QUADS);
    glTexCoord3f(1.0f, -0.9f, -0.9f); glVertex2f(-0.9f, -0.9f);
    glTexCoord3f(1.0f, 0.9f, -0.9f); glVertex2f(0.9f, -0.9f);
    glTexCoord3f(0.7f, 0.9f, 1.0f); glVertex2f(0.9f, 0.9f);
    glTexCoord3f(0.7f, -0.9f, 1.0f); glVertex2f(-0.9f, 0.9f);
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);

    /* Copies from the depth buffer: rectangles at a few depths (a slanted
     * triangle's depths differ from Mesa's by a few units of 2^-24 already). */
    glViewport(0, 0, 300, 300);
    glEnable(GL_DEPTH_TEST);
    glClearDepth(0.8);
    glClear(GL_DEPTH_BUFFER_BIT);
    glClearDepth(1.0);
    {
        static const float z[4] = {-0.3f, 0.1234567f, 0.77f, -0.95f};
        int k;
        for (k = 0; k < 4; k++) {
            float x0 = -1.0f + 0.03f * (float)k, y0 = -1.0f + 0.035f * (float)(k % 3);
            glBegin(GL_QUADS);
            glVertex3f(x0, y0, z[k]);
            glVertex3f(x0 + 0.12f, y0, z[k]);
            glVertex3f(x0 + 0.12f, y0 + 0.1f, z[k]);
            glVertex3f(x0, y0 + 0.1f, z[k]);
            glEnd();
        }
    }
    glDisable(GL_DEPTH_TEST);
    {
        GLuint u[4];
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(4, 4, 2, 2, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
        printf("depth buffer: 0x%08X 0x%08X 0x%08X 0x%08X\n", u[0], u[1], u[2], u[3]);
    }
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 32, 32, 0);
    filter2d(GL_TEXTURE_2D, GL_NEAREST, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    cell(c++);
    quad(0.0f, 1.0f);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT16, 0, 0, 32, 32, 0);
    cell(c++);
    quad(0.0f, 1.0f);
    {
        GLushort z[32 * 32];
        int k;
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, z);
        printf("copied to 16 bits:");
        for (k = 0; k < 32 * 8; k += 23)
            printf(" %u", z[k]);
        printf("\n");
    }
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 4, 4, 16, 16);
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    cell(c++);
    quad(0.0f, 1.0f);
    ct_check("copies");
    {
        GLuint u[4];
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 2, 2);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
        printf("copied depths: 0x%08X 0x%08X 0x%08X 0x%08X\n", u[0], u[1], u[2], u[3]);
        glPixelTransferf(GL_DEPTH_BIAS, 0.125f);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 4, 4, 2, 2);
        glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
        printf("copied biased depths: 0x%08X 0x%08X 0x%08X 0x%08X\n", u[0], u[1], u[2], u[3]);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 0, 0, 8, 8, 0);
        {
            GLuint z32[64];
            int k;
            glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z32);
            printf("copied to 32 bits:");
            for (k = 0; k < 64; k += 5)
                printf(" %08X", z32[k]);
            printf("\n");
        }
    }

    /* Generated mipmaps of each depth format. */
    {
        static const GLenum formats[3] = {GL_DEPTH_COMPONENT16, GL_DEPTH_COMPONENT24,
                                          GL_DEPTH_COMPONENT32};
        GLuint z[64], t;
        int f, k, l;
        for (k = 0; k < 64; k++)
            z[k] = (GLuint)((unsigned)k * 2654435761u) ^ ((unsigned)k << 27);
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        for (f = 0; f < 3; f++) {
            glTexImage2D(GL_TEXTURE_2D, 0, (GLint)formats[f], 8, 8, 0, GL_DEPTH_COMPONENT,
                         GL_UNSIGNED_INT, z);
            for (l = 1; l < 4; l++) {
                GLuint u[16];
                GLint w = 0;
                glGetTexLevelParameteriv(GL_TEXTURE_2D, l, GL_TEXTURE_WIDTH, &w);
                glGetTexImage(GL_TEXTURE_2D, l, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, u);
                printf("generated 0x%04X level %d (%d):", formats[f], l, w);
                for (k = 0; k < w * w; k++)
                    printf(" %08X", u[k]);
                printf("\n");
            }
        }
        glViewport(0, 0, 300, 300);
        filter2d(GL_TEXTURE_2D, GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        glEnable(GL_TEXTURE_2D);
        glViewport(250, 0, 50, 50);
        receding(4.0f);
        glDisable(GL_TEXTURE_2D);
        glDeleteTextures(1, &t);
        ct_check("generated mipmaps");
    }

    /* Read back and the level queries. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    {
        static const struct {
            GLenum internal, type;
            const char *what, *level;
        } reads[10] = {
            {GL_DEPTH_COMPONENT, GL_FLOAT, "DEPTH_COMPONENT from float", "DEPTH_COMPONENT"},
            {GL_DEPTH_COMPONENT16, GL_FLOAT, "DEPTH_COMPONENT16 from float", "DEPTH_COMPONENT16"},
            {GL_DEPTH_COMPONENT24, GL_UNSIGNED_SHORT, "DEPTH_COMPONENT24 from ushort",
             "DEPTH_COMPONENT24"},
            {GL_DEPTH_COMPONENT32, GL_UNSIGNED_INT, "DEPTH_COMPONENT32 from uint",
             "DEPTH_COMPONENT32"},
            {GL_DEPTH_COMPONENT32, GL_UNSIGNED_SHORT, "DEPTH_COMPONENT32 from ushort", NULL},
            {GL_DEPTH_COMPONENT16, GL_UNSIGNED_INT, "DEPTH_COMPONENT16 from uint", NULL},
            {GL_DEPTH_COMPONENT24, GL_UNSIGNED_INT, "DEPTH_COMPONENT24 from uint", NULL},
            {GL_DEPTH_COMPONENT, GL_SHORT, "DEPTH_COMPONENT from short", NULL},
            {GL_DEPTH_COMPONENT16, GL_INT, "DEPTH_COMPONENT16 from int", NULL},
            {GL_DEPTH_COMPONENT32, GL_BYTE, "DEPTH_COMPONENT32 from byte", NULL},
        };
        int k;
        for (k = 0; k < 10; k++) {
            image(reads[k].internal, reads[k].type, data_of(reads[k].type));
            read_back(reads[k].what);
            if (reads[k].level)
                print_level(reads[k].level, GL_TEXTURE_2D);
        }
    }
    glPixelTransferf(GL_DEPTH_SCALE, 2.0f);
    glPixelTransferf(GL_DEPTH_BIAS, -0.25f);
    image(GL_DEPTH_COMPONENT24, GL_UNSIGNED_BYTE, zb);
    read_back("DEPTH_COMPONENT24 scaled from ubyte");
    glPixelTransferf(GL_DEPTH_SCALE, 1.0f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.0f);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_DEPTH_COMPONENT16, 64, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, NULL);
    print_level("proxy 1D DEPTH_COMPONENT16", GL_PROXY_TEXTURE_1D);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32, 16, 16, 0, GL_DEPTH_COMPONENT,
                 GL_FLOAT, NULL);
    print_level("proxy 2D DEPTH_COMPONENT32", GL_PROXY_TEXTURE_2D);
    {
        GLint v = 0;
        glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
        printf("depth texture mode: 0x%04X\n", v);
        glBindTexture(GL_TEXTURE_2D, 0);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
        printf("default object's depth texture mode: 0x%04X\n", v);
        glBindTexture(GL_TEXTURE_2D, tex[0]);
    }
    ct_check("queries");

    /* Errors. */
    {
        GLubyte rgba[N * N * 4];
        GLfloat f[N * N * 4];
        memset(rgba, 128, sizeof rgba);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        ct_check("depth internal format, RGBA data");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        ct_check("RGBA internal format, depth data");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, N, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        ct_check("LUMINANCE internal format, depth data");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, rgba);
        ct_check("depth internal format, colour index data");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT_5_6_5, rgba);
        ct_check("depth data of a packed type");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_DEPTH_COMPONENT, GL_BITMAP, rgba);
        ct_check("depth data of GL_BITMAP");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, -1, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        ct_check("negative width");
        glTexImage3D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        ct_check("3D depth texture");
        glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_DEPTH_COMPONENT16, 2, 2, 2, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
        ct_check("3D depth proxy");
        glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_RGBA, GL_FLOAT, NULL);
        ct_check("depth proxy with RGBA data");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_RGBA, GL_FLOAT, f);
        ct_check("RGBA sub-image of a depth texture");
        glTexSubImage2D(GL_TEXTURE_2D, 0, 7, 7, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        ct_check("depth sub-image outside");
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_FLOAT, f);
        ct_check("RGBA read of a depth texture");
        glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE, GL_FLOAT, f);
        ct_check("LUMINANCE read of a depth texture");
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT_8_8_8_8, f);
        ct_check("depth read of a packed type");
        glGetTexImage(GL_TEXTURE_2D, 0, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, f);
        ct_check("stencil read of a depth texture");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 2, 2, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        ct_check("depth sub-image of an RGBA texture");
        glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, f);
        ct_check("depth read of an RGBA texture");
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RGBA);
        ct_check("depth texture mode GL_RGBA");
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE_ALPHA);
        ct_check("depth texture mode GL_LUMINANCE_ALPHA");
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED);
        ct_check("depth texture mode GL_RED");
        glCopyTexImage2D(GL_TEXTURE_3D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0);
        ct_check("copy to 3D");
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 1);
        ct_check("copy with a border");
    }
    ct_finish(&win, path);

    /* Without a depth buffer, copies of depth fail. */
    {
        ct_window nodepth = ct_open_ext(OSMESA_RGBA, 0, 0, 16, 16);
        GLuint t;
        glGenTextures(1, &t);
        glBindTexture(GL_TEXTURE_2D, t);
        glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 0, 0, 4, 4, 0);
        ct_check("depth copy without a depth buffer");
        glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, zf);
        glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, 2, 2);
        ct_check("depth sub-copy without a depth buffer");
        ct_close(&nodepth);
    }
    return 0;
}
