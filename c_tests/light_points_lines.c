/* light_points_lines: lit points and lines. With two-sided lighting on,
 * points and lines always take the front colour (front material, normal as
 * given), whatever their normal's direction. Top: points (size 6) on a ring
 * whose normals turn from facing the light to facing away; bottom: line
 * segments and a line strip with the same normals, smooth (left) and flat
 * (right, the second vertex of each segment). Front material warm, back
 * material cyan (which must not appear). */
#include "common.h"

#include "light_common.h"

static void ring_points(void)
{
    int i;
    glBegin(GL_POINTS);
    for (i = 0; i < 16; i++) {
        float t = 2 * PI_F * i / 16;
        glNormal3f(sinf(t), 0.0f, cosf(t));
        glVertex3f(1.1f * cosf(t), 0.6f * sinf(t), 0.0f);
    }
    glEnd();
}

static void lines(void)
{
    int i;
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        float t = 2 * PI_F * i / 8;
        glNormal3f(sinf(t), 0.0f, cosf(t));
        glVertex3f(-1.2f, 0.9f - 0.12f * i, 0.0f);
        glNormal3f(-sinf(t), 0.3f, -cosf(t));
        glVertex3f(-0.1f, 0.85f - 0.12f * i, 0.0f);
    }
    glEnd();
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 12; i++) {
        float t = 2 * PI_F * i / 12;
        glNormal3f(sinf(t), 0.0f, cosf(t));
        glVertex3f(0.1f + 0.09f * i, (i & 1) ? 0.8f : -0.1f, 0.0f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 1.0f, 0.0f, 0.3f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.2f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.6f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.4f, 0.4f, 0.4f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 8.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.0f, 0.3f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.0f, 0.9f, 0.9f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glPointSize(6.0f);

    panel(0, 120, 160, 120);
    glTranslatef(0.0f, 0.0f, -2.5f);
    ring_points();
    panel(160, 120, 160, 120);
    glShadeModel(GL_FLAT);
    glTranslatef(0.0f, 0.0f, -2.5f);
    ring_points();
    glShadeModel(GL_SMOOTH);

    panel(0, 0, 160, 120);
    glTranslatef(0.0f, -0.3f, -2.5f);
    lines();
    panel(160, 0, 160, 120);
    glShadeModel(GL_FLAT);
    glTranslatef(0.0f, -0.3f, -2.5f);
    lines();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
