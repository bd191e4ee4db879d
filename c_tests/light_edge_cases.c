/* light_edge_cases: corner cases of the lighting equation. Panels (3 x 2,
 * top left first): a spotlight with cutoff 90 over a floor, so a row of
 * floor vertices lies exactly 90 degrees off the axis (not lit: the cosine
 * must be above cos 90 = 0; the floor is given in eye coordinates so the
 * cosine there is exactly 0); the same with a wall and a column of
 * vertices exactly 90 degrees off a spot axis along +x; a zero normal with
 * GL_NORMALIZE on; a positional light given with w = -1; a spotlight with
 * cutoff 45 whose cone edge passes exactly through a column of vertices;
 * normals pointing away from a light with shininess 128 and a large
 * specular (no specular where n.L <= 0). */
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
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 10.0f);

    /* Cutoff 90: the light at (0, 0.5, -3) points along -z; the floor
     * y = -0.6 is given in eye coordinates, and its vertices at z = -3 are
     * exactly 90 degrees off the axis. */
    panel(0, 120, 106, 120);
    {
        float d[3] = { 0.0f, 0.0f, -1.0f };
        int i, j;
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.5f, -3.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 90.0f);
        for (i = 0; i < 8; i++) {
            float z0 = -1.5f - 0.5f * i, z1 = -2.0f - 0.5f * i;
            glBegin(GL_QUAD_STRIP);
            glNormal3f(0.0f, 1.0f, 0.0f);
            for (j = 0; j <= 8; j++) {
                float x = -2.0f + 0.5f * j;
                glVertex3f(x, -0.6f, z1);
                glVertex3f(x, -0.6f, z0);
            }
            glEnd();
        }
    }

    /* Cutoff 90 along +x from (0, 0, -2): the wall's vertex column x = 0 at
     * z = -3 is exactly 90 degrees off the axis. */
    panel(106, 120, 107, 120);
    {
        float d[3] = { 1.0f, 0.0f, 0.0f };
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, -2.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
    }
    glTranslatef(0.0f, 0.0f, -3.0f);
    plane(3.0f, 2.0f, 8, 4);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);

    /* Zero normals with GL_NORMALIZE. */
    panel(213, 120, 107, 120);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_NORMALIZE);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 0.0f);
    glVertex3f(-1.0f, -0.2f, 0.0f);
    glVertex3f(0.0f, -0.2f, 0.0f);
    glVertex3f(0.0f, 0.8f, 0.0f);
    glVertex3f(-1.0f, 0.8f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.1f, -0.2f, 0.0f);
    glNormal3f(0.0f, 0.0f, 0.0f);
    glVertex3f(1.1f, -0.2f, 0.0f);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(1.1f, 0.8f, 0.0f);
    glVertex3f(0.1f, 0.8f, 0.0f);
    glEnd();
    glDisable(GL_NORMALIZE);

    /* w = -1: (-1.5, -1, 1, -1) is the point (1.5, 1, -1). */
    panel(0, 0, 106, 120);
    light4(GL_LIGHT0, GL_POSITION, -1.5f, -1.0f, 1.0f, -1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.3f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere(0.9f, 24, 18);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.0f);

    /* Cutoff 45 with the cone edge through the vertex column x = 1 of a wall
     * 1 unit in front of the light. */
    panel(106, 0, 107, 120);
    {
        float d[3] = { 0.0f, 0.0f, -1.0f };
        light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, -2.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, d);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    }
    glTranslatef(0.0f, 0.0f, -3.0f);
    plane(3.0f, 2.0f, 6, 4);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);

    /* Facing away from the light. */
    panel(213, 0, 107, 120);
    light4(GL_LIGHT0, GL_SPECULAR, 4.0f, 4.0f, 4.0f, 1.0f);
    light4(GL_LIGHT0, GL_POSITION, 0.0f, 0.0f, -1.0f, 0.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 128.0f);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(60.0f, 0.0f, 1.0f, 0.0f);
    sphere(0.9f, 24, 18);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
