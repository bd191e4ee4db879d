/* light_attenuation: 1 / (k_c + k_l d + k_q d^2) with d the eye-space
 * distance from the vertex to a positional light. Panels (3 x 2, top left
 * first): k_c = 2.5 alone; k_l = 0.8 alone; k_q = 0.5 alone; all three
 * (0.3, 0.3, 0.2); a directional light with k_q = 1 (attenuation applies to
 * positional lights only, so it is unattenuated); and a positional light
 * given with w = 2 (position (0.6, 2, 1.6, 2), i.e. the point (0.3, 1, 0.8))
 * with k_l = 0.8. Each panel: a finely tessellated floor and a sphere,
 * ambient light 0.3 (attenuated too), diffuse 1.6, specular 1. */
#include "common.h"

#include "light_common.h"

static void scene(float kc, float kl, float kq, float w)
{
    glTranslatef(0.0f, -0.6f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.3f * (w == 0.0f ? 1.0f : w),
           1.0f * (w == 0.0f ? 1.0f : w), 0.8f * (w == 0.0f ? 1.0f : w), w);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, kc);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, kl);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, kq);
    floor_plane(5.0f, 5.0f, 50, 50);
    glTranslatef(-0.6f, 0.5f, -0.4f);
    sphere(0.5f, 32, 24);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.3f, 0.3f, 0.3f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.6f, 1.6f, 1.6f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 1.0f, 1.0f, 1.0f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.4f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.6f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);

    panel(0, 120, 106, 120);
    scene(2.5f, 0.0f, 0.0f, 1.0f);
    panel(106, 120, 107, 120);
    scene(0.0f, 0.8f, 0.0f, 1.0f);
    panel(213, 120, 107, 120);
    scene(0.0f, 0.0f, 0.5f, 1.0f);
    panel(0, 0, 106, 120);
    scene(0.3f, 0.3f, 0.2f, 1.0f);
    panel(106, 0, 107, 120);
    scene(0.0f, 0.0f, 1.0f, 0.0f);
    panel(213, 0, 107, 120);
    scene(0.0f, 0.8f, 0.0f, 2.0f);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
