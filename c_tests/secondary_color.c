/* secondary_color: GL 1.4's secondary colour (EXT_secondary_color). Unlit, the
 * vertices' secondary colours are added to the primary after texturing when
 * GL_COLOR_SUM is on (and ignored when it is off, or under lighting unless
 * the light model separates the specular): smooth and flat triangles, a
 * textured quad (GL_MODULATE), lines and points, from immediate mode, from
 * arrays in client memory and in a buffer object (every component type), and
 * from a display list. Then on stdout: the current and raster secondary
 * colours, the array state and its buffer binding, push/pop of
 * GL_CURRENT_BIT and GL_CLIENT_VERTEX_ARRAY_BIT, and the errors. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 256
#define H 256

/* Cell (i, j) of a 4 x 4 grid, in a glOrtho(0, 4, 0, 4) view. */
static void tri(float x, float y, int flat)
{
    glShadeModel(flat ? GL_FLAT : GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.1f, 0.3f);
    glSecondaryColor3f(0.7f, 0.0f, 0.1f);
    glVertex2f(x + 0.1f, y + 0.1f);
    glColor3f(0.1f, 0.5f, 0.1f);
    glSecondaryColor3ub(0, 200, 40);
    glVertex2f(x + 0.9f, y + 0.15f);
    glColor3f(0.4f, 0.2f, 0.6f);
    glSecondaryColor3s(10000, 5000, 32767);
    glVertex2f(x + 0.5f, y + 0.9f);
    glEnd();
    glShadeModel(GL_SMOOTH);
}

