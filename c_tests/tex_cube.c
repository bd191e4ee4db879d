/* tex_cube: GL 1.3's cube map textures (ARB_texture_cube_map): six faces of
 * distinct hues with gradients and a checker, drawn on quads with explicit
 * (s, t, r) over each face and past its edges, nearest and linear, with clamp
 * to edge, clamp and repeat; quads whose directions sweep across faces; a
 * tessellated sphere with GL_NORMAL_MAP and GL_REFLECTION_MAP texgen; a
 * mipmapped cube map on a receding floor; an incomplete cube map (the unit is
 * off), the cube map winning over 2D, a face's sub-image and copy; then
 * queries, proxies and errors on stdout. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"
#include <math.h>

#define PI_F 3.14159265f

#define N 8

static GLubyte texels[N * N * 4];

static const GLenum faces[6] = {
    GL_TEXTURE_CUBE_MAP_POSITIVE_X, GL_TEXTURE_CUBE_MAP_NEGATIVE_X,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Y, GL_TEXTURE_CUBE_MAP_NEGATIVE_Y,
    GL_TEXTURE_CUBE_MAP_POSITIVE_Z, GL_TEXTURE_CUBE_MAP_NEGATIVE_Z,
};

/* Face `f`'s level `level` (size n): a hue per face, gradients in s and t,
 * a checker so nearest and linear differ. */
static void fill(int f, int n, int level)
{
    static const GLubyte hue[6][3] = {
        {230, 40, 40}, {40, 200, 60}, {50, 70, 230},
        {230, 210, 40}, {200, 50, 210}, {40, 210, 210},
    };
    int i, j;
    for (j = 0; j < n; j++)
        for (i = 0; i < n; i++) {
            GLubyte *p = texels + 4 * (j * n + i);
            int on = (i + j) & 1;
            p[0] = (GLubyte)(hue[f][0] * (n + i) / (2 * n));
            p[1] = (GLubyte)(hue[f][1] * (n + j) / (2 * n));
            p[2] = (GLubyte)(on ? hue[f][2] : 255 - hue[f][2] / 2);
            p[3] = (GLubyte)(255 - level * 30);
        }
}

static void upload(int mipmaps)
{
    int f;
    for (f = 0; f < 6; f++) {
        int n = N, level = 0;
        while (n >= 1) {
            fill(f, n, level);
            glTexImage2D(faces[f], level, GL_RGBA, n, n, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
            if (!mipmaps)
                break;
            n /= 2;
            level++;
        }
    }
}

static void filter(GLenum min, GLenum mag)
{
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, (GLint)min);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, (GLint)mag);
}

static void wrap(GLenum mode)
{
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, (GLint)mode);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, (GLint)mode);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, (GLint)mode);
}

static void cell(int c)
{
    glViewport((c % 6) * 50, 250 - (c / 6) * 50, 50, 50);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* The direction on face f's axis at minor coordinates (a, b) in [-e, e]. */
static void dir(int f, float a, float b)
{
    float m = (f & 1) ? -1.0f : 1.0f;
    switch (f / 2) {
    case 0: glTexCoord3f(m, a, b); break;
    case 1: glTexCoord3f(a, m, b); break;
    default: glTexCoord3f(a, b, m); break;
    }
}

/* A quad over face f reaching e past its centre (e > 1 crosses its edges). */
static void face_quad(int f, float e)
{
    glBegin(GL_QUADS);
    dir(f, -e, -e); glVertex2f(-0.9f, -0.9f);
    dir(f, e, -e); glVertex2f(0.9f, -0.88f);
    dir(f, e, e); glVertex2f(0.88f, 0.9f);
    dir(f, -e, e); glVertex2f(-0.9f, 0.86f);
    glEnd();
}

/* A quad whose corners point in directions spread over several faces. */
static void sweep(const float d[4][3])
{
    glBegin(GL_QUADS);
    glTexCoord3fv(d[0]); glVertex2f(-0.9f, -0.9f);
    glTexCoord3fv(d[1]); glVertex2f(0.9f, -0.9f);
    glTexCoord3fv(d[2]); glVertex2f(0.9f, 0.9f);
    glTexCoord3fv(d[3]); glVertex2f(-0.9f, 0.9f);
    glEnd();
}

/* A unit sphere of quad strips with normals. */
static void sphere(int slices, int stacks)
{
    int i, j;
    for (j = 0; j < stacks; j++) {
        float p0 = PI_F * ((float)j / stacks - 0.5f);
        float p1 = PI_F * ((float)(j + 1) / stacks - 0.5f);
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            float a = 2.0f * PI_F * (float)i / slices;
            float x0 = cosf(p0) * cosf(a), y0 = sinf(p0), z0 = cosf(p0) * sinf(a);
            float x1 = cosf(p1) * cosf(a), y1 = sinf(p1), z1 = cosf(p1) * sinf(a);
            glNormal3f(x1, y1, z1); glVertex3f(x1, y1, z1);
            glNormal3f(x0, y0, z0); glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
}

static void gen(GLenum mode)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, (GLint)mode);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
}

