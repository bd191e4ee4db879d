/* light_ambient_emission: the scene colour e_cm + a_cm * a_cs (emission plus
 * material ambient times GL_LIGHT_MODEL_AMBIENT) and the lights' ambient
 * terms. Panels (3 x 2, top left first): lighting on with no light enabled
 * (global ambient only, flat discs of colour); a coloured global ambient
 * (0.1, 0.3, 0.6) plus one light; emission only (global ambient 0, the light
 * disabled) with emission (0.3, 0.1, 0.5); emission plus everything;
 * emission above 1 and a negative light ambient (clamped after the sum);
 * a light's ambient term (0.4, 0.2, 0) which also reaches the side facing
 * away from the light, with an attenuated positional light so the ambient
 * term is attenuated too. Alpha is the material diffuse alpha. */
#include "common.h"

#include "light_common.h"

static void scene(void)
{
    glTranslatef(0.0f, -0.3f, -3.5f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    floor_plane(3.0f, 3.0f, 24, 24);
    glTranslatef(0.0f, 0.8f, 0.0f);
    sphere(0.8f, 32, 24);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    float px[4];

    start();
    mat4(GL_FRONT, GL_AMBIENT, 0.8f, 0.6f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);

    /* Lighting on, no lights: emission + ambient * global ambient. */
    panel(0, 120, 106, 120);
    model_ambient(0.5f, 0.5f, 0.5f);
    scene();

    panel(106, 120, 107, 120);
    model_ambient(0.1f, 0.3f, 0.6f);
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 1.0f, 0.0f);
    scene();

    panel(213, 120, 107, 120);
    glDisable(GL_LIGHT0);
    model_ambient(0.0f, 0.0f, 0.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.3f, 0.1f, 0.5f, 1.0f);
    scene();

    panel(0, 0, 106, 120);
    glEnable(GL_LIGHT0);
    model_ambient(0.2f, 0.2f, 0.2f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    scene();

    panel(106, 0, 107, 120);
    mat4(GL_FRONT, GL_EMISSION, 1.5f, -0.2f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_AMBIENT, -0.3f, 0.2f, -0.5f, 1.0f);
    scene();

    panel(213, 0, 107, 120);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 0.25f);
    model_ambient(0.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.4f, 0.2f, 0.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 1.5f, 2.0f, -2.0f, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    scene();

    /* The alpha channel holds the diffuse alpha (0.25) on the last sphere. */
    glReadPixels(266, 60, 1, 1, GL_RGBA, GL_FLOAT, px);
    printf("alpha: %s\n", px[3] > 0.24f && px[3] < 0.26f ? "0.25" : "other");

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