static void textured_quad(float x, float y)
{
    glEnable(GL_TEXTURE_2D);
    glBegin(GL_QUADS);
    glSecondaryColor3f(0.5f, 0.0f, 0.0f);
    glTexCoord2f(0, 0);
    glVertex2f(x + 0.1f, y + 0.1f);
    glSecondaryColor3f(0.0f, 0.5f, 0.0f);
    glTexCoord2f(1, 0);
    glVertex2f(x + 0.9f, y + 0.1f);
    glSecondaryColor3f(0.0f, 0.0f, 0.6f);
    glTexCoord2f(1, 1);
    glVertex2f(x + 0.9f, y + 0.9f);
    glSecondaryColor3f(0.3f, 0.3f, 0.3f);
    glTexCoord2f(0, 1);
    glVertex2f(x + 0.1f, y + 0.9f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

static void lines_points(float x, float y)
{
    glColor3f(0.1f, 0.1f, 0.1f);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    glSecondaryColor3f(0.9f, 0.2f, 0.0f);
    glVertex2f(x + 0.1f, y + 0.2f);
    glSecondaryColor3f(0.0f, 0.2f, 0.9f);
    glVertex2f(x + 0.9f, y + 0.4f);
    glEnd();
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    glSecondaryColor3us(65535, 0, 30000);
    glVertex2f(x + 0.3f, y + 0.7f);
    glSecondaryColor3ui(0, 0xFFFFFFFFu, 0);
    glVertex2f(x + 0.7f, y + 0.7f);
    glEnd();
    glLineWidth(1.0f);
    glPointSize(1.0f);
}

static const GLfloat positions[] = {0.1f, 0.1f, 0.9f, 0.1f, 0.9f, 0.9f, 0.1f, 0.9f};
static const GLfloat colors[] = {0.2f, 0.2f, 0.2f, 0.0f, 0.3f, 0.1f,
                                 0.1f, 0.0f, 0.4f, 0.3f, 0.3f, 0.0f};

/* A quad from arrays: secondary colours of `type` (3 each) at `data`. */
static void array_quad(float x, float y, GLenum type, const void *data)
{
    glPushMatrix();
    glTranslatef(x, y, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions);
    glColorPointer(3, GL_FLOAT, 0, colors);
    glSecondaryColorPointer(3, type, 0, data);
    glDrawArrays(GL_QUADS, 0, 4);
    glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *path = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    static const GLubyte checker[4 * 4 * 3] = {
        200, 200, 200, 60,  60,  60,  200, 200, 200, 60,  60,  60,
        60,  60,  60,  200, 200, 200, 60,  60,  60,  200, 200, 200,
        200, 200, 200, 60,  60,  60,  200, 200, 200, 60,  60,  60,
        60,  60,  60,  200, 200, 200, 60,  60,  60,  200, 200, 200,
    };
    static const GLubyte sub_ub[] = {255, 0, 0, 0, 255, 0, 0, 0, 255, 128, 128, 0};
    static const GLbyte sub_b[] = {127, 0, -128, 0, 64, 0, 0, 0, 127, 64, 64, 64};
    static const GLfloat sub_f[] = {0.6f, 0.0f, 0.2f, 0.0f, 0.6f, 0.2f,
                                    0.2f, 0.0f, 0.6f, 1.5f, -0.5f, 0.5f};
    static const GLdouble sub_d[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.3, 0.2, 0.1};
    static const GLushort sub_us[] = {65535, 0, 0, 0, 32768, 0, 0, 0, 65535, 10000, 20000, 30000};
    GLuint texture, buffer, list;
    GLfloat v[4];
    GLint iv[4];
    void *p;
    const float light_pos[4] = {0.0f, 0.0f, 1.0f, 0.0f};
    const float white[4] = {1.0f, 1.0f, 1.0f, 1.0f};

    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 4, 0, 4, -1, 1);
    glMatrixMode(GL_MODELVIEW);

    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    printf("initial COLOR_SUM: %d\n", glIsEnabled(GL_COLOR_SUM));
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    ct_print_floats("initial secondary", v, 4);
    glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
    ct_print_floats("initial raster secondary", v, 4);

    /* Row 0: COLOR_SUM off, then on (smooth, flat, textured). */
    tri(0, 0, 0);
    glEnable(GL_COLOR_SUM);
    tri(1, 0, 0);
    tri(2, 0, 1);
    textured_quad(3, 0);
    /* Row 1: lines and points; lit (the secondary colour ignored), lit with
     * separate specular; textured with COLOR_SUM off. */
    lines_points(0, 1);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glNormal3f(0.3f, 0.2f, 0.9f);
    tri(1, 1, 0);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    textured_quad(2, 1);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    glDisable(GL_LIGHTING);
    glDisable(GL_COLOR_SUM);
    textured_quad(3, 1);
    glEnable(GL_COLOR_SUM);

    /* Row 2: arrays in client memory, each type. */
    array_quad(0, 2, GL_UNSIGNED_BYTE, sub_ub);
    array_quad(1, 2, GL_BYTE, sub_b);
    array_quad(2, 2, GL_FLOAT, sub_f);
    array_quad(3, 2, GL_DOUBLE, sub_d);

    /* Row 3: a buffer object, glDrawElements, a display list, flat. */
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof(sub_us), sub_us, GL_STATIC_DRAW);
    array_quad(0, 3, GL_UNSIGNED_SHORT, (const void *)0);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_BUFFER_BINDING, iv);
    printf("secondary array buffer binding is the buffer: %d\n", iv[0] == (GLint)buffer);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    {
        static const GLubyte order[] = {3, 2, 1, 0};
        glPushMatrix();
        glTranslatef(1, 3, 0);
        glEnableClientState(GL_VERTEX_ARRAY);
        glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, positions);
        glSecondaryColorPointer(3, GL_FLOAT, 0, sub_f);
        glColor3f(0.1f, 0.1f, 0.2f);
        glDrawElements(GL_TRIANGLE_FAN, 4, GL_UNSIGNED_BYTE, order);
        glPopMatrix();
        list = glGenLists(1);
        glNewList(list, GL_COMPILE);
        glPushMatrix();
        glTranslatef(2, 3, 0);
        glDrawArrays(GL_QUADS, 0, 4);
        glPopMatrix();
        glEndList();
        glDisableClientState(GL_SECONDARY_COLOR_ARRAY);
        glDisableClientState(GL_VERTEX_ARRAY);
        glSecondaryColor3f(0, 0, 0);
        glCallList(list);
    }
    {
        GLuint list2 = glGenLists(1);
        glNewList(list2, GL_COMPILE);
        glPushMatrix();
        glTranslatef(3, 3, 0);
        tri(0, 0, 1);
        glBegin(GL_TRIANGLES);
        glVertex2f(0.1f, 0.5f);
        glVertex2f(0.3f, 0.5f);
        glVertex2f(0.2f, 0.95f);
        glEnd();
        glPopMatrix();
        glEndList();
        glSecondaryColor3f(0, 0, 0);
        glCallList(list2);
        glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
        ct_print_floats("secondary after the list", v, 4);
    }

    /* Bitmaps under GL_COLOR_SUM: unlit, the current secondary colour (not the
     * raster one) is added; lit, nothing. glDrawPixels adds none. */
    {
        static const GLubyte bits[8] = {0xff, 0x81, 0xbd, 0xa5, 0xa5, 0xbd, 0x81, 0xff};
        static const GLubyte pixels[4 * 4 * 4] = {
            90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255,
            90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255,
            90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255,
            90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255, 90, 90, 90, 255,
        };
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glColor3f(0.2f, 0.2f, 0.2f);
        glSecondaryColor3f(0.5f, 0.0f, 0.25f);
        glRasterPos2f(0.05f, 1.5f);
        glSecondaryColor3f(0.0f, 0.5f, 0.0f);
        glSecondaryColor3f(2.0f, -1.0f, 0.1f);
        glBitmap(8, 8, 0, 0, 10, 0, bits);
        /* (A bitmap after glDrawPixels gets no secondary colour from Mesa.) */
        glDrawPixels(4, 4, GL_RGBA, GL_UNSIGNED_BYTE, pixels);
        glEnable(GL_LIGHTING);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
        glRasterPos2f(0.05f, 1.75f);
        glBitmap(8, 8, 0, 0, 10, 0, bits);
        glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
        glDisable(GL_LIGHTING);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    }

    /* State. */
    glSecondaryColor3f(0.25f, 0.5f, 0.75f);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    ct_print_floats("current secondary", v, 4);
    glSecondaryColor3b(-128, 64, 127);
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    ct_print_floats("current secondary 3b", v, 4);
    {
        static const GLdouble dv[3] = {2.0, -1.0, 0.5};
        static const GLint ivv[3] = {0x7FFFFFFF, 0, -0x7FFFFFFF};
        glSecondaryColor3dv(dv);
        glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
        ct_print_floats("current secondary 3dv", v, 4);
        glRasterPos2f(1.0f, 1.0f);
        glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
        ct_print_floats("raster secondary", v, 4);
        glEnable(GL_LIGHTING);
        glRasterPos2f(1.0f, 1.0f);
        glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
        ct_print_floats("raster secondary lit", v, 4);
        glDisable(GL_LIGHTING);
        glWindowPos2i(3, 3);
        glGetFloatv(GL_CURRENT_RASTER_SECONDARY_COLOR, v);
        ct_print_floats("window pos secondary", v, 4);
        glSecondaryColor3iv(ivv);
        glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
        ct_print_floats("current secondary 3iv", v, 4);
    }
    glPushAttrib(GL_CURRENT_BIT);
    glSecondaryColor3f(1, 1, 1);
    glPopAttrib();
    glGetFloatv(GL_CURRENT_SECONDARY_COLOR, v);
    ct_print_floats("after pop", v, 4);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_COLOR_SUM);
    glPopAttrib();
    printf("COLOR_SUM after pop: %d\n", glIsEnabled(GL_COLOR_SUM));

    glSecondaryColorPointer(3, GL_SHORT, 12, sub_ub);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, iv);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, iv + 1);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_STRIDE, iv + 2);
    ct_print_ints("array size type stride", iv, 3);
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    printf("pointer: %d\n", p == (void *)sub_ub);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glEnableClientState(GL_SECONDARY_COLOR_ARRAY);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sub_f);
    printf("enabled: %d\n", glIsEnabled(GL_SECONDARY_COLOR_ARRAY));
    glPopClientAttrib();
    glGetPointerv(GL_SECONDARY_COLOR_ARRAY_POINTER, &p);
    printf("after client pop: enabled %d, pointer %d\n", glIsEnabled(GL_SECONDARY_COLOR_ARRAY),
           p == (void *)sub_ub);
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_TYPE, iv);
    ct_print_ints("type after pop", iv, 1);
    ct_check("no error so far");

    /* Errors. */
    glSecondaryColorPointer(2, GL_FLOAT, 0, sub_f);
    ct_check("size 2");
    glSecondaryColorPointer(4, GL_FLOAT, 0, sub_f);
    ct_check("size 4");
    glGetIntegerv(GL_SECONDARY_COLOR_ARRAY_SIZE, iv);
    ct_print_ints("size after size 4", iv, 1);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sub_f);
    glSecondaryColorPointer(3, 0x1234, 0, sub_f);
    ct_check("bad type");
    glSecondaryColorPointer(3, GL_FLOAT, -4, sub_f);
    ct_check("negative stride");
    glBegin(GL_POINTS);
    glSecondaryColorPointer(3, GL_FLOAT, 0, sub_f);
    glEnd();
    ct_check("pointer inside begin/end");
    glBegin(GL_POINTS);
    glSecondaryColor3f(0.5f, 0.5f, 0.5f);
    glEnd();
    ct_check("secondary colour inside begin/end");

    ct_finish(&win, path);
    return 0;
}
