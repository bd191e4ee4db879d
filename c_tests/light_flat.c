/* light_flat: glShadeModel(GL_FLAT) on lit meshes - each polygon takes the
 * lit colour of its provoking vertex (quad strip: the last vertex of each
 * quad, 2i+2; triangles: 3i; GL_POLYGON: the first). Left: smooth; right:
 * flat. Top: a coarse sphere with a specular highlight (quad strips).
 * Bottom: a lit triangle fan (a cone) and a lit GL_POLYGON with a
 * different normal at each vertex. */
#include "common.h"

#include "light_common.h"

static void cone(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 10; i++) {
        float t0 = 2 * PI_F * i / 10, t1 = 2 * PI_F * (i + 1) / 10;
        glNormal3f(0.0f, 1.0f, 0.0f);
        glVertex3f(0.0f, 0.6f, 0.0f);
        glNormal3f(0.9f * sinf(t0), 0.45f, 0.9f * cosf(t0));
        glVertex3f(0.5f * sinf(t0), -0.4f, 0.5f * cosf(t0));
        glNormal3f(0.9f * sinf(t1), 0.45f, 0.9f * cosf(t1));
        glVertex3f(0.5f * sinf(t1), -0.4f, 0.5f * cosf(t1));
    }
    glEnd();
}

static void polygon(void)
{
    int i;
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        float t = 2 * PI_F * i / 6;
        glNormal3f(0.6f * cosf(t), 0.6f * sinf(t), 0.8f);
        glVertex3f(0.5f * cosf(t), 0.5f * sinf(t), 0.0f);
    }
    glEnd();
}

static void scene(void)
{
    glPushMatrix();
    glTranslatef(0.0f, 0.55f, -3.0f);
    sphere(0.6f, 12, 8);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(-0.4f, -0.65f, -3.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    cone();
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.55f, -0.65f, -3.0f);
    polygon();
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT1, GL_POSITION, 1.0f, -0.5f, -1.0f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.2f, 0.3f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.8f, 0.5f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 16.0f);

    panel(0, 0, 160, 240);
    glShadeModel(GL_SMOOTH);
    scene();
    panel(160, 0, 160, 240);
    glShadeModel(GL_FLAT);
    scene();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
