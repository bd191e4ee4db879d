/* light_shininess_zero: shininess 0 makes (n.h)^0 = 1, so the specular term
 * is the constant m_s * l_s wherever n.L > 0 (GL 2.1 2.14.1: the specular
 * term is zero only when n.L <= 0). Panels (2 x 2): a directional light;
 * a positional light with a tiny linear attenuation (1 + 0.001 d); a
 * spotlight with cutoff 90; a directional light with two-sided lighting and
 * a back shininess of 10 (the front's exponent is still 0). Diffuse is dim
 * so the specular disc and its hard edge at n.L = 0 show. */
#include "common.h"

#include "light_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    float down[3] = { 0.0f, 0.0f, -1.0f };

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.05f, 0.05f, 0.05f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.5f, 0.3f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, 0.5f, 0.5f, 0.8f, 1.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 0.0f);

    panel(0, 120, 160, 120);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.6f, 0.5f, 0.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    panel(160, 120, 160, 120);
    light4(GL_LIGHT0, GL_POSITION, 1.5f, 1.0f, -2.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.001f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    panel(0, 0, 160, 120);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, down);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    panel(160, 0, 160, 120);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 0.6f, 0.5f, 0.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glMaterialf(GL_BACK, GL_SHININESS, 10.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
