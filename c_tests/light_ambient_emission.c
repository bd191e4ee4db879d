/* light_ambient_emission: the scene colour e_cm + a_cm * a_cs (emission plus
 * material ambient times GL_LIGHT_MODEL_AMBIENT) and the lights' ambient
 * terms. Panels (3 x 2, top left first): lighting on with no light enabled
 * (global ambient only, flat discs of colour); a coloured global ambient
 * (0.1, 0.3, 0.6) plus one light; emission only (global ambient 0, the light
 * disabled) with emission (0.3, 0.1, 0.5); emission plus everything;
 * emission above 1 and a negative light ambient (clamped after the sum);
 * a light's ambient term (0.4, 0.2, 0) which also reaches the side facing
 * away from the light, with an attenuated positional light so the ambient
 * term is attenuated too. Alpha is the material diffuse alpha. */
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

static void scene(void)
{
    glTranslatef(0.0f, -0.3f, -3.5f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    floor_plane(3.0f, 3.0f, 24, 24);
    glTranslatef(0.0f, 0.8f, 0.0f);
    sphere(0.8f, 32, 24);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    float px[4];

    start();
    mat4(GL_FRONT, GL_AMBIENT, 0.8f, 0.6f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);

    /* Lighting on, no lights: emission + ambient * global ambient. */
    panel(0, 120, 106, 120);
    model_ambient(0.5f, 0.5f, 0.5f);
    scene();

    panel(106, 120, 107, 120);
    model_ambient(0.1f, 0.3f, 0.6f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 1.0f, 0.0f);
    scene();

    panel(213, 120, 107, 120);
    glDisable(GL_LIGHT0);
    model_ambient(0.0f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.3f, 0.1f, 0.5f, 1.0f);
    scene();

    panel(0, 0, 106, 120);
    glEnable(GL_LIGHT0);
    model_ambient(0.2f, 0.2f, 0.2f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    scene();

    panel(106, 0, 107, 120);
    mat4(GL_FRONT, GL_EMISSION, 1.5f, -0.2f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, -0.3f, 0.2f, -0.5f, 1.0f);
    scene();

    panel(213, 0, 107, 120);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 0.25f);
    model_ambient(0.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.4f, 0.2f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.5f, 2.0f, -2.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    scene();

    /* The alpha channel holds the diffuse alpha (0.25) on the last sphere. */
    glReadPixels(266, 60, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("alpha: %s\n", px[3] > 0.24f && px[3] < 0.26f ? "0.25" : "other");

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
