/* tex_shadow: GL 1.4's shadow comparison (ARB_shadow) and GL 1.5's eight
 * compare functions (EXT_shadow_funcs): a depth ramp compared with an r that
 * runs across each quad, for every function, nearest and linear (percentage-
 * closer filtering), in each depth texture mode; projective coordinates, r
 * outside [0, 1], a colour texture (no comparison), a 1D shadow texture,
 * mipmaps, the border, points and lines, a depth cube map; then a classic shadow map made with
 * glCopyTexSubImage2D from the depth buffer and projected with EYE_LINEAR
 * texgen. The parameters' queries, glPushAttrib and the errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define N 8
#define MAP 64

static GLfloat ramp[N * N];

static const GLenum funcs[8] = {GL_LEQUAL, GL_GEQUAL, GL_LESS, GL_GREATER,
                                GL_EQUAL, GL_NOTEQUAL, GL_ALWAYS, GL_NEVER};

static void cell(int c)
{
    glViewport((c % 6) * 50, 350 - (c / 6) * 50, 50, 50);
}

static void filter(GLenum target, GLenum f)
{
    glTexParameteri(target, GL_TEXTURE_MIN_FILTER, (GLint)f);
    glTexParameteri(target, GL_TEXTURE_MAG_FILTER, (GLint)f);
}

/* s across, r from r0 (bottom) to r1 (top), t a little slanted. */
static void quad(float r0, float r1)
{
    glBegin(GL_QUADS);
    glTexCoord3f(0.0f, 0.0f, r0); glVertex2f(-0.9f, -0.9f);
    glTexCoord3f(1.0f, 0.1f, r0); glVertex2f(0.9f, -0.88f);
    glTexCoord3f(1.0f, 1.0f, r1); glVertex2f(0.88f, 0.9f);
    glTexCoord3f(0.0f, 0.9f, r1); glVertex2f(-0.9f, 0.86f);
    glEnd();
}

static void compare(GLenum target, GLenum func)
{
    glTexParameteri(target, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(target, GL_TEXTURE_COMPARE_FUNC, (GLint)func);
}

/* Column-major 4x4 product a * b. */
static void mul(float *out, const float *a, const float *b)
{
    int i, j, k;
    float r[16];
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++) {
            float s = 0.0f;
            for (k = 0; k < 4; k++)
                s += a[k * 4 + i] * b[j * 4 + k];
            r[j * 4 + i] = s;
        }
    memcpy(out, r, sizeof r);
}

/* A view matrix looking from eye at centre, y up. */
static void look_at(float *m, const float eye[3], const float centre[3])
{
    float f[3], s[3], u[3], len;
    int i;
    for (i = 0; i < 3; i++)
        f[i] = centre[i] - eye[i];
    len = sqrtf(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (i = 0; i < 3; i++)
        f[i] /= len;
    /* s = f x up, up = (0, 1, 0) */
    s[0] = -f[2];
    s[1] = 0.0f;
    s[2] = f[0];
    len = sqrtf(s[0] * s[0] + s[2] * s[2]);
    s[0] /= len;
    s[2] /= len;
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    memset(m, 0, 16 * sizeof(float));
    m[0] = s[0]; m[4] = s[1]; m[8] = s[2];
    m[1] = u[0]; m[5] = u[1]; m[9] = u[2];
    m[2] = -f[0]; m[6] = -f[1]; m[10] = -f[2];
    m[15] = 1.0f;
    m[12] = -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2];
}

/* A box from (x0, 0, z0) to (x1, h, z1) and the ground, in flat colours. */
static void box(float x0, float z0, float x1, float z1, float h)
{
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.4f, 0.3f);
    glVertex3f(x0, h, z0); glVertex3f(x0, h, z1); glVertex3f(x1, h, z1); glVertex3f(x1, h, z0);
    glColor3f(0.3f, 0.8f, 0.4f);
    glVertex3f(x0, 0, z1); glVertex3f(x1, 0, z1); glVertex3f(x1, h, z1); glVertex3f(x0, h, z1);
    glColor3f(0.3f, 0.5f, 0.9f);
    glVertex3f(x1, 0, z1); glVertex3f(x1, 0, z0); glVertex3f(x1, h, z0); glVertex3f(x1, h, z1);
    glColor3f(0.8f, 0.8f, 0.3f);
    glVertex3f(x0, 0, z0); glVertex3f(x0, h, z0); glVertex3f(x1, h, z0); glVertex3f(x1, 0, z0);
    glColor3f(0.7f, 0.3f, 0.8f);
    glVertex3f(x0, 0, z0); glVertex3f(x0, 0, z1); glVertex3f(x0, h, z1); glVertex3f(x0, h, z0);
    glEnd();
}

