/* light_attenuation_zero: all three attenuation factors 0, which the spec
 * allows (no error) but which makes the attenuation 1/0. Left: a sphere
 * whose material has zero channels (diffuse blue 0, light ambient 0);
 * right: the same with a nonzero light ambient. What comes out is whatever
 * the implementation's infinities and NaNs clamp to; the test records
 * Mesa's answer. */
#include "common.h"

#include "light_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.1f, 0.1f, 0.1f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.6f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.0f);

    panel(0, 0, 160, 240);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 0.0f, 1.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(0.9f, 24, 18);

    panel(160, 0, 160, 240);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.2f, 0.2f, 0.2f, 1.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(0.9f, 24, 18);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
