/* fog_coord: GL 1.4's fog coordinate (EXT_fog_coord). Under GL_FOG_COORD_SRC =
 * GL_FOG_COORD each vertex's glFogCoord replaces |z_eye| as the fog coordinate,
 * interpolated across the primitive: GL_LINEAR, GL_EXP and GL_EXP2, with
 * negative, zero and large coordinates, smooth and flat, lit and unlit,
 * textured and untextured, triangles, lines and points, from immediate mode,
 * arrays in client memory and in a buffer object, and a display list; then
 * GL_FRAGMENT_DEPTH again. On stdout: the current fog coordinate, the source,
 * the raster distance (glRasterPos and glWindowPos under each source), the
 * array state and its buffer binding, push/pop, and the errors. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 256
#define H 256

/* A quad in cell (x, y) of a 4 x 4 grid (glOrtho(0, 4, 0, 4)), its corners'
 * fog coordinates c[0..3]. */
static void quad(float x, float y, const float *c)
{
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.3f, 0.2f);
    glFogCoordf(c[0]);
    glTexCoord2f(0, 0);
    glVertex2f(x + 0.05f, y + 0.05f);
    glColor3f(0.2f, 0.9f, 0.3f);
    glFogCoordd(c[1]);
    glTexCoord2f(1, 0);
    glVertex2f(x + 0.95f, y + 0.05f);
    glColor3f(0.2f, 0.3f, 0.9f);
    glFogCoordfv(&c[2]);
    glTexCoord2f(1, 1);
    glVertex2f(x + 0.95f, y + 0.95f);
    {
        double d = c[3];
        glColor3f(0.9f, 0.9f, 0.2f);
        glFogCoorddv(&d);
    }
    glTexCoord2f(0, 1);
    glVertex2f(x + 0.05f, y + 0.95f);
    glEnd();
}

