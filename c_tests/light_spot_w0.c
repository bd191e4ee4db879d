/* light_spot_w0: a directional light (w = 0) with a spot cutoff. The spec
 * computes the spot factor from the direction VP_pli, which for a directional
 * light is the same for every vertex: the whole object is either inside the
 * cone (lit, scaled by the exponent's power) or outside (ambient only).
 * Panels (2 x 2): direction (0, 0, 1) with the spot axis (0, 0, -1),
 * cutoff 30, exp 10 (inside, factor 1); axis (0, -1, -1), cutoff 30
 * (outside); axis (0, -0.3, -1), cutoff 30, exp 50 (inside, 0.958^50);
 * axis (0, 0, 1), cutoff 90 (behind: outside). Each: a sphere and a floor. */
#include "common.h"

#include "light_common.h"

static void scene(float ax, float ay, float az, float cutoff, float exponent)
{
    float d[3];
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    d[0] = ax; d[1] = ay; d[2] = az;
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
    glTranslatef(0.0f, -0.5f, -4.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    floor_plane(4.0f, 4.0f, 20, 20);
    glTranslatef(0.0f, 0.8f, 0.0f);
    sphere(0.8f, 32, 24);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.7f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);

    panel(0, 120, 160, 120);
    scene(0.0f, 0.0f, -1.0f, 30.0f, 10.0f);
    panel(160, 120, 160, 120);
    scene(0.0f, -1.0f, -1.0f, 30.0f, 0.0f);
    panel(0, 0, 160, 120);
    scene(0.0f, -0.3f, -1.0f, 30.0f, 50.0f);
    panel(160, 0, 160, 120);
    scene(0.0f, 0.0f, 1.0f, 90.0f, 0.0f);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
