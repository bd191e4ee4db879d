/* light_local_viewer: GL_LIGHT_MODEL_LOCAL_VIEWER. Infinite viewer (top):
 * the half vector uses the direction (0, 0, 1); local viewer (bottom): the
 * direction from the vertex to the eye at the origin. A row of three shiny
 * spheres spread sideways (highlights shift on the outer ones) over a shiny,
 * finely tessellated floor, lit by a directional light (left part) and a
 * positional light (right part, GL_LIGHT1). */
#include "common.h"

#include "light_common.h"

static void scene(void)
{
    int i;
    glTranslatef(0.0f, -0.7f, -4.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 1.0f, 0.3f, 0.0f);
    light4(GL_LIGHT1, GL_POSITION, 2.0f, 1.0f, -1.0f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.2f, 0.3f, 0.5f, 1.0f);
    floor_plane(12.0f, 6.0f, 96, 48);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.2f, 0.2f, 1.0f);
    for (i = -1; i <= 1; i++) {
        glPushMatrix();
        glTranslatef(2.2f * i, 0.6f, 0.0f);
        sphere(0.6f, 40, 30);
        glPopMatrix();
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.7f, 0.7f, 0.7f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.5f, 0.3f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 1.0f, 1.0f, 0.6f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.9f, 0.9f, 0.9f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);

    panel(0, 120, 320, 120);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_FALSE);
    scene();
    panel(0, 0, 320, 120);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);
    scene();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