static void lines_points(float x, float y, const float *c)
{
    glColor3f(1.0f, 1.0f, 1.0f);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glFogCoordf(c[0]);
    glVertex2f(x + 0.05f, y + 0.2f);
    glFogCoordf(c[1]);
    glVertex2f(x + 0.95f, y + 0.3f);
    glFogCoordf(c[2]);
    glVertex2f(x + 0.05f, y + 0.5f);
    glFogCoordf(c[3]);
    glVertex2f(x + 0.95f, y + 0.4f);
    glEnd();
    glPointSize(6.0f);
    glBegin(GL_POINTS);
    glFogCoordf(c[0]);
    glVertex2f(x + 0.2f, y + 0.8f);
    glFogCoordf(c[1]);
    glVertex2f(x + 0.4f, y + 0.8f);
    glFogCoordf(c[2]);
    glVertex2f(x + 0.6f, y + 0.8f);
    glFogCoordf(c[3]);
    glVertex2f(x + 0.8f, y + 0.8f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(1.0f);
}

static const GLfloat positions[] = {0.05f, 0.05f, 0.95f, 0.05f, 0.95f, 0.95f, 0.05f, 0.95f};
static const GLfloat colors[] = {0.9f, 0.5f, 0.2f, 0.2f, 0.9f, 0.5f,
                                 0.5f, 0.2f, 0.9f, 0.8f, 0.8f, 0.8f};

/* A quad from arrays, its fog coordinates of `type` at `data` (in `buffer`
 * when not 0). */
static void array_quad(float x, float y, GLenum type, GLsizei stride, GLuint buffer,
                       const void *data)
{
    glPushMatrix();
    glTranslatef(x, y, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glFogCoordPointer(type, stride, data);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_FOG_COORD_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *path = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    static const GLubyte checker[4 * 4 * 3] = {
        220, 220, 220, 80,  80,  80,  220, 220, 220, 80,  80,  80,
        80,  80,  80,  220, 220, 220, 80,  80,  80,  220, 220, 220,
        220, 220, 220, 80,  80,  80,  220, 220, 220, 80,  80,  80,
        80,  80,  80,  220, 220, 220, 80,  80,  80,  220, 220, 220,
    };
    static const float ramp[4] = {0.0f, 1.0f, 3.0f, 0.5f};
    static const float negative[4] = {-2.0f, -0.5f, 0.5f, 2.0f};
    static const float large[4] = {100.0f, 1e6f, 0.0f, 40.0f};
    static const float mixed[4] = {-1e5f, 2.5f, 1e5f, 0.25f};
    static const GLfloat fog_f[4] = {0.0f, 2.0f, 4.0f, -1.0f};
    static const GLdouble fog_d[8] = {3.0, 99.0, 0.5, 99.0, -3.0, 99.0, 1.5, 99.0};
    static const GLfloat fog_buf[4] = {4.0f, 0.25f, 1.0f, 2.0f};
    const GLfloat fog_color[4] = {0.3f, 0.4f, 0.6f, 1.0f};
    const float light_pos[4] = {0.0f, 0.3f, 1.0f, 0.0f};
    GLuint texture, buffer, list;
    GLfloat v[4];
    GLint iv[4];
    void *p;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 4, 0, 4, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);

    glGetIntegerv(GL_FOG_COORD_SRC, iv);
    printf("initial source is GL_FRAGMENT_DEPTH: %d\n", iv[0] == GL_FRAGMENT_DEPTH);
    glGetFloatv(GL_CURRENT_FOG_COORD, v);
    ct_print_floats("initial fog coord", v, 1);

    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);

    /* Row 0: linear, start 0 end 3: ramp, negative, large, mixed. */
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 3.0f);
    quad(0, 0, ramp);
    quad(1, 0, negative);
    quad(2, 0, large);
    quad(3, 0, mixed);
    /* Row 1: exp, exp2 (density 0.7), flat, textured, lit. */
    glFogi(GL_FOG_MODE, GL_EXP);
    glFogf(GL_FOG_DENSITY, 0.7f);
    quad(0, 1, ramp);
    glFogi(GL_FOG_MODE, GL_EXP2);
    quad(1, 1, negative);
    glShadeModel(GL_FLAT);
    quad(2, 1, ramp);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_TEXTURE_2D);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.5f);
    glFogf(GL_FOG_END, 2.5f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glNormal3f(0, 0, 1);
    quad(3, 1, negative);
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);

    /* Row 2: lines and points (linear, exp), arrays (float, double with stride). */
    lines_points(0, 2, ramp);
    glFogi(GL_FOG_MODE, GL_EXP);
    lines_points(1, 2, mixed);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    array_quad(2, 2, GL_FLOAT, 0, 0, fog_f);
    array_quad(3, 2, GL_DOUBLE, 16, 0, fog_d);

    /* Row 3: a buffer object, a display list, then GL_FRAGMENT_DEPTH again (the
     * fog coordinates given are ignored) and fog in a list with its source. */
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(fog_buf), fog_buf, GL_STATIC_DRAW);
    glFogi(GL_FOG_MODE, GL_EXP2);
    glFogf(GL_FOG_DENSITY, 0.5f);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    array_quad(0, 3, GL_FLOAT, 0, buffer, (const void *)0);
    glGetIntegerv(GL_FOG_COORD_ARRAY_BUFFER_BINDING, iv);
    printf("fog array buffer binding is the buffer: %d\n", iv[0] == (GLint)buffer);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    quad(1, 3, negative);
    glBegin(GL_TRIANGLES);
    glVertex2f(1.1f, 3.5f);
    glVertex2f(1.4f, 3.5f);
    glVertex2f(1.25f, 3.9f);
    glEnd();
    glEndList();
    glFogCoordf(1.5f);
    glCallList(list);
    glGetFloatv(GL_CURRENT_FOG_COORD, v);
    ct_print_floats("fog coord after the list", v, 1);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glPushMatrix();
    glTranslatef(0, 0, -0.5f);
    glFogf(GL_FOG_START, 0.0f);
    glFogf(GL_FOG_END, 1.0f);
    quad(2, 3, large);
    glPopMatrix();
    {
        GLuint list2 = glGenLists(1);
        glNewList(list2, GL_COMPILE);
        glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
        glFogf(GL_FOG_END, 3.0f);
        quad(3, 3, ramp);
        glEndList();
        glCallList(list2);
    }

    /* State. */
    glFogCoordf(-7.25f);
    glGetFloatv(GL_CURRENT_FOG_COORD, v);
    ct_print_floats("current fog coord", v, 1);
    glGetIntegerv(GL_FOG_COORD_SRC, iv);
    printf("source is GL_FOG_COORD: %d\n", iv[0] == GL_FOG_COORD);
    glRasterPos3f(1.0f, 1.0f, 0.5f);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    ct_print_floats("raster distance (fog coord)", v, 1);
    glWindowPos2i(4, 4);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    ct_print_floats("window pos distance (fog coord)", v, 1);
    glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    glRasterPos3f(1.0f, 1.0f, 0.5f);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    ct_print_floats("raster distance (depth)", v, 1);
    glWindowPos2i(4, 4);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, v);
    ct_print_floats("window pos distance (depth)", v, 1);
    glPushAttrib(GL_FOG_BIT | GL_CURRENT_BIT);
    glFogi(GL_FOG_COORD_SRC, GL_FOG_COORD);
    glFogCoordf(3.0f);
    glPopAttrib();
    glGetIntegerv(GL_FOG_COORD_SRC, iv);
    glGetFloatv(GL_CURRENT_FOG_COORD, v);
    printf("after pop: source is GL_FRAGMENT_DEPTH %d\n", iv[0] == GL_FRAGMENT_DEPTH);
    ct_print_floats("after pop: fog coord", v, 1);
    {
        GLfloat f;
        glFogf(GL_FOG_COORD_SRC, (GLfloat)GL_FOG_COORD);
        glGetFloatv(GL_FOG_COORD_SRC, &f);
        printf("source by glFogf: %d\n", (GLint)f == GL_FOG_COORD);
        glFogi(GL_FOG_COORD_SRC, GL_FRAGMENT_DEPTH);
    }

    glFogCoordPointer(GL_DOUBLE, 24, fog_d);
    glGetIntegerv(GL_FOG_COORD_ARRAY_TYPE, iv);
    glGetIntegerv(GL_FOG_COORD_ARRAY_STRIDE, iv + 1);
    ct_print_ints("array type stride", iv, 2);
    glGetPointerv(GL_FOG_COORD_ARRAY_POINTER, &p);
    printf("pointer: %d\n", p == (void *)fog_d);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_FOG_COORD_ARRAY);
    glFogCoordPointer(GL_FLOAT, 0, fog_f);
    printf("enabled: %d\n", glIsEnabled(GL_FOG_COORD_ARRAY));
    glPopClientAttrib();
    glGetPointerv(GL_FOG_COORD_ARRAY_POINTER, &p);
    printf("after client pop: enabled %d, pointer %d\n", glIsEnabled(GL_FOG_COORD_ARRAY),
           p == (void *)fog_d);
    ct_check("no error so far");

    /* Errors. */
    glFogi(GL_FOG_COORD_SRC, GL_LINEAR);
    ct_check("bad source");
    glFogCoordPointer(GL_INT, 0, fog_f);
    ct_check("int type");
    glFogCoordPointer(GL_FLOAT, -1, fog_f);
    ct_check("negative stride");
    glBegin(GL_POINTS);
    glFogCoordPointer(GL_FLOAT, 0, fog_f);
    glEnd();
    ct_check("pointer inside begin/end");
    glBegin(GL_POINTS);
    glFogCoordf(1.0f);
    glEnd();
    ct_check("fog coord inside begin/end");
    glGetIntegerv(GL_FOG_COORD_SRC, iv);
    printf("source unchanged: %d\n", iv[0] == GL_FRAGMENT_DEPTH);

    ct_finish(&win, path);
    return 0;
}
