/* window_pos: glWindowPos (GL 1.4, ARB_window_pos) in its forms: the raster
 * position it sets (x and y as given, z clamped to [0,1] then into the depth
 * range), its colour and texture coordinates (the current ones, unlit, not
 * transformed), always valid; bitmaps drawn there, depth tested. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static void show(const char *what)
{
    GLfloat p[4], c[4], t[4], d;
    GLboolean valid;
    glGetFloatv(GL_CURRENT_RASTER_POSITION, p);
    glGetFloatv(GL_CURRENT_RASTER_COLOR, c);
    glGetFloatv(GL_CURRENT_RASTER_TEXTURE_COORDS, t);
    glGetFloatv(GL_CURRENT_RASTER_DISTANCE, &d);
    glGetBooleanv(GL_CURRENT_RASTER_POSITION_VALID, &valid);
    printf("%s: position %g %g %g %g valid %d colour %g %g %g %g texture %g %g %g %g "
           "distance %g\n",
           what, p[0], p[1], p[2], p[3], valid, c[0], c[1], c[2], c[3], t[0], t[1], t[2], t[3],
           d);
    ct_check(what);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    static const GLubyte square[32] = {
        0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
        0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,
    };
    const GLshort sv[3] = {40, 3, 0};
    const GLint iv[3] = {3, 40, 1};
    const GLfloat fv[3] = {30.7f, 30.2f, 0.3f};
    const GLdouble dv[2] = {-4.0, 50.0};

    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthRange(0.2, 0.8);
    glColor4f(1.5f, -1.0f, 0.5f, 0.25f);
    glTexCoord4f(0.5f, 2.0f, -1.0f, 3.0f);
    glEnable(GL_LIGHTING);
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 2, 2);
    glEnable(GL_TEXTURE_GEN_S);
    glRasterPos3f(100, 100, 0);
    show("glRasterPos off the view");
    glWindowPos3f(10.5f, -3.25f, 2.0f);
    show("glWindowPos3f, z 2");
    glWindowPos2i(7, 9);
    show("glWindowPos2i");
    glWindowPos3d(1, 2, -0.5);
    show("glWindowPos3d, z -0.5");
    glWindowPos3sv(sv);
    show("glWindowPos3sv");
    glWindowPos3iv(iv);
    show("glWindowPos3iv");
    glWindowPos3fv(fv);
    show("glWindowPos3fv");
    glWindowPos2dv(dv);
    show("glWindowPos2dv");
    glBegin(GL_POINTS);
    glWindowPos2i(1, 1);
    glEnd();
    show("glWindowPos2i inside glBegin/glEnd");

    /* Bitmaps at window positions, depth tested against a nearer one. */
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_GEN_S);
    glEnable(GL_DEPTH_TEST);
    glColor3f(0.9f, 0.5f, 0.1f);
    glWindowPos3f(20.0f, 20.0f, 0.25f);
    glBitmap(16, 16, 0, 0, 0, 0, square);
    glColor3f(0.2f, 0.8f, 0.9f);
    glWindowPos3f(28.0f, 28.0f, 0.5f);
    glBitmap(16, 16, 0, 0, 0, 0, square);
    glColor3f(0.8f, 0.2f, 0.9f);
    glWindowPos2f(12.0f, 36.0f);
    glBitmap(16, 16, 0, 0, 0, 0, square);
    glWindowPos2s(-8, 56);
    glBitmap(16, 16, 0, 0, 0, 0, square);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
