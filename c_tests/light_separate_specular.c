/* light_separate_specular: GL_LIGHT_MODEL_COLOR_CONTROL. Left:
 * GL_SINGLE_COLOR (specular added to the primary colour per vertex, the sum
 * clamped per vertex, then interpolated); right: GL_SEPARATE_SPECULAR_COLOR
 * (the specular term goes to the secondary colour, each clamped per vertex,
 * interpolated separately and added per fragment). Coarse spheres make the
 * difference visible: with one colour the highlight is a smeared blob of
 * interpolated sums; a dark red sphere, a saturated sphere (diffuse already
 * near 1) and a floor lit by a positional light; alpha from diffuse 0.5.
 * Top row smooth, bottom row flat (the secondary colour is flat-shaded from
 * the provoking vertex too). */
#include "common.h"

#include "light_common.h"

static void scene(void)
{
    glTranslatef(0.0f, -0.3f, -3.2f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.5f, 0.2f, 1.0f);
    floor_plane(3.0f, 3.0f, 12, 12);
    glPushMatrix();
    glTranslatef(-0.35f, 0.9f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.05f, 0.05f, 0.5f);
    sphere(0.4f, 14, 10);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.45f, 0.5f, 0.5f);
    mat4(GL_FRONT, GL_DIFFUSE, 1.0f, 0.9f, 0.2f, 1.0f);
    sphere(0.35f, 14, 10);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    GLint v = 0;

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, -0.2f, 1.0f, -2.2f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    panel(0, 120, 160, 120);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    scene();
    panel(160, 120, 160, 120);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    scene();
    glShadeModel(GL_FLAT);
    panel(0, 0, 160, 120);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SINGLE_COLOR);
    scene();
    panel(160, 0, 160, 120);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    scene();

    glGetIntegerv(GL_LIGHT_MODEL_COLOR_CONTROL, &v);
    printf("colour control is separate: %s\n", v == GL_SEPARATE_SPECULAR_COLOR ? "yes" : "no");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
