/* light_spot: spotlights on a finely tessellated wall (100 x 75 quads per
 * panel) so the cone edge shows. A point is lit when the cosine between the
 * spot axis and the light-to-point direction is above cos(cutoff); the spot
 * factor is that cosine to the power of the exponent. Panels (4 x 2, top
 * left first): cutoff 30 exp 0; cutoff 15 exp 0; cutoff 45 exp 10; cutoff 60
 * exp 100; cutoff 90 exp 10 with the light close and grazing; cutoff 180
 * (the exponent 100 is ignored) with a sphere; an unnormalized spot
 * direction (0.5, -1, -8) set under a rotated modelview, cutoff 25 exp 20,
 * with a sphere; cutoff 90 exp 128. */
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

static void spot(float cutoff, float exponent, float x, float y, float z,
                 float dx, float dy, float dz)
{
    light4(GL_LIGHT0, GL_POSITION, x, y, z, 1.0f);
    {
        float d[3];
        d[0] = dx; d[1] = dy; d[2] = dz;
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
}

static void wall(void)
{
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -3.0f);
    plane(3.2f, 2.4f, 100, 75);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.05f, 0.05f, 0.05f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.9f, 0.7f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    panel(0, 120, 80, 120);
    spot(30.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f, -1.0f);
    wall();

    panel(80, 120, 80, 120);
    spot(15.0f, 0.0f, -0.5f, 0.5f, -0.5f, 0.3f, -0.2f, -1.0f);
    wall();

    panel(160, 120, 80, 120);
    spot(45.0f, 10.0f, 0.0f, 0.0f, -1.5f, 0.2f, 0.1f, -1.0f);
    wall();

    panel(240, 120, 80, 120);
    spot(60.0f, 100.0f, 0.0f, 0.0f, -2.0f, -0.1f, 0.0f, -1.0f);
    wall();

    panel(0, 0, 80, 120);
    spot(90.0f, 10.0f, -1.2f, 0.0f, -2.9f, 1.0f, 0.0f, -0.1f);
    wall();

    panel(80, 0, 80, 120);
    spot(180.0f, 100.0f, 0.0f, 1.0f, 0.0f, 0.0f, -2.0f, -8.0f);
    wall();
    glPushMatrix();
    glTranslatef(0.3f, -0.3f, -2.4f);
    sphere(0.4f, 32, 24);
    glPopMatrix();

    panel(160, 0, 80, 120);
    glPushMatrix();
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    spot(25.0f, 20.0f, -0.5f, 0.8f, 0.0f, 0.5f, -1.0f, -8.0f);
    glPopMatrix();
    wall();
    glPushMatrix();
    glTranslatef(0.2f, -0.2f, -2.4f);
    sphere(0.4f, 32, 24);
    glPopMatrix();

    panel(240, 0, 80, 120);
    spot(90.0f, 128.0f, 0.3f, -0.2f, -1.0f, -0.2f, 0.1f, -1.0f);
    wall();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
