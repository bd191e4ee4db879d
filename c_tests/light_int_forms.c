/* light_int_forms: the integer forms glLightiv, glLighti, glMaterialiv,
 * glMateriali, glLightModeliv and glLightModeli. Colours given as integers
 * map linearly (INT_MAX is 1.0, INT_MAX / 2 is about 0.5); positions,
 * directions, exponents, cutoffs and shininess convert as numbers. Left:
 * a scene set up with the float forms; right: the same values through the
 * integer forms (the images match). Then glGetLightiv/glGetMaterialiv
 * read back values that convert exactly. */
#include "common.h"

#define W 320
#define H 240
#define PI_F 3.14159265358979f

/* A sphere of radius r at the origin, unit normals, CCW seen from outside. */
static inline void sphere(float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        float p0 = -PI_F / 2 + PI_F * i / stacks;
        float p1 = -PI_F / 2 + PI_F * (i + 1) / stacks;
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float t = 2 * PI_F * j / slices;
            float x1 = cosf(p1) * sinf(t), y1 = sinf(p1), z1 = cosf(p1) * cosf(t);
            float x0 = cosf(p0) * sinf(t), y0 = sinf(p0), z0 = cosf(p0) * cosf(t);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

/* A w x h rectangle in z = 0 centred on the origin, facing +z, n x m quads. */
static inline void plane(float w, float h, int n, int m)
{
    int i, j;
    for (i = 0; i < m; i++) {
        float y0 = -h / 2 + h * i / m, y1 = -h / 2 + h * (i + 1) / m;
        glBegin(GL_QUAD_STRIP);
        glNormal3f(0.0f, 0.0f, 1.0f);
        for (j = 0; j <= n; j++) {
            float x = -w / 2 + w * j / n;
            glVertex3f(x, y1, 0.0f);
            glVertex3f(x, y0, 0.0f);
        }
        glEnd();
    }
}

/* The plane above turned into a floor (y = 0, facing +y). */
static inline void floor_plane(float w, float d, int n, int m)
{
    glPushMatrix();
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    plane(w, d, n, m);
    glPopMatrix();
}

/* Viewport and a perspective projection of the same aspect for one panel;
 * the modelview is left at identity (the eye). */
static inline void panel(int x, int y, int w, int h)
{
    float a = (float)w / (float)h;
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * a, 0.5 * a, -0.5, 0.5, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static inline void light4(GLenum light, GLenum pname, float a, float b, float c, float d)
{
    float v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glLightfv(light, pname, v);
}

static inline void mat4(GLenum face, GLenum pname, float a, float b, float c, float d)
{
    float v[4];
    v[0] = a; v[1] = b; v[2] = c; v[3] = d;
    glMaterialfv(face, pname, v);
}

static inline void model_ambient(float r, float g, float b)
{
    float v[4];
    v[0] = r; v[1] = g; v[2] = b; v[3] = 1.0f;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, v);
}

/* Clears colour and depth, depth test and lighting on. */
static inline void start(void)
{
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
}

#define IMAX 2147483647

static void float_setup(void)
{
    float amb[4] = { 0.0f, 0.0f, 0.0f, 1.0f };
    float diff[4] = { 1.0f, 0.5f, 0.25f, 1.0f };
    float spec[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    float pos[4] = { 0.0f, 2.0f, 0.0f, 1.0f };
    float dir[3] = { 0.0f, -1.0f, 0.0f };
    float mamb[4] = { 0.25f, 0.25f, 0.5f, 1.0f };
    float mdiff[4] = { 0.5f, 1.0f, 0.5f, 1.0f };
    float mspec[4] = { 0.5f, 0.5f, 0.5f, 1.0f };
    float model[4] = { 0.25f, 0.25f, 0.25f, 1.0f };
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diff);
    glLightfv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 50.0f);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 3.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, mamb);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, mdiff);
    glMaterialfv(GL_FRONT, GL_SPECULAR, mspec);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 1.0f);
}

