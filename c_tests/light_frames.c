/* light_frames: the lecture's "uwagi ogólne" - a light's position and spot
 * direction go through the modelview current at glLightfv. Three columns,
 * each the same scene (a floor, a sphere, and a small sphere orbiting it)
 * seen from three camera angles (rows). Left: the light fixed to the eye
 * (set with the identity modelview: it moves with the camera, a headlamp);
 * middle: fixed to the scene (set after the view transform); right: fixed to
 * the orbiting object (set after the object's transform, a spot pointing
 * down its local -y, so the lit spot on the floor follows the object). */
#include "common.h"

#include "light_common.h"

static void view(int angle)
{
    glTranslatef(0.0f, -0.2f, -4.0f);
    glRotatef(25.0f + 10.0f * angle, 1.0f, 0.0f, 0.0f);
    glRotatef(-40.0f + 40.0f * angle, 0.0f, 1.0f, 0.0f);
}

static void object_transform(int angle)
{
    glRotatef(60.0f * angle, 0.0f, 1.0f, 0.0f);
    glTranslatef(1.0f, 1.2f, 0.0f);
}

static void place_light(int mode, int angle)
{
    float spot_down[3] = { 0.0f, -1.0f, 0.0f };
    float spot_ahead[3] = { 0.0f, 0.0f, -1.0f };
    glPushMatrix();
    if (mode == 0) {
        glLoadIdentity();
        light4(GL_LIGHT0, GL_POSITION, 0.5f, 0.5f, 0.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_ahead);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    } else if (mode == 1) {
        light4(GL_LIGHT0, GL_POSITION, -1.0f, 2.0f, 1.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_ahead);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180.0f);
    } else {
        object_transform(angle);
        light4(GL_LIGHT0, GL_POSITION, 0.0f, -0.3f, 0.0f, 1.0f);
        glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, spot_down);
        glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 35.0f);
        glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 4.0f);
    }
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    int mode, angle;

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.1f, 0.1f, 0.1f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);

    for (mode = 0; mode < 3; mode++) {
        for (angle = 0; angle < 3; angle++) {
            panel(mode * 106 + (mode > 0), 160 - angle * 80, 106, 80);
            view(angle);
            place_light(mode, angle);
            mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.6f, 0.5f, 1.0f);
            floor_plane(5.0f, 5.0f, 40, 40);
            mat4(GL_FRONT, GL_DIFFUSE, 0.3f, 0.5f, 0.9f, 1.0f);
            glPushMatrix();
            glTranslatef(0.0f, 0.5f, 0.0f);
            sphere(0.5f, 32, 24);
            glPopMatrix();
            mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.4f, 0.2f, 1.0f);
            glPushMatrix();
            object_transform(angle);
            sphere(0.2f, 16, 12);
            glPopMatrix();
        }
    }

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
