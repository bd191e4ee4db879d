/* light_attenuation: 1 / (k_c + k_l d + k_q d^2) with d the eye-space
 * distance from the vertex to a positional light. Panels (3 x 2, top left
 * first): k_c = 2.5 alone; k_l = 0.8 alone; k_q = 0.5 alone; all three
 * (0.3, 0.3, 0.2); a directional light with k_q = 1 (attenuation applies to
 * positional lights only, so it is unattenuated); and a positional light
 * given with w = 2 (position (0.6, 2, 1.6, 2), i.e. the point (0.3, 1, 0.8))
 * with k_l = 0.8. Each panel: a finely tessellated floor and a sphere,
 * ambient light 0.3 (attenuated too), diffuse 1.6, specular 1. */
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

static void scene(float kc, float kl, float kq, float w)
{
    glTranslatef(0.0f, -0.6f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.3f * (w == 0.0f ? 1.0f : w),
           1.0f * (w == 0.0f ? 1.0f : w), 0.8f * (w == 0.0f ? 1.0f : w), w);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, kq);
    floor_plane(5.0f, 5.0f, 50, 50);
    glTranslatef(-0.6f, 0.5f, -0.4f);
    sphere(0.5f, 32, 24);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.6f, 1.6f, 1.6f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.4f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.6f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);

    panel(0, 120, 106, 120);
    scene(2.5f, 0.0f, 0.0f, 1.0f);
    panel(106, 120, 107, 120);
    scene(0.0f, 0.8f, 0.0f, 1.0f);
    panel(213, 120, 107, 120);
    scene(0.0f, 0.0f, 0.5f, 1.0f);
    panel(0, 0, 106, 120);
    scene(0.3f, 0.3f, 0.2f, 1.0f);
    panel(106, 0, 107, 120);
    scene(0.0f, 0.0f, 1.0f, 0.0f);
    panel(213, 0, 107, 120);
    scene(0.0f, 0.8f, 0.0f, 2.0f);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
