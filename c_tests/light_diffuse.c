/* light_diffuse: Lambert diffuse reflection only (no ambient, no specular):
 * colour = m_d * l_d * max(n.L, 0). Top row: a sphere under a directional
 * light from the upper left, a sphere under a close positional light, and
 * the default GL_LIGHT0 (directional along +z, white) on a sphere with the
 * default material (diffuse 0.8). Bottom row: a finely tessellated floor under
 * a positional light (n.L falls off with the angle), and two coloured lights
 * on one sphere (diffuse terms add per channel). */
#include "common.h"

#include "light_common.h"

static void diffuse_only(float r, float g, float b)
{
    mat4(GL_FRONT, GL_AMBIENT, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, r, g, b, 1.0f);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.0f, 0.0f, 0.0f);

    /* Directional light from the upper left, in eye coordinates. */
    panel(0, 120, 106, 120);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    diffuse_only(0.9f, 0.6f, 0.2f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    /* Positional light just right of the sphere. */
    panel(106, 120, 107, 120);
    light4(GL_LIGHT0, GL_POSITION, 1.6f, 0.3f, -2.2f, 1.0f);
    diffuse_only(0.3f, 0.8f, 0.9f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    /* Default light 0 direction and the default material's diffuse 0.8. */
    panel(213, 120, 107, 120);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.0f, 40, 30);

    /* A floor under a positional light (set in the floor's frame). */
    panel(0, 0, 160, 120);
    diffuse_only(0.9f, 0.9f, 0.9f);
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.8f, 0.0f, 1.0f);
    floor_plane(5.0f, 5.0f, 48, 48);

    /* Two coloured directional lights on one sphere. */
    panel(160, 0, 160, 120);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 0.2f, 0.5f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.2f, 0.1f, 1.0f);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT1, GL_POSITION, 1.0f, 0.5f, 0.5f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.1f, 0.4f, 1.0f, 1.0f);
    diffuse_only(0.8f, 0.8f, 0.8f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(1.1f, 40, 30);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
