/* light_int_forms: the integer forms glLightiv, glLighti, glMaterialiv,
 * glMateriali, glLightModeliv and glLightModeli. Colours given as integers
 * map linearly (INT_MAX is 1.0, INT_MAX / 2 is about 0.5); positions,
 * directions, exponents, cutoffs and shininess convert as numbers. Left:
 * a scene set up with the float forms; right: the same values through the
 * integer forms (the images match). Then glGetLightiv/glGetMaterialiv
 * read back values that convert exactly. */
#include "common.h"

#include "light_common.h"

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
