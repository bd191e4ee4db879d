/* light_spot: spotlights on a finely tessellated wall (100 x 75 quads per
 * panel) so the cone edge shows. A point is lit when the cosine between the
 * spot axis and the light-to-point direction is above cos(cutoff); the spot
 * factor is that cosine to the power of the exponent. Panels (4 x 2, top
 * left first): cutoff 30 exp 0; cutoff 15 exp 0; cutoff 45 exp 10; cutoff 60
 * exp 100; cutoff 90 exp 10 with the light close and grazing; cutoff 180
 * (the exponent 100 is ignored) with a sphere; an unnormalized spot
 * direction (0.5, -1, -8) set under a rotated modelview, cutoff 25 exp 20,
 * with a sphere; cutoff 90 exp 128. */
#include "common.h"

#include "light_common.h"

static void spot(float cutoff, float exponent, float x, float y, float z,
                 float dx, float dy, float dz)
{
    light4(GL_LIGHT0, GL_POSITION, x, y, z, 1.0f);
    {
        float d[3];
        d[0] = dx; d[1] = dy; d[2] = dz;
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, cutoff);
    glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, exponent);
}

static void wall(void)
{
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -3.0f);
    plane(3.2f, 2.4f, 100, 75);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.05f, 0.05f, 0.05f);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 0.9f, 0.7f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.9f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    panel(0, 120, 80, 120);
    spot(30.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f, 0.0f, -1.0f);
    wall();

    panel(80, 120, 80, 120);
    spot(15.0f, 0.0f, -0.5f, 0.5f, -0.5f, 0.3f, -0.2f, -1.0f);
    wall();

    panel(160, 120, 80, 120);
    spot(45.0f, 10.0f, 0.0f, 0.0f, -1.5f, 0.2f, 0.1f, -1.0f);
    wall();

    panel(240, 120, 80, 120);
    spot(60.0f, 100.0f, 0.0f, 0.0f, -2.0f, -0.1f, 0.0f, -1.0f);
    wall();

    panel(0, 0, 80, 120);
    spot(90.0f, 10.0f, -1.2f, 0.0f, -2.9f, 1.0f, 0.0f, -0.1f);
    wall();

    panel(80, 0, 80, 120);
    spot(180.0f, 100.0f, 0.0f, 1.0f, 0.0f, 0.0f, -2.0f, -8.0f);
    wall();
    glPushMatrix();
    glTranslatef(0.3f, -0.3f, -2.4f);
    sphere(0.4f, 32, 24);
    glPopMatrix();

    panel(160, 0, 80, 120);
    glPushMatrix();
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    spot(25.0f, 20.0f, -0.5f, 0.8f, 0.0f, 0.5f, -1.0f, -8.0f);
    glPopMatrix();
    wall();
    glPushMatrix();
    glTranslatef(0.2f, -0.2f, -2.4f);
    sphere(0.4f, 32, 24);
    glPopMatrix();

    panel(240, 0, 80, 120);
    spot(90.0f, 128.0f, 0.3f, -0.2f, -1.0f, -0.2f, 0.1f, -1.0f);
    wall();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
