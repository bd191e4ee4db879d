/* light_color_material_enable: glEnable(GL_COLOR_MATERIAL) copies the
 * current colour (set before, with glColor outside glBegin) into the
 * tracked material parameters at once, and they keep it after
 * glDisable(GL_COLOR_MATERIAL). Panels (3 x 2, top left first): the plain
 * material; the colour set, then tracking enabled (default mode:
 * GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE), no glColor while drawing;
 * tracking disabled again (the material kept the colour); a new colour with
 * tracking disabled (no effect); glColorMaterial(GL_FRONT, GL_EMISSION) while
 * disabled, a colour, then enabled; disabled again (the emission stays).
 * The materials are printed along the way. */
#include "common.h"

#include "light_common.h"

static void print_material(const char *label)
{
    float v[4];
    char line[80];
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, v);
    sprintf(line, "%s diffuse", label);
    ct_print_floats(line, v, 4);
    glGetMaterialfv(GL_FRONT, GL_EMISSION, v);
    sprintf(line, "%s emission", label);
    ct_print_floats(line, v, 4);
}

static void draw(int cell)
{
    panel((cell % 3) * 106 + (cell % 3 > 0), 120 - (cell / 3) * 120, 106, 120);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(0.9f, 40, 30);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    draw(0);
    print_material("plain");

    glColor4f(0.75f, 0.25f, 0.125f, 1.0f);
    glEnable(GL_COLOR_MATERIAL);
    print_material("enabled");
    draw(1);

    glDisable(GL_COLOR_MATERIAL);
    draw(2);
    print_material("disabled");

    glColor4f(0.0f, 0.5f, 1.0f, 1.0f);
    draw(3);
    print_material("colour while disabled");

    glColorMaterial(GL_FRONT, GL_EMISSION);
    glColor4f(0.25f, 0.0f, 0.5f, 1.0f);
    glEnable(GL_COLOR_MATERIAL);
    draw(4);
    print_material("emission enabled");

    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f);
    draw(5);
    print_material("emission disabled");

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
