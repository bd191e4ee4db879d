/* light_eight: all eight lights at once (GL_MAX_LIGHTS is at least 8), each
 * a different colour and kind: directional, positional, attenuated and
 * spot, with ambient, diffuse and specular parts. A sphere and a floor,
 * then (right half) the same with lights 2, 5 and 7 disabled. */
#include "common.h"

#include "light_common.h"

static const float colours[8][3] = {
    { 0.8f, 0.1f, 0.1f }, { 0.1f, 0.7f, 0.1f }, { 0.1f, 0.2f, 0.9f }, { 0.6f, 0.6f, 0.0f },
    { 0.0f, 0.5f, 0.6f }, { 0.6f, 0.0f, 0.6f }, { 0.5f, 0.3f, 0.1f }, { 0.3f, 0.3f, 0.3f },
};

static void lights(void)
{
    int i;
    for (i = 0; i < 8; i++) {
        GLenum l = GL_LIGHT0 + i;
        float a = 2 * PI_F * i / 8;
        const float *c = colours[i];
        light4(l, GL_AMBIENT, 0.05f * c[0], 0.05f * c[1], 0.05f * c[2], 1.0f);
        light4(l, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
        light4(l, GL_SPECULAR, 0.5f + 0.5f * c[0], 0.5f + 0.5f * c[1], 0.5f + 0.5f * c[2], 1.0f);
        if (i % 4 == 0) {
            light4(l, GL_POSITION, cosf(a), 1.0f, sinf(a), 0.0f);
        } else {
            light4(l, GL_POSITION, 2.0f * cosf(a), 1.0f + 0.2f * i, 2.0f * sinf(a), 1.0f);
            if (i % 4 == 2) {
                glLightf(l, GL_LINEAR_ATTENUATION, 0.2f);
                glLightf(l, GL_QUADRATIC_ATTENUATION, 0.1f);
            }
            if (i % 4 == 3) {
                float d[3];
                d[0] = -cosf(a); d[1] = -1.0f; d[2] = -sinf(a);
                glLightfv(l, GL_SPOT_DIRECTION, d);
                glLightf(l, GL_SPOT_CUTOFF, 40.0f);
                glLightf(l, GL_SPOT_EXPONENT, 5.0f);
            }
        }
        glEnable(l);
    }
}

static void objects(void)
{
    mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.2f, 0.2f, 0.2f, 1.0f);
    floor_plane(5.0f, 5.0f, 50, 50);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glTranslatef(0.0f, 0.7f, 0.0f);
    sphere(0.7f, 40, 30);
}

static void scene(void)
{
    glTranslatef(0.0f, -0.6f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    lights();
    objects();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    GLint max_lights = 0;

    start();
    model_ambient(0.05f, 0.05f, 0.05f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    panel(0, 0, 160, 240);
    scene();
    panel(160, 0, 160, 240);
    glDisable(GL_LIGHT2);
    glDisable(GL_LIGHT5);
    glDisable(GL_LIGHT7);
    glTranslatef(0.0f, -0.6f, -4.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    objects();

    glGetIntegerv(GL_MAX_LIGHTS, &max_lights);
    printf("GL_MAX_LIGHTS >= 8: %s\n", max_lights >= 8 ? "yes" : "no");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
