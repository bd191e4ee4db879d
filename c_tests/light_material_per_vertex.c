/* light_material_per_vertex: glMaterial between glBegin and glEnd applies
 * from the next vertex on. Top left: a wide quad strip whose diffuse colour
 * changes at every vertex pair (a rainbow, Gouraud-interpolated). Top
 * right: a sphere whose diffuse, specular and shininess change per stack
 * inside each strip. Bottom left: emission and ambient changing per vertex
 * on a strip, lit by a dim light. Bottom right: two-sided lighting on a
 * curved strip with GL_FRONT_AND_BACK's diffuse changing per vertex (the
 * back ambient differs). After the strips, the material left current is the
 * last one set.
 *
 * Avoided on purpose: a per-vertex glMaterial(GL_BACK, ...) of ambient,
 * diffuse or specular alone. Mesa 22.3 llvmpipe computes such a back colour
 * with only its red channel from the back material (green and blue come out
 * of the front face's computation), which the spec does not allow. */
#include "common.h"

#include "light_common.h"

static void rainbow(float t, float *rgb)
{
    rgb[0] = 0.5f + 0.5f * sinf(t);
    rgb[1] = 0.5f + 0.5f * sinf(t + 2.1f);
    rgb[2] = 0.5f + 0.5f * sinf(t + 4.2f);
}

static void sphere_changing(float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        float p0 = -PI_F / 2 + PI_F * i / stacks;
        float p1 = -PI_F / 2 + PI_F * (i + 1) / stacks;
        float c[3];
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            float t = 2 * PI_F * j / slices;
            float x1 = cosf(p1) * sinf(t), y1 = sinf(p1), z1 = cosf(p1) * cosf(t);
            float x0 = cosf(p0) * sinf(t), y0 = sinf(p0), z0 = cosf(p0) * cosf(t);
            rainbow(p1 * 3.0f, c);
            mat4(GL_FRONT, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
            mat4(GL_FRONT, GL_SPECULAR, 1.0f - c[0], 1.0f - c[1], 1.0f - c[2], 1.0f);
            glMaterialf(GL_FRONT, GL_SHININESS, 4.0f + 8.0f * (i % 8));
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            rainbow(p0 * 3.0f, c);
            mat4(GL_FRONT, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
            mat4(GL_FRONT, GL_SPECULAR, 1.0f - c[0], 1.0f - c[1], 1.0f - c[2], 1.0f);
            glMaterialf(GL_FRONT, GL_SHININESS, 4.0f + 8.0f * ((i + 7) % 8));
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    float c[3], v[4];
    int i;

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, -0.5f, 0.8f, 1.0f, 0.0f);
    mat4(GL_FRONT_AND_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 10.0f);

    /* Rainbow strip. */
    panel(0, 120, 160, 120);
    glTranslatef(0.0f, 0.0f, -2.5f);
    glBegin(GL_QUAD_STRIP);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i <= 12; i++) {
        float x = -1.5f + 3.0f * i / 12;
        rainbow(i * 0.6f, c);
        mat4(GL_FRONT, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
        glNormal3f(0.3f * sinf(i * 0.9f), 0.2f, 0.93f);
        glVertex3f(x, 0.8f, 0.0f);
        glVertex3f(x, -0.8f, 0.0f);
    }
    glEnd();

    /* Sphere with materials changing inside each strip. */
    panel(160, 120, 160, 120);
    glTranslatef(0.0f, 0.0f, -3.0f);
    sphere_changing(1.1f, 36, 24);
    glGetMaterialfv(GL_FRONT, GL_SHININESS, v);
    ct_print_floats("shininess after the sphere", v, 1);

    /* Emission and ambient per vertex. */
    panel(0, 0, 160, 120);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.3f, 0.3f, 0.3f, 1.0f);
    glTranslatef(0.0f, 0.0f, -2.5f);
    glBegin(GL_TRIANGLE_STRIP);
    glNormal3f(0.0f, 0.0f, 1.0f);
    for (i = 0; i <= 10; i++) {
        float x = -1.5f + 3.0f * i / 10;
        rainbow(i * 0.7f, c);
        mat4(GL_FRONT, GL_EMISSION, 0.5f * c[0], 0.5f * c[1], 0.5f * c[2], 1.0f);
        glVertex3f(x, 0.8f, 0.0f);
        mat4(GL_FRONT, GL_AMBIENT, c[2], c[0], c[1], 1.0f);
        glVertex3f(x, -0.8f, 0.0f);
    }
    glEnd();
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glGetMaterialfv(GL_FRONT, GL_AMBIENT, v);
    ct_print_floats("ambient after the strip", v, 4);

    /* Two-sided, back diffuse per vertex. */
    panel(160, 0, 160, 120);
    light4(GL_LIGHT0, GL_DIFFUSE, 1.0f, 1.0f, 1.0f, 1.0f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    mat4(GL_BACK, GL_AMBIENT, 0.3f, 0.0f, 0.4f, 1.0f);
    glTranslatef(0.0f, 0.0f, -2.5f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(150.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 12; i++) {
        float t = -2.6f + 5.2f * i / 12;
        rainbow(i * 0.8f, c);
        mat4(GL_FRONT_AND_BACK, GL_DIFFUSE, c[0], c[1], c[2], 1.0f);
        glNormal3f(sinf(t), 0.0f, cosf(t));
        glVertex3f(0.8f * sinf(t), 0.7f, 0.8f * cosf(t));
        glVertex3f(0.8f * sinf(t), -0.7f, 0.8f * cosf(t));
    }
    glEnd();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
