/* light_two_side: GL_LIGHT_MODEL_TWO_SIDE with different front (warm) and
 * back (cool) materials. An open cylinder seen from above shows its inside
 * (back faces) and a folded strip (triangle strip zigzag) shows both sides.
 * Panels (2 x 2): two-sided off (back faces lit with the front material and
 * the outward normal); two-sided on (back faces: back material and -n);
 * two-sided on with glFrontFace(GL_CW) (the roles of the faces swap); and
 * two-sided on with the back material set through GL_FRONT_AND_BACK and then
 * GL_BACK's diffuse overridden, lit by a positional light inside the
 * cylinder. */
#include "common.h"

#include "light_common.h"

/* An open cylinder of radius r around y, from y = 0 to h, outward normals,
 * CCW seen from outside. */
static void cylinder(float r, float h, int slices)
{
    int j;
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; j++) {
        float t = 2 * PI_F * j / slices;
        float x = sinf(t), z = cosf(t);
        glNormal3f(x, 0.0f, z);
        glVertex3f(r * x, h, r * z);
        glVertex3f(r * x, 0.0f, r * z);
    }
    glEnd();
}

/* A zigzag strip folded along x, facing +z on average. */
static void folded_strip(void)
{
    int i;
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i <= 8; i++) {
        float x = -1.2f + 0.3f * i;
        float z = (i & 1) ? -0.25f : 0.25f;
        float nx = (i & 1) ? 0.5f : -0.5f;
        glNormal3f(nx, 0.0f, 0.866f);
        glVertex3f(x, 0.5f, z);
        glVertex3f(x, -0.5f, z);
    }
    glEnd();
}

static void scene(void)
{
    glTranslatef(0.0f, -0.2f, -2.6f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-0.55f, -0.2f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    cylinder(0.6f, 0.9f, 40);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.75f, 0.2f, 0.3f);
    glRotatef(-35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glScalef(0.5f, 0.8f, 0.8f);
    glEnable(GL_NORMALIZE);
    folded_strip();
    glDisable(GL_NORMALIZE);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, 0.5f, 1.0f, 1.0f, 0.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.3f, 0.1f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.9f, 0.5f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.1f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.2f, 0.5f, 0.9f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.9f, 0.9f, 0.2f, 1.0f);
    glMaterialf(GL_BACK, GL_SHININESS, 5.0f);

    panel(0, 120, 160, 120);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_FALSE);
    scene();

    panel(160, 120, 160, 120);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    scene();

    panel(0, 0, 160, 120);
    glFrontFace(GL_CW);
    scene();
    glFrontFace(GL_CCW);

    panel(160, 0, 160, 120);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.9f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 60.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.3f, 0.9f, 0.6f, 1.0f);
    glPushMatrix();
    glTranslatef(-0.55f, 0.1f, -2.6f);
    light4(GL_LIGHT1, GL_POSITION, 0.0f, 0.0f, 0.0f, 1.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);
    glPopMatrix();
    glEnable(GL_LIGHT1);
    scene();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