static void world(void)
{
    glBegin(GL_QUADS);
    glColor3f(0.85f, 0.85f, 0.8f);
    glVertex3f(-3.0f, 0.0f, -3.0f);
    glVertex3f(-3.0f, 0.0f, 3.0f);
    glVertex3f(3.0f, 0.0f, 3.0f);
    glVertex3f(3.0f, 0.0f, -3.0f);
    glEnd();
    box(-0.6f, -0.5f, 0.4f, 0.6f, 1.2f);
    box(1.0f, 0.8f, 1.6f, 1.5f, 0.5f);
    /* A floating slab. */
    glBegin(GL_QUADS);
    glColor3f(0.5f, 0.9f, 0.9f);
    glVertex3f(-2.2f, 1.6f, -1.8f);
    glVertex3f(-2.0f, 1.5f, -0.6f);
    glVertex3f(-1.0f, 1.7f, -0.7f);
    glVertex3f(-1.1f, 1.8f, -1.9f);
    glEnd();
}

static void shadow_map(void)
{
    static const float light[3] = {2.5f, 6.0f, 1.5f}, centre[3] = {0.0f, 0.0f, 0.0f};
    static const float eye[3] = {5.0f, 3.5f, 6.0f}, target[3] = {0.0f, 0.4f, 0.0f};
    static const float bias[16] = {0.5f, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, 0.5f, 0,
                                   0.5f, 0.5f, 0.5f, 1.0f};
    float light_view[16], light_proj[16], camera[16], t[16];
    GLuint map;
    int k;

    /* The light's view into a MAP x MAP corner of the depth buffer. */
    glViewport(0, 0, MAP, MAP);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2.5, 12.0);
    glGetFloatv(GL_PROJECTION_MATRIX, light_proj);
    glMatrixMode(GL_MODELVIEW);
    look_at(light_view, light, centre);
    glLoadMatrixf(light_view);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 200.0f);
    world();
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    glGenTextures(1, &map);
    glBindTexture(GL_TEXTURE_2D, map);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, MAP, MAP, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, NULL);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 0, 0, MAP, MAP);
    ct_check("shadow map copy");
    filter(GL_TEXTURE_2D, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    compare(GL_TEXTURE_2D, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);

    /* The camera's view, the map projected by eye-linear texgen. */
    glViewport(0, 0, 300, 100);
    glClear(GL_DEPTH_BUFFER_BIT | GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.9, 0.9, -0.3, 0.3, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    look_at(camera, eye, target);
    glLoadMatrixf(camera);
    mul(t, bias, light_proj);
    mul(t, t, light_view);
    for (k = 0; k < 4; k++) {
        static const GLenum coord[4] = {GL_S, GL_T, GL_R, GL_Q};
        static const GLenum gen[4] = {GL_TEXTURE_GEN_S, GL_TEXTURE_GEN_T, GL_TEXTURE_GEN_R,
                                      GL_TEXTURE_GEN_Q};
        float plane[4];
        plane[0] = t[k];
        plane[1] = t[4 + k];
        plane[2] = t[8 + k];
        plane[3] = t[12 + k];
        glTexGeni(coord[k], GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
        glTexGenfv(coord[k], GL_EYE_PLANE, plane);
        glEnable(gen[k]);
    }
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    world();
    /* The same scene again, nearest and with GL_GEQUAL, beside it. */
    glViewport(200, 0, 100, 100);
    glClear(GL_DEPTH_BUFFER_BIT);
    filter(GL_TEXTURE_2D, GL_NEAREST);
    compare(GL_TEXTURE_2D, GL_GEQUAL);
    world();
    for (k = 0; k < 4; k++)
        glDisable(GL_TEXTURE_GEN_S + (GLenum)k);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    ct_check("shadow map");
}

int main(int argc, char **argv)
{
    const char *path = ct_path(argc, argv);
    ct_window win = ct_open(300, 400);
    GLuint tex[4];
    GLubyte rgba[N * N * 4];
    int c = 0, f, i, j;

    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++)
            ramp[j * N + i] = ((float)i + 0.5f) / N * 0.8f + (float)j * 0.02f;
    for (i = 0; i < N * N * 4; i++)
        rgba[i] = (GLubyte)(i * 7);

    glClearColor(0.25f, 0.1f, 0.2f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* The shadow map first: it uses the bottom of the window. */
    shadow_map();

    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, N, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, ramp);
    glEnable(GL_TEXTURE_2D);
    glColor4f(0.8f, 0.7f, 0.4f, 0.9f);

    /* Every function, nearest (replace) then linear (modulate). */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    filter(GL_TEXTURE_2D, GL_NEAREST);
    for (f = 0; f < 8; f++) {
        compare(GL_TEXTURE_2D, funcs[f]);
        cell(c++);
        quad(0.0f, 1.0f);
    }
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    filter(GL_TEXTURE_2D, GL_LINEAR);
    for (f = 0; f < 8; f++) {
        compare(GL_TEXTURE_2D, funcs[f]);
        cell(c++);
        quad(0.0f, 1.0f);
    }
    ct_check("functions");

    /* The modes. */
    compare(GL_TEXTURE_2D, GL_LEQUAL);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    cell(c++);
    quad(0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
    cell(c++);
    quad(0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_RED);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    cell(c++);
    quad(0.0f, 1.0f);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_LUMINANCE);

    /* Projective coordinates: r/q interpolated in perspective. */
    cell(c++);
    glBegin(GL_QUADS);
    glTexCoord4f(0.0f, 0.0f, 0.0f, 1.0f); glVertex2f(-0.9f, -0.9f);
    glTexCoord4f(3.0f, 0.0f, 0.0f, 3.0f); glVertex2f(0.9f, -0.9f);
    glTexCoord4f(3.0f, 3.0f, 3.0f, 3.0f); glVertex2f(0.9f, 0.9f);
    glTexCoord4f(0.0f, 0.5f, 0.5f, 0.5f); glVertex2f(-0.9f, 0.9f);
    glEnd();

    /* r outside [0, 1] is clamped. */
    cell(c++);
    quad(-0.6f, 1.6f);
    compare(GL_TEXTURE_2D, GL_GREATER);
    cell(c++);
    quad(-0.6f, 1.6f);

    /* The border: its red compared, CLAMP filtering with it. */
    {
        GLfloat border[4] = {0.5f, 0.0f, 0.0f, 0.0f};
        glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP);
        compare(GL_TEXTURE_2D, GL_LEQUAL);
        cell(c++);
        glBegin(GL_QUADS);
        glTexCoord3f(-0.4f, -0.4f, 0.0f); glVertex2f(-0.9f, -0.9f);
        glTexCoord3f(1.4f, -0.4f, 0.0f); glVertex2f(0.9f, -0.9f);
        glTexCoord3f(1.4f, 1.4f, 1.0f); glVertex2f(0.9f, 0.9f);
        glTexCoord3f(-0.4f, 1.4f, 1.0f); glVertex2f(-0.9f, 0.9f);
        glEnd();
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    }

    /* Points and lines read r too. */
    cell(c++);
    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++)
        for (j = 0; j < 12; j++) {
            glTexCoord3f((float)i / 11.0f, (float)j / 11.0f, (float)j / 11.0f);
            glVertex2f(-0.9f + 0.16f * (float)i, -0.9f + 0.16f * (float)j);
        }
    glEnd();
    cell(c++);
    glBegin(GL_LINES);
    for (j = 0; j < 10; j++) {
        glTexCoord3f(0.0f, 0.0f, (float)j / 9.0f);
        glVertex2f(-0.9f, -0.9f + 0.2f * (float)j);
        glTexCoord3f(1.0f, 1.0f, 1.0f - (float)j / 9.0f);
        glVertex2f(0.9f, -0.8f + 0.18f * (float)j);
    }
    glEnd();

    /* Mipmaps, compared at each level. */
    {
        int level;
        for (level = 0; level <= 3; level++) {
            int n = N >> level, k;
            GLfloat z[N * N];
            for (k = 0; k < n * n; k++)
                z[k] = (float)((k * 5 + level * 3) % 11) / 10.0f;
            glTexImage2D(GL_TEXTURE_2D, level, GL_DEPTH_COMPONENT16, n, n, 0, GL_DEPTH_COMPONENT,
                         GL_FLOAT, z);
        }
        static const GLenum mins[2] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST};
        int m;
        for (m = 0; m < 2; m++) {
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint)mins[m]);
            cell(c++);
            glBegin(GL_QUADS);
            glTexCoord3f(0.0f, 0.0f, 0.2f); glVertex2f(-1.0f, -1.0f);
            glTexCoord3f(8.0f, 0.0f, 0.2f); glVertex2f(1.0f, -1.0f);
            glTexCoord3f(8.0f, 16.0f, 0.8f); glVertex2f(0.3f, 1.0f);
            glTexCoord3f(0.0f, 16.0f, 0.8f); glVertex2f(-0.3f, 1.0f);
            glEnd();
        }
    }
    ct_check("mipmaps");

    /* A colour texture with comparison on: not compared. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    filter(GL_TEXTURE_2D, GL_NEAREST);
    compare(GL_TEXTURE_2D, GL_NEVER);
    cell(c++);
    quad(0.0f, 1.0f);
    glDisable(GL_TEXTURE_2D);

    /* A 1D shadow texture: s and r. */
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_DEPTH_COMPONENT, N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, ramp);
    filter(GL_TEXTURE_1D, GL_LINEAR);
    compare(GL_TEXTURE_1D, GL_LESS);
    glEnable(GL_TEXTURE_1D);
    cell(c++);
    quad(0.0f, 1.0f);
    glDisable(GL_TEXTURE_1D);
    ct_check("1D");

    /* A depth cube map compares with q/q (Mesa): only depths of 1 are not below it.
     * (With q varying over a primitive Mesa's q * (1/q) is not always 1: not matched.) */
    {
        GLfloat z[N * N];
        int face, k;
        glBindTexture(GL_TEXTURE_CUBE_MAP, tex[3]);
        for (face = 0; face < 6; face++) {
            for (k = 0; k < N * N; k++)
                z[k] = (k * 3 + face) % 4 == 0 ? 1.0f : ramp[k];
            glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + (GLenum)face, 0, GL_DEPTH_COMPONENT, N,
                         N, 0, GL_DEPTH_COMPONENT, GL_FLOAT, z);
        }
        glEnable(GL_TEXTURE_CUBE_MAP);
        for (k = 0; k < 3; k++) {
            static const GLenum cube_funcs[3] = {GL_LEQUAL, GL_NOTEQUAL, GL_GEQUAL};
            filter(GL_TEXTURE_CUBE_MAP, k == 1 ? GL_NEAREST : GL_LINEAR);
            compare(GL_TEXTURE_CUBE_MAP, cube_funcs[k]);
            cell(c++);
            glBegin(GL_QUADS);
            glTexCoord3f(1.0f, -0.9f, -0.9f); glVertex2f(-0.9f, -0.9f);
            glTexCoord3f(1.0f, 0.9f, -0.9f); glVertex2f(0.9f, -0.9f);
            glTexCoord3f(0.7f, 0.9f, 1.0f); glVertex2f(0.9f, 0.9f);
            glTexCoord3f(0.7f, -0.9f, 1.0f); glVertex2f(-0.9f, 0.9f);
            glEnd();
        }
        glDisable(GL_TEXTURE_CUBE_MAP);
        glDeleteTextures(1, &tex[3]);
        ct_check("cube map");
    }

    /* Queries and glPushAttrib(GL_TEXTURE_BIT). */
    {
        GLint mode = 0, func = 0, depth = 0;
        GLfloat fv = 0.0f;
        glBindTexture(GL_TEXTURE_2D, tex[3]);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &func);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &depth);
        printf("defaults: compare mode 0x%04X func 0x%04X depth mode 0x%04X\n", mode, func, depth);
        glPushAttrib(GL_TEXTURE_BIT);
        compare(GL_TEXTURE_2D, GL_NOTEQUAL);
        glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, GL_ALPHA);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
        glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &fv);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &depth);
        printf("set: compare mode 0x%04X func 0x%04X depth mode 0x%04X\n", mode, (int)fv, depth);
        glPopAttrib();
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &mode);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, &func);
        glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &depth);
        printf("popped: compare mode 0x%04X func 0x%04X depth mode 0x%04X\n", mode, func, depth);
        ct_check("queries");
    }

    /* Errors. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_LEQUAL);
    ct_check("compare mode GL_LEQUAL");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_NONE);
    ct_check("compare mode GL_NONE");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_COMPARE_R_TO_TEXTURE);
    ct_check("compare func GL_COMPARE_R_TO_TEXTURE");
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_ZERO);
    ct_check("compare func GL_ZERO");
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, (GLfloat)GL_GREATER);
    ct_check("compare func GL_GREATER as a float");
    glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_COMPARE_FUNC, GL_LESS);
    ct_check("compare func of the 3D target");
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_DEPTH_TEXTURE_MODE, GL_INTENSITY);
    ct_check("depth mode of the cube map target");
    {
        const char *ext = (const char *)glGetString(GL_EXTENSIONS);
        printf("GL_ARB_depth_texture %s, GL_ARB_shadow %s, GL_EXT_shadow_funcs %s\n",
               strstr(ext, "GL_ARB_depth_texture") ? "listed" : "missing",
               strstr(ext, "GL_ARB_shadow ") ? "listed" : "missing",
               strstr(ext, "GL_EXT_shadow_funcs") ? "listed" : "missing");
    }
    ct_finish(&win, path);
    return 0;
}
