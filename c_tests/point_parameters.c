/* point_parameters: GL 1.4 point parameters (ARB/EXT_point_parameters).
 * Rows of points under a perspective projection, each at its own eye depth:
 * distance attenuation (quadratic, linear, constant), the derived size clamped
 * by GL_POINT_SIZE_MIN / MAX (also a minimum above the maximum), glPointSize
 * clamped by them without attenuation, the fade threshold (Mesa fades nothing
 * without multisampling) under blending, points off the axis (the distance is
 * |z_eye|), a rotated and translated modelview, w != 1, lit points, vertex
 * arrays, unfilled polygons drawn as points, a display list (whose
 * glPointParameteriv keeps only its first value, as Mesa's compiler does), and
 * glPushAttrib(GL_POINT_BIT). Prints the queried values, the errors in order
 * and each row's sample count (occlusion queries). */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 256
#define H 256

static GLuint query;

static void print_state(const char *what)
{
    GLfloat f[3], min, max, threshold;
    glGetFloatv(GL_POINT_SIZE_MIN, &min);
    glGetFloatv(GL_POINT_SIZE_MAX, &max);
    glGetFloatv(GL_POINT_FADE_THRESHOLD_SIZE, &threshold);
    glGetFloatv(GL_POINT_DISTANCE_ATTENUATION, f);
    printf("%s: min %.4f max %.4f threshold %.4f attenuation %.4f %.4f %.4f\n", what, min,
           max, threshold, f[0], f[1], f[2]);
}

/* A point at screen fraction (sx, sy) of the frustum below, at eye depth z. */
static void at(float sx, float sy, float z)
{
    glVertex3f(sx * -z, sy * -z, z);
}

/* A row of 12 points at row sy, eye depths from -1.1 to -12.1. */
static void row(float sy)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        glColor4f(0.3f + i / 16.0f, 1.0f - i / 14.0f, 0.4f + (i % 3) / 5.0f, 0.6f);
        at(-0.9f + i * 0.155f, sy, -1.1f - i);
    }
    glEnd();
}

static void counted_row(const char *what, float sy)
{
    GLuint n = 0;
    glBeginQuery(GL_SAMPLES_PASSED, query);
    row(sy);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
    printf("%s: %u samples\n", what, n);
}

static void set_attenuation(float a, float b, float c)
{
    GLfloat v[3];
    v[0] = a;
    v[1] = b;
    v[2] = c;
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, v);
}

