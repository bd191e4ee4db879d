/* light_eight: all eight lights at once (GL_MAX_LIGHTS is at least 8), each
 * a different colour and kind: directional, positional, attenuated and
 * spot, with ambient, diffuse and specular parts. A sphere and a floor,
 * then (right half) the same with lights 2, 5 and 7 disabled. */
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

static const float colours[8][3] = {
    { 0.8f, 0.1f, 0.1f }, { 0.1f, 0.7f, 0.1f }, { 0.1f, 0.2f, 0.9f }, { 0.6f, 0.6f, 0.0f },
    { 0.0f, 0.5f, 0.6f }, { 0.6f, 0.0f, 0.6f }, { 0.5f, 0.3f, 0.1f }, { 0.3f, 0.3f, 0.3f },
};

static void lights(void)
{
    int i;
    for (i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a = 2 * PI_F * i / 8;
        const float *c = colours[i];
        light4(l, GL_AMBIENT, 0.05f * c[0], 0.05f * c[1], 0.05f * c[2], 1.0f);
        light4(l, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
        light4(l, GL_SPECULAR, 0.5f + 0.5f * c[0], 0.5f + 0.5f * c[1], 0.5f + 0.5f * c[2], 1.0f);
        if (i % 4 == 0) {
            light4(l, GL_POSITION, cosf(a), 1.0f, sinf(a), 0.0f);
        } else {
            light4(l, GL_POSITION, 2.0f * cosf(a), 1.0f + 0.2f * i, 2.0f * sinf(a), 1.0f);
            if (i % 4 == 2) {
                glLightf(l, GL_LINEAR_ATTENUATION, 0.2f);
                glLightf(l, GL_QUADRATIC_ATTENUATION, 0.1f);
            }
            if (i % 4 == 3) {
                float d[3];
                d[0] = -cosf(a); d[1] = -1.0f; d[2] = -sinf(a);
                glLightfv(l, GL_SPOT_DIRECTION, d);
                glLightf(l, GL_SPOT_CUTOFF, 40.0f);
                glLightf(l, GL_SPOT_EXPONENT, 5.0f);
            }
        }
        glEnable(l);
    }
}

static void objects(void)
{
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    floor_plane(5.0f, 5.0f, 50, 50);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glTranslatef(0.0f, 0.7f, 0.0f);
    sphere(0.7f, 40, 30);
}

static void scene(void)
{
    glTranslatef(0.0f, -0.6f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    lights();
    objects();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    GLint max_lights = 0;

    start();
    model_ambient(0.05f, 0.05f, 0.05f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    panel(0, 0, 160, 240);
    scene();
    panel(160, 0, 160, 240);
    glDisable(GL_LIGHT2);
    glDisable(GL_LIGHT5);
    glDisable(GL_LIGHT7);
    glTranslatef(0.0f, -0.6f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    objects();

    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    printf("GL_MAX_LIGHTS >= 8: %s\n", max_lights >= 8 ? "yes" : "no");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