static void int_setup(void)
{
    GLint amb[4] = { 0, 0, 0, IMAX };
    GLint diff[4] = { IMAX, IMAX / 2, IMAX / 4, IMAX };
    GLint spec[4] = { IMAX, IMAX, IMAX, IMAX };
    GLint pos[4] = { 0, 2, 0, 1 };
    GLint dir[3] = { 0, -1, 0 };
    GLint mamb[4] = { IMAX / 4, IMAX / 4, IMAX / 2, IMAX };
    GLint mdiff[4] = { IMAX / 2, IMAX, IMAX / 2, IMAX };
    GLint mspec[4] = { IMAX / 2, IMAX / 2, IMAX / 2, IMAX };
    GLint model[4] = { IMAX / 4, IMAX / 4, IMAX / 4, IMAX };
    GLint one = 1;
    glLightiv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightiv(GL_LIGHT0, GL_DIFFUSE, diff);
    glLightiv(GL_LIGHT0, GL_SPECULAR, spec);
    glLightiv(GL_LIGHT0, GL_POSITION, pos);
    glLightiv(GL_LIGHT0, GL_SPOT_DIRECTION, dir);
    glLighti(GL_LIGHT0, GL_SPOT_CUTOFF, 50);
    glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 3);
    glLighti(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0);
    glMaterialiv(GL_FRONT, GL_AMBIENT, mamb);
    glMaterialiv(GL_FRONT, GL_DIFFUSE, mdiff);
    glMaterialiv(GL_FRONT, GL_SPECULAR, mspec);
    glMateriali(GL_FRONT, GL_SHININESS, 25);
    glLightModeliv(GL_LIGHT_MODEL_AMBIENT, model);
    glLightModeliv(GL_LIGHT_MODEL_LOCAL_VIEWER, &one);
}

static void scene(void)
{
    glTranslatef(0.0f, -0.5f, -3.5f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    floor_plane(3.0f, 3.0f, 40, 40);
    glTranslatef(0.0f, 0.5f, 0.0f);
    sphere(0.5f, 32, 24);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    GLint iv[4];

    start();
    glEnable(GL_LIGHT0);

    panel(0, 0, 160, 240);
    glTranslatef(0.0f, -0.5f, -3.5f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    float_setup();
    glLoadIdentity();
    scene();

    panel(160, 0, 160, 240);
    glTranslatef(0.0f, -0.5f, -3.5f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    int_setup();
    glLoadIdentity();
    scene();

    /* Integer readback of values that convert exactly. */
    glLighti(GL_LIGHT1, GL_SPOT_CUTOFF, 45);
    glLighti(GL_LIGHT1, GL_SPOT_EXPONENT, 7);
    glLoadIdentity();
    {
        GLint p[4] = { 3, -4, 5, 1 };
        glLightiv(GL_LIGHT1, GL_POSITION, p);
    }
    glGetLightiv(GL_LIGHT1, GL_SPOT_CUTOFF, iv);
    ct_print_ints("light1 cutoff", iv, 1);
    glGetLightiv(GL_LIGHT1, GL_SPOT_EXPONENT, iv);
    ct_print_ints("light1 exponent", iv, 1);
    glGetLightiv(GL_LIGHT1, GL_POSITION, iv);
    ct_print_ints("light1 position", iv, 4);
    glGetLightiv(GL_LIGHT0, GL_SPECULAR, iv);
    ct_print_ints("light0 specular", iv, 4);
    glGetLightiv(GL_LIGHT1, GL_DIFFUSE, iv);
    ct_print_ints("light1 diffuse", iv, 4);
    glMateriali(GL_BACK, GL_SHININESS, 100);
    glGetMaterialiv(GL_BACK, GL_SHININESS, iv);
    ct_print_ints("back shininess", iv, 1);
    {
        float c[4] = { 1.0f, 0.0f, 0.25f, 1.0f };
        glMaterialfv(GL_BACK, GL_EMISSION, c);
    }
    glGetMaterialiv(GL_BACK, GL_EMISSION, iv);
    ct_print_ints("back emission", iv, 4);
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, iv);
    ct_print_ints("local viewer", iv, 1);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