static void error_cases(void)
{
    GLint iv[3] = {4, 5, 6}, i3[3];
    GLboolean bv[3];
    GLdouble dv[3];

    print_state("defaults");
    glGetIntegerv(GL_POINT_SIZE_MAX, i3);
    printf("GL_POINT_SIZE_MAX as integer %d\n", i3[0]);
    glPointParameterf(GL_POINT_SIZE_MIN, -1.0f);
    ct_errors("GL_POINT_SIZE_MIN -1");
    glPointParameterf(GL_POINT_SIZE_MAX, -0.5f);
    ct_errors("GL_POINT_SIZE_MAX -0.5");
    glPointParameteri(GL_POINT_FADE_THRESHOLD_SIZE, -2);
    ct_errors("GL_POINT_FADE_THRESHOLD_SIZE -2");
    glPointParameterf(GL_POINT_SIZE, 2.0f);
    ct_errors("glPointParameterf(GL_POINT_SIZE)");
    glPointParameteri(GL_LINE_WIDTH, 2);
    ct_errors("glPointParameteri(GL_LINE_WIDTH)");
    glBegin(GL_POINTS);
    glPointParameterf(GL_POINT_SIZE_MIN, 2.0f);
    glEnd();
    ct_errors("glPointParameterf inside glBegin");
    print_state("after the errors");
    /* The scalar forms of GL_POINT_DISTANCE_ATTENUATION set (v, 0, 0). */
    glPointParameterf(GL_POINT_DISTANCE_ATTENUATION, 2.0f);
    ct_errors("glPointParameterf(GL_POINT_DISTANCE_ATTENUATION)");
    print_state("attenuation from glPointParameterf");
    glPointParameteri(GL_POINT_DISTANCE_ATTENUATION, 3);
    print_state("attenuation from glPointParameteri");
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, iv);
    print_state("attenuation from glPointParameteriv");
    glGetIntegerv(GL_POINT_DISTANCE_ATTENUATION, i3);
    glGetBooleanv(GL_POINT_DISTANCE_ATTENUATION, bv);
    glGetDoublev(GL_POINT_DISTANCE_ATTENUATION, dv);
    printf("as integers %d %d %d, booleans %d %d %d, doubles %.4f %.4f %.4f\n", i3[0], i3[1],
           i3[2], bv[0], bv[1], bv[2], dv[0], dv[1], dv[2]);
    glPointParameteri(GL_POINT_SIZE_MIN, 3);
    glPointParameterf(GL_POINT_SIZE_MAX, 2.5f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 0.0f);
    ct_errors("zero threshold, minimum above maximum");
    print_state("set");
    glGetIntegerv(GL_POINT_SIZE_MAX, i3);
    printf("GL_POINT_SIZE_MAX 2.5 as integer %d\n", i3[0]);
    glPointParameterf(GL_POINT_SIZE_MAX, 1.0e6f);
    print_state("a maximum beyond the largest point");

    /* glPushAttrib(GL_POINT_BIT) keeps all of them; GL_ENABLE_BIT none. */
    glPushAttrib(GL_POINT_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 5.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 7.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 3.0f);
    set_attenuation(7.0f, 8.0f, 9.0f);
    print_state("pushed, then changed");
    glPopAttrib();
    print_state("popped");
    glPushAttrib(GL_ENABLE_BIT);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPopAttrib();
    print_state("GL_ENABLE_BIT popped");
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);
    set_attenuation(1.0f, 0.0f, 0.0f);
}

