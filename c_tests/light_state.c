/* light_state: lighting state queries and errors. glGetLightfv returns
 * positions and spot directions in eye coordinates (transformed by the
 * modelview current at glLightfv; a position's w is kept, not divided);
 * defaults of lights, materials and the light model; GL_MAX_LIGHTS;
 * glIsEnabled(GL_LIGHTi); and the errors: a light past GL_LIGHT7 is
 * GL_INVALID_ENUM, out-of-range cutoff / exponent / attenuation / shininess
 * GL_INVALID_VALUE (and the state is unchanged), glGetMaterialfv with
 * GL_FRONT_AND_BACK GL_INVALID_ENUM, glColorMaterial and glLight inside
 * glBegin/glEnd GL_INVALID_OPERATION while glMaterial is allowed there. */
#include "common.h"

static void print_light(const char *label, GLenum light, GLenum pname, int n)
{
    float v[4] = { -9.0f, -9.0f, -9.0f, -9.0f };
    glGetLightfv(light, pname, v);
    ct_print_floats(label, v, n);
}

static void print_material(const char *label, GLenum face, GLenum pname, int n)
{
    float v[4] = { -9.0f, -9.0f, -9.0f, -9.0f };
    glGetMaterialfv(face, pname, v);
    ct_print_floats(label, v, n);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    float v[4];
    GLint iv[4];

    glGetIntegerv(GL_MAX_LIGHTS, iv);
    ct_print_ints("GL_MAX_LIGHTS", iv, 1);
    printf("GL_LIGHTING enabled: %d\n", glIsEnabled(GL_LIGHTING));
    printf("GL_LIGHT3 enabled: %d\n", glIsEnabled(GL_LIGHT3));
    glEnable(GL_LIGHT3);
    printf("GL_LIGHT3 enabled after glEnable: %d\n", glIsEnabled(GL_LIGHT3));
    glDisable(GL_LIGHT3);
    printf("GL_LIGHT3 enabled after glDisable: %d\n", glIsEnabled(GL_LIGHT3));
    printf("GL_NORMALIZE enabled: %d\n", glIsEnabled(GL_NORMALIZE));
    printf("GL_RESCALE_NORMAL enabled: %d\n", glIsEnabled(GL_RESCALE_NORMAL));
    printf("GL_COLOR_MATERIAL enabled: %d\n", glIsEnabled(GL_COLOR_MATERIAL));
    ct_check("after glIsEnabled");

    /* Defaults. */
    print_light("light0 ambient", GL_LIGHT0, GL_AMBIENT, 4);
    print_light("light0 diffuse", GL_LIGHT0, GL_DIFFUSE, 4);
    print_light("light0 specular", GL_LIGHT0, GL_SPECULAR, 4);
    print_light("light1 diffuse", GL_LIGHT1, GL_DIFFUSE, 4);
    print_light("light7 specular", GL_LIGHT7, GL_SPECULAR, 4);
    print_light("light0 position", GL_LIGHT0, GL_POSITION, 4);
    print_light("light0 spot direction", GL_LIGHT0, GL_SPOT_DIRECTION, 3);
    print_light("light0 spot exponent", GL_LIGHT0, GL_SPOT_EXPONENT, 1);
    print_light("light0 spot cutoff", GL_LIGHT0, GL_SPOT_CUTOFF, 1);
    print_light("light0 constant attenuation", GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    print_light("light0 linear attenuation", GL_LIGHT0, GL_LINEAR_ATTENUATION, 1);
    print_light("light0 quadratic attenuation", GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 1);
    print_material("front ambient", GL_FRONT, GL_AMBIENT, 4);
    print_material("front diffuse", GL_FRONT, GL_DIFFUSE, 4);
    print_material("front specular", GL_FRONT, GL_SPECULAR, 4);
    print_material("front emission", GL_FRONT, GL_EMISSION, 4);
    print_material("front shininess", GL_FRONT, GL_SHININESS, 1);
    print_material("back diffuse", GL_BACK, GL_DIFFUSE, 4);
    glGetFloatv(GL_LIGHT_MODEL_AMBIENT, v);
    ct_print_floats("light model ambient", v, 4);
    glGetIntegerv(GL_LIGHT_MODEL_LOCAL_VIEWER, iv);
    ct_print_ints("local viewer", iv, 1);
    glGetIntegerv(GL_LIGHT_MODEL_TWO_SIDE, iv);
    ct_print_ints("two side", iv, 1);
    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, iv);
    printf("colour control single: %d\n", iv[0] == GL_SINGLE_COLOR);
    glGetIntegerv(GL_COLOR_MATERIAL_FACE, iv);
    printf("colour material face front and back: %d\n", iv[0] == GL_FRONT_AND_BACK);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv);
    printf("colour material ambient and diffuse: %d\n", iv[0] == GL_AMBIENT_AND_DIFFUSE);
    glGetIntegerv(GL_SHADE_MODEL, iv);
    printf("shade model smooth: %d\n", iv[0] == GL_SMOOTH);
    glGetIntegerv(GL_FRONT_FACE, iv);
    printf("front face ccw: %d\n", iv[0] == GL_CCW);
    ct_check("after defaults");

    /* Positions and directions in eye coordinates. */
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(1.0f, 2.0f, 3.0f);
    glRotatef(90.0f, 0.0f, 0.0f, 1.0f);
    {
        float p[4] = { 1.0f, 0.0f, 0.0f, 1.0f };
        float d[4] = { 1.0f, 0.0f, 0.0f, 0.0f };
        float h[4] = { 2.0f, 0.0f, 0.0f, 2.0f };
        float s[3] = { 1.0f, 0.0f, 0.0f };
        float s2[3] = { 0.0f, 0.0f, -3.0f };
        glLightfv(GL_LIGHT1, GL_POSITION, p);
        glLightfv(GL_LIGHT2, GL_POSITION, d);
        glLightfv(GL_LIGHT3, GL_POSITION, h);
        glLightfv(GL_LIGHT1, GL_SPOT_DIRECTION, s);
        glScalef(2.0f, 2.0f, 2.0f);
        glLightfv(GL_LIGHT2, GL_SPOT_DIRECTION, s2);
    }
    glLoadIdentity();
    print_light("light1 position (1,0,0,1)", GL_LIGHT1, GL_POSITION, 4);
    print_light("light2 position (1,0,0,0)", GL_LIGHT2, GL_POSITION, 4);
    print_light("light3 position (2,0,0,2)", GL_LIGHT3, GL_POSITION, 4);
    print_light("light1 spot direction (1,0,0)", GL_LIGHT1, GL_SPOT_DIRECTION, 3);
    print_light("light2 spot direction (0,0,-3) scaled 2", GL_LIGHT2, GL_SPOT_DIRECTION, 3);
    ct_check("after positions");

    /* Errors. */
    glLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
    ct_check("glLightfv(GL_LIGHT0+8)");
    glGetLightfv(GL_LIGHT0 + 8, GL_DIFFUSE, v);
    ct_check("glGetLightfv(GL_LIGHT0+8)");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    ct_check("cutoff 45");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 95.0f);
    ct_check("cutoff 95");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, -1.0f);
    ct_check("cutoff -1");
    print_light("cutoff after errors", GL_LIGHT0, GL_SPOT_CUTOFF, 1);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    ct_check("cutoff 90");
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    ct_check("cutoff 180");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 128.0f);
    ct_check("exponent 128");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129.0f);
    ct_check("exponent 129");
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, -1.0f);
    ct_check("exponent -1");
    print_light("exponent after errors", GL_LIGHT0, GL_SPOT_EXPONENT, 1);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, -0.5f);
    ct_check("constant attenuation -0.5");
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -0.5f);
    ct_check("linear attenuation -0.5");
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, -0.5f);
    ct_check("quadratic attenuation -0.5");
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.0f);
    ct_check("quadratic attenuation 0");
    print_light("constant attenuation after errors", GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1);
    glLightfv(GL_LIGHT0, GL_SHININESS, v);
    ct_check("glLightfv(GL_SHININESS)");
    glGetLightfv(GL_LIGHT0, GL_EMISSION, v);
    ct_check("glGetLightfv(GL_EMISSION)");

    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    ct_check("shininess 128");
    glMaterialf(GL_FRONT, GL_SHININESS, 200.0f);
    ct_check("shininess 200");
    glMaterialf(GL_FRONT, GL_SHININESS, -1.0f);
    ct_check("shininess -1");
    print_material("shininess after errors", GL_FRONT, GL_SHININESS, 1);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, iv);
    ct_print_ints("shininess as int", iv, 1);
    {
        float c[4] = { 0.25f, 0.5f, 0.75f, 1.0f };
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, c);
        ct_check("glMaterialfv(GL_FRONT_AND_BACK)");
    }
    print_material("front specular", GL_FRONT, GL_SPECULAR, 4);
    print_material("back specular", GL_BACK, GL_SPECULAR, 4);
    glGetMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, v);
    ct_check("glGetMaterialfv(GL_FRONT_AND_BACK)");
    glMaterialfv(GL_FRONT, GL_POSITION, v);
    ct_check("glMaterialfv(GL_POSITION)");
    glMaterialfv(GL_LEFT, GL_DIFFUSE, v);
    ct_check("glMaterialfv(GL_LEFT)");
    glColorMaterial(GL_FRONT, GL_SHININESS);
    ct_check("glColorMaterial(GL_SHININESS)");
    glColorMaterial(GL_LEFT, GL_DIFFUSE);
    ct_check("glColorMaterial(GL_LEFT)");
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_FALSE);
    ct_check("colour control GL_FALSE");
    glLightModeli(GL_SHININESS, 1);
    ct_check("glLightModeli(GL_SHININESS)");

    glBegin(GL_TRIANGLES);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnd();
    ct_check("glColorMaterial inside glBegin");
    glBegin(GL_TRIANGLES);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 2.0f);
    glEnd();
    ct_check("glLightf inside glBegin");
    glBegin(GL_TRIANGLES);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, 1);
    glEnd();
    ct_check("glLightModeli inside glBegin");
    glBegin(GL_TRIANGLES);
    glMaterialf(GL_FRONT, GL_SHININESS, 7.0f);
    glEnd();
    ct_check("glMaterialf inside glBegin");
    print_material("shininess set inside glBegin", GL_FRONT, GL_SHININESS, 1);
    glGetIntegerv(GL_COLOR_MATERIAL_PARAMETER, iv);
    printf("colour material still ambient and diffuse: %d\n", iv[0] == GL_AMBIENT_AND_DIFFUSE);
    print_light("exponent unchanged", GL_LIGHT0, GL_SPOT_EXPONENT, 1);

    ct_check("end");
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_finish(&win, out);
    return 0;
}