static void no_gen(void)
{
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
}

/* A sphere in perspective, turned by `angle` about (1, 1, 0). */
static void sphere_cell(int c, float angle)
{
    cell(c);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(0.0f, 0.0f, -3.2f);
    glRotatef(angle, 1.0f, 1.0f, 0.0f);
    sphere(24, 16);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(300, 300);
    static const float sweeps[4][4][3] = {
        {{1, -0.3f, -1}, {-1, -0.3f, -1}, {-1, 0.4f, 1}, {1, 0.4f, 1}},
        {{0.5f, 1, -0.2f}, {-0.6f, 1, 0.3f}, {-0.8f, -1, 0.5f}, {0.7f, -1, -0.4f}},
        {{1, 1, 1}, {-1, 1, 1}, {-1, -1, 1}, {1, -1, 1}},
        {{0.2f, 0.9f, -1}, {1, 0.1f, 0.3f}, {0.1f, -1, 0.8f}, {-1, 0.2f, -0.5f}},
    };
    static const GLubyte white[4] = {255, 255, 255, 255};
    GLuint tex[4];
    GLint v[4];
    int c = 0, f;

    glClearColor(0.15f, 0.15f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    upload(0);
    filter(GL_NEAREST, GL_NEAREST);
    wrap(GL_CLAMP_TO_EDGE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

    /* Rows 0 and 1: each face, past its edges, nearest then linear. */
    for (f = 0; f < 6; f++) {
        cell(c++);
        face_quad(f, 1.3f);
    }
    filter(GL_LINEAR, GL_LINEAR);
    for (f = 0; f < 6; f++) {
        cell(c++);
        face_quad(f, 1.3f);
    }

    /* Row 2: sweeps across faces, linear and nearest; linear with clamp and
     * repeat (each face wraps alone). */
    for (f = 0; f < 2; f++) {
        cell(c++);
        sweep(sweeps[f]);
    }
    filter(GL_NEAREST, GL_NEAREST);
    cell(c++);
    sweep(sweeps[2]);
    cell(c++);
    sweep(sweeps[3]);
    filter(GL_LINEAR, GL_LINEAR);
    wrap(GL_CLAMP);
    cell(c++);
    face_quad(4, 1.0f);
    wrap(GL_REPEAT);
    cell(c++);
    face_quad(2, 1.0f);
    wrap(GL_CLAMP_TO_EDGE);

    /* Row 3: spheres with normal-map and reflection-map texgen. */
    gen(GL_NORMAL_MAP);
    filter(GL_NEAREST, GL_NEAREST);
    sphere_cell(c++, 0.0f);
    filter(GL_LINEAR, GL_LINEAR);
    sphere_cell(c++, 40.0f);
    gen(GL_REFLECTION_MAP);
    filter(GL_NEAREST, GL_NEAREST);
    sphere_cell(c++, 0.0f);
    filter(GL_LINEAR, GL_LINEAR);
    sphere_cell(c++, 40.0f);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_TEXTURE);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    sphere_cell(c++, 70.0f);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glDisable(GL_NORMALIZE);
    /* S and T from the normal, R from the reflection. */
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    sphere_cell(c++, 20.0f);
    no_gen();

    /* Row 4: a mipmapped cube map on floors receding to the horizon. */
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[1]);
    upload(1);
    wrap(GL_CLAMP_TO_EDGE);
    {
        static const GLenum filters[3] = {GL_LINEAR_MIPMAP_LINEAR, GL_NEAREST_MIPMAP_NEAREST,
                                          GL_LINEAR_MIPMAP_NEAREST};
        for (f = 0; f < 3; f++) {
            filter(filters[f], GL_LINEAR);
            glViewport(f * 100, 50, 100, 50);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glFrustum(-0.5, 0.5, -0.35, 0.35, 0.5, 100.0);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            glBegin(GL_QUADS);
            glTexCoord3f(-1, -1, 1); glVertex3f(-2.0f, -0.5f, -0.6f);
            glTexCoord3f(1, -1, 1); glVertex3f(2.0f, -0.5f, -0.6f);
            glTexCoord3f(1, 1, -1); glVertex3f(2.0f, -0.5f, -60.0f);
            glTexCoord3f(-1, 1, -1); glVertex3f(-2.0f, -0.5f, -60.0f);
            glEnd();
        }
    }
    c = 30;

    /* Row 5: a face's sub-image and a copy of the framebuffer into a face; an
     * incomplete cube map (a face missing: the unit is off); the cube map wins
     * over 2D. */
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    filter(GL_NEAREST, GL_NEAREST);
    {
        GLubyte box[4 * 3 * 4];
        int i;
        for (i = 0; i < 12; i++) {
            box[4 * i] = 255;
            box[4 * i + 1] = (GLubyte)(i * 20);
            box[4 * i + 2] = 0;
            box[4 * i + 3] = 255;
        }
        glTexSubImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, 2, 3, 4, 3, GL_RGBA, GL_UNSIGNED_BYTE,
                        box);
        cell(c++);
        face_quad(3, 1.0f);
        glCopyTexSubImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_Z, 0, 1, 2, 60, 255, 5, 4);
        cell(c++);
        face_quad(4, 1.0f);
        glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, 110, 260, 8, 8, 0);
        cell(c++);
        face_quad(5, 1.0f);
    }
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[2]);
    for (f = 0; f < 5; f++) {
        fill(f, N, 0);
        glTexImage2D(faces[f], 0, GL_RGBA, N, N, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    }
    filter(GL_NEAREST, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(0.9f, 0.6f, 0.3f);
    cell(c++);
    face_quad(0, 1.0f);
    /* The sixth face of another size: still incomplete. */
    fill(5, 4, 0);
    glTexImage2D(faces[5], 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    cell(c++);
    face_quad(0, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex[0]);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    cell(c++);
    face_quad(1, 1.0f);
    glDisable(GL_TEXTURE_2D);
    ct_check("drawn");

    /* Queries. */
    glGetIntegerv(GL_TEXTURE_BINDING_CUBE_MAP, &v[0]);
    glGetIntegerv(GL_MAX_CUBE_MAP_TEXTURE_SIZE, &v[1]);
    printf("binding %s, max size %d, enabled %d\n", v[0] == (GLint)tex[0] ? "tex[0]" : "other",
           v[1], (int)glIsEnabled(GL_TEXTURE_CUBE_MAP));
    for (f = 0; f < 6; f++) {
        glGetTexLevelParameteriv(faces[f], 0, GL_TEXTURE_WIDTH, &v[0]);
        glGetTexLevelParameteriv(faces[f], 0, GL_TEXTURE_HEIGHT, &v[1]);
        glGetTexLevelParameteriv(faces[f], 0, GL_TEXTURE_INTERNAL_FORMAT, &v[2]);
        glGetTexLevelParameteriv(faces[f], 1, GL_TEXTURE_WIDTH, &v[3]);
        printf("face %d: %dx%d 0x%x, level 1 width %d\n", f, v[0], v[1], v[2], v[3]);
    }
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_R, &v[0]);
    glGetTexParameteriv(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, &v[1]);
    printf("wrap r 0x%x, min filter 0x%x\n", v[0], v[1]);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, &v[0]);
    glGetTexGeniv(GL_R, GL_TEXTURE_GEN_MODE, &v[1]);
    printf("texgen s 0x%x, r 0x%x\n", v[0], v[1]);
    {
        GLubyte back[N * N * 4];
        int i;
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        printf("-Y row 3:");
        for (i = 0; i < N * 4; i++)
            printf(" %d", back[3 * N * 4 + i]);
        printf("\n");
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, GL_RGB, GL_UNSIGNED_BYTE, back);
        printf("-Z row 0:");
        for (i = 0; i < N * 3; i++)
            printf(" %d", back[i]);
        printf("\n");
    }
    ct_check("queries");

    /* Proxies. */
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v[0]);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v[1]);
    glTexImage2D(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, 32768, 32768, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v[2]);
    printf("proxy 64x64: width %d, 64x32: width %d, too large: width %d\n", v[0], v[1], v[2]);
    ct_check("proxies");

    /* Errors. */
    glTexImage2D(faces[2], 0, GL_RGBA, 8, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_check("a face that is not square");
    glTexImage2D(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_check("glTexImage2D of GL_TEXTURE_CUBE_MAP");
    glBindTexture(GL_TEXTURE_CUBE_MAP_POSITIVE_X, tex[0]);
    ct_check("binding a face");
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    ct_check("binding a cube map to GL_TEXTURE_2D");
    glTexParameteri(GL_TEXTURE_CUBE_MAP_NEGATIVE_X, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    ct_check("glTexParameter of a face");
    glCopyTexImage2D(faces[1], 0, GL_RGBA, 0, 0, 8, 6, 0);
    ct_check("copying a face that is not square");
    glTexSubImage2D(faces[0], 0, 4, 4, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    ct_check("a face's sub-image outside");
    glTexImage1D(faces[0], 0, GL_RGBA, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    ct_check("glTexImage1D of a face");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_NORMAL_MAP);
    ct_check("GL_NORMAL_MAP for Q");
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    ct_check("GL_REFLECTION_MAP for Q");
    glGetTexLevelParameteriv(GL_TEXTURE_CUBE_MAP, 0, GL_TEXTURE_WIDTH, &v[0]);
    ct_check("glGetTexLevelParameter of GL_TEXTURE_CUBE_MAP");
    glGetTexImage(GL_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    ct_check("glGetTexImage of GL_TEXTURE_CUBE_MAP");
    glGetTexImage(GL_PROXY_TEXTURE_CUBE_MAP, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    ct_check("glGetTexImage of the proxy");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