static void display_lists(void)
{
    GLuint list = glGenLists(1);
    GLint iv[3] = {4, 5, 6};
    GLfloat fv[3] = {0.0f, 0.0f, 1.0f};

    glNewList(list, GL_COMPILE);
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, iv);
    glPointParameterf(GL_POINT_SIZE_MIN, -3.0f);
    glEndList();
    ct_errors("compiling glPointParameter");
    print_state("after compiling");
    glCallList(list);
    ct_errors("calling it");
    print_state("after calling it");
    glNewList(list, GL_COMPILE_AND_EXECUTE);
    glPointParameteriv(GL_POINT_DISTANCE_ATTENUATION, iv);
    glEndList();
    print_state("after GL_COMPILE_AND_EXECUTE");
    glNewList(list, GL_COMPILE);
    glPointSize(20.0f);
    glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, fv);
    glPointParameterf(GL_POINT_SIZE_MAX, 9.0f);
    row(-0.85f);
    glEndList();
    set_attenuation(1.0f, 0.0f, 0.0f);
    glCallList(list);
    print_state("after the list's row");
    glDeleteLists(list, 1);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
    set_attenuation(1.0f, 0.0f, 0.0f);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    static GLfloat positions[12 * 3], colors[12 * 4];
    GLfloat light[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    int i;

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGenQueries(1, &query);
    error_cases();
    glViewport(0, 0, W, H);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 30);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glPointSize(24.0f);
    counted_row("size 24, no attenuation", 0.9f);
    set_attenuation(0.0f, 0.0f, 1.0f);
    counted_row("quadratic attenuation", 0.75f);
    set_attenuation(0.0f, 1.0f, 0.0f);
    counted_row("linear attenuation", 0.6f);
    set_attenuation(0.25f, 0.0f, 0.0f);
    counted_row("constant attenuation 0.25", 0.45f);
    set_attenuation(1.0f, 0.1f, 0.05f);
    glPointParameterf(GL_POINT_SIZE_MIN, 4.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 12.0f);
    counted_row("attenuated within [4, 12]", 0.3f);
    glPointParameterf(GL_POINT_SIZE_MIN, 9.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 5.0f);
    counted_row("attenuated, minimum 9 above maximum 5", 0.15f);
    set_attenuation(1.0f, 0.0f, 0.0f);
    counted_row("no attenuation, minimum 9 above maximum 5", 0.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);
    glPointParameterf(GL_POINT_SIZE_MAX, 6.5f);
    counted_row("no attenuation, maximum 6.5", -0.12f);
    glPointParameterf(GL_POINT_SIZE_MAX, 255.0f);
    glPointParameterf(GL_POINT_SIZE_MIN, 30.0f);
    glPointSize(2.0f);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glBegin(GL_POINTS);
    glColor3f(0.9f, 0.9f, 0.9f);
    at(0.85f, -0.12f, -3.0f);
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    {
        GLuint n;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
        printf("size 2 under minimum 30: %u samples\n", n);
    }
    glPointParameterf(GL_POINT_SIZE_MIN, 0.0f);

    /* The fade threshold changes nothing (no multisampling), blended or not. */
    glPointSize(24.0f);
    set_attenuation(0.0f, 0.0f, 1.0f);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 10.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    counted_row("fade threshold 10, blended", -0.27f);
    glDisable(GL_BLEND);
    glPointParameterf(GL_POINT_FADE_THRESHOLD_SIZE, 1.0f);

    /* Off the axis the distance is still |z_eye|; a moved and turned eye; w = 2. */
    glPushMatrix();
    glTranslatef(0.3f, -0.2f, -0.7f);
    glRotatef(25.0f, 0.3f, 1.0f, 0.2f);
    counted_row("rotated and translated modelview", -0.42f);
    glPopMatrix();
    glBeginQuery(GL_SAMPLES_PASSED, query);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        float z = -1.5f - 1.3f * i;
        glColor3f(1.0f, 0.4f + i / 12.0f, 0.2f);
        glVertex4f(2.0f * (-0.9f + i * 0.22f) * -z, 2.0f * -0.55f * -z, 2.0f * z, 2.0f);
    }
    glEnd();
    glEndQuery(GL_SAMPLES_PASSED);
    {
        GLuint n;
        glGetQueryObjectuiv(query, GL_QUERY_RESULT, &n);
        printf("w = 2: %u samples\n", n);
    }

    /* Lit points. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glNormal3f(0.0f, 0.0f, 1.0f);
    counted_row("lit", -0.68f);
    glDisable(GL_LIGHTING);

    /* Vertex arrays. */
    for (i = 0; i < 12; i++) {
        float z = -1.3f - 0.9f * i;
        positions[3 * i + 0] = (-0.9f + i * 0.16f) * -z;
        positions[3 * i + 1] = -0.78f * -z;
        positions[3 * i + 2] = z;
        colors[4 * i + 0] = 0.2f;
        colors[4 * i + 1] = 0.5f + i / 30.0f;
        colors[4 * i + 2] = 1.0f;
        colors[4 * i + 3] = 1.0f;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glColorPointer(4, GL_FLOAT, 0, colors);
    glDrawArrays(GL_POINTS, 0, 12);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* Unfilled polygons drawn as points: each vertex its own size. */
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.2f, 0.9f);
    at(-0.9f, -0.97f, -1.2f);
    at(-0.5f, -0.97f, -2.5f);
    at(-0.7f, -0.93f, -6.0f);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(0.2f, 0.9f, 0.9f);
    at(-0.3f, -0.97f, -1.6f);
    at(0.1f, -0.97f, -3.5f);
    at(0.1f, -0.93f, -8.0f);
    at(-0.3f, -0.93f, -12.0f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    set_attenuation(1.0f, 0.0f, 0.0f);

    display_lists();
    ct_errors("at the end");
    ct_finish(&win, out);
    return 0;
}
