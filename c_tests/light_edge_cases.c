/* light_edge_cases: corner cases of the lighting equation. Panels (3 x 2,
 * top left first): a spotlight with cutoff 90 over a floor, so a row of
 * floor vertices lies exactly 90 degrees off the axis (not lit: the cosine
 * must be above cos 90 = 0; the floor is given in eye coordinates so the
 * cosine there is exactly 0); the same with a wall and a column of
 * vertices exactly 90 degrees off a spot axis along +x; a zero normal with
 * GL_NORMALIZE on; a positional light given with w = -1; a spotlight with
 * cutoff 45 whose cone edge passes exactly through a column of vertices;
 * normals pointing away from a light with shininess 128 and a large
 * specular (no specular where n.L <= 0). */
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

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.1f, 0.1f, 0.1f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.6f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    /* Cutoff 90: the light at (0, 0.5, -3) points along -z; the floor
     * y = -0.6 is given in eye coordinates, and its vertices at z = -3 are
     * exactly 90 degrees off the axis. */
    panel(0, 120, 106, 120);
    {
        float d[3] = { 0.0f, 0.0f, -1.0f };
        int i, j;
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.5f, -3.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
        for (i = 0; i < 8; i++) {
            float z0 = -1.5f - 0.5f * i, z1 = -2.0f - 0.5f * i;
            glBegin(GL_QUAD_STRIP);
            glNormal3f(0.0f, 1.0f, 0.0f);
            for (j = 0; j <= 8; j++) {
                float x = -2.0f + 0.5f * j;
                glVertex3f(x, -0.6f, z1);
                glVertex3f(x, -0.6f, z0);
            }
            glEnd();
        }
    }

    /* Cutoff 90 along +x from (0, 0, -2): the wall's vertex column x = 0 at
     * z = -3 is exactly 90 degrees off the axis. */
    panel(106, 120, 107, 120);
    {
        float d[3] = { 1.0f, 0.0f, 0.0f };
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, -2.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glTranslatef(0.0f, 0.0f, -3.0f);
    plane(3.0f, 2.0f, 8, 4);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);

    /* Zero normals with GL_NORMALIZE. */
    panel(213, 120, 107, 120);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_NORMALIZE);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 0.0f);
    glVertex3f(-1.0f, -0.2f, 0.0f);
    glVertex3f(0.0f, -0.2f, 0.0f);
    glVertex3f(0.0f, 0.8f, 0.0f);
    glVertex3f(-1.0f, 0.8f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.1f, -0.2f, 0.0f);
    glNormal3f(0.0f, 0.0f, 0.0f);
    glVertex3f(1.1f, -0.2f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(1.1f, 0.8f, 0.0f);
    glVertex3f(0.1f, 0.8f, 0.0f);
    glEnd();
    glDisable(GL_NORMALIZE);

    /* w = -1: (-1.5, -1, 1, -1) is the point (1.5, 1, -1). */
    panel(0, 0, 106, 120);
    light4(GL_LIGHT0, GL_POSITION, -1.5f, -1.0f, 1.0f, -1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(0.9f, 24, 18);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);

    /* Cutoff 45 with the cone edge through the vertex column x = 1 of a wall
     * 1 unit in front of the light. */
    panel(106, 0, 107, 120);
    {
        float d[3] = { 0.0f, 0.0f, -1.0f };
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, -2.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    }
    glTranslatef(0.0f, 0.0f, -3.0f);
    plane(3.0f, 2.0f, 6, 4);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);

    /* Facing away from the light. */
    panel(213, 0, 107, 120);
    light4(GL_LIGHT0, GL_SPECULAR, 4.0f, 4.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, -1.0f, 0.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
    sphere(0.9f, 24, 18);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
