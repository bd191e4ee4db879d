/* light_color_material: every glColorMaterial mode (columns: GL_AMBIENT,
 * GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_AMBIENT_AND_DIFFUSE) for every
 * face (rows, top first: GL_FRONT, GL_BACK, GL_FRONT_AND_BACK), with
 * two-sided lighting so both faces show: an open cylinder whose outside is
 * the front and inside the back, with a per-vertex glColor going round it.
 * The untracked parameters keep the materials set before (front warm grey,
 * back cool grey); the tracked one follows the vertex colour. After the grid
 * the materials are read back: glColorMaterial copies the current colour
 * into the tracked parameters, and the last colour given stays there.
 *
 * Avoided on purpose, because Mesa 22.3 llvmpipe departs from the spec
 * there: (1) glColor inside glBegin/glEnd with a GL_BACK-only mode other
 * than GL_EMISSION (Mesa takes only the red channel of the back material
 * from the colour), so the GL_BACK row sets one glColor per cylinder,
 * outside glBegin; (2) Mesa replays glMaterial calls made outside
 * glBegin/glEnd at the next flush, over the tracked parameters, and
 * re-applies the current colour only when it changed, so each cylinder of
 * that row gets a different colour, and the materials are read back once
 * (which flushes) before glEnable(GL_COLOR_MATERIAL). */
#include "common.h"

#include "light_common.h"

static const GLenum modes[5] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR,
                                 GL_EMISSION, GL_AMBIENT_AND_DIFFUSE };
static const GLenum faces[3] = { GL_FRONT, GL_BACK, GL_FRONT_AND_BACK };

static void coloured_cylinder(float r, float h, int slices, int per_vertex, int cell)
{
    int j;
    if (!per_vertex)
        glColor4f(0.9f, 0.2f + 0.15f * cell, 0.6f, 1.0f);
    glBegin(GL_QUAD_STRIP);
    for (j = 0; j <= slices; j++) {
        float t = 2 * PI_F * j / slices;
        float x = sinf(t), z = cosf(t);
        if (per_vertex)
            glColor4f(0.5f + 0.5f * sinf(t), 0.5f + 0.5f * sinf(t + 2.1f),
                      0.5f + 0.5f * sinf(t + 4.2f), 1.0f);
        glNormal3f(x, 0.0f, z);
        glVertex3f(r * x, h, r * z);
        glVertex3f(r * x, 0.0f, r * z);
    }
    glEnd();
}

static void materials(void)
{
    mat4(GL_FRONT, GL_AMBIENT, 0.2f, 0.15f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.45f, 0.4f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_FRONT, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    mat4(GL_BACK, GL_AMBIENT, 0.1f, 0.15f, 0.2f, 1.0f);
    mat4(GL_BACK, GL_DIFFUSE, 0.35f, 0.4f, 0.5f, 1.0f);
    mat4(GL_BACK, GL_SPECULAR, 0.3f, 0.3f, 0.3f, 1.0f);
    mat4(GL_BACK, GL_EMISSION, 0.0f, 0.0f, 0.0f, 1.0f);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 12.0f);
}

static void print_material(const char *label, GLenum face)
{
    static const GLenum params[4] = { GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION };
    static const char *names[4] = { "ambient", "diffuse", "specular", "emission" };
    char line[64];
    float v[4];
    int i;
    for (i = 0; i < 4; i++) {
        glGetMaterialfv(face, params[i], v);
        sprintf(line, "%s %s", label, names[i]);
        ct_print_floats(line, v, 4);
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    int f, m;

    start();
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    light4(GL_LIGHT0, GL_POSITION, 0.4f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT1, GL_POSITION, -0.5f, 1.0f, -0.3f, 0.0f);
    light4(GL_LIGHT1, GL_DIFFUSE, 0.5f, 0.5f, 0.5f, 1.0f);
    light4(GL_LIGHT1, GL_SPECULAR, 0.7f, 0.7f, 0.7f, 1.0f);
    model_ambient(0.5f, 0.5f, 0.5f);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);

    for (f = 0; f < 3; f++) {
        for (m = 0; m < 5; m++) {
            panel(m * 64, 160 - f * 80, 64, 80);
            materials();
            glColorMaterial(faces[f], modes[m]);
            glEnable(GL_COLOR_MATERIAL);
            glTranslatef(0.0f, -0.3f, -2.2f);
            glRotatef(40.0f, 1.0f, 0.0f, 0.0f);
            coloured_cylinder(0.45f, 0.6f, 36, faces[f] != GL_BACK, m);
            glDisable(GL_COLOR_MATERIAL);
        }
    }

    /* Readback. */
    materials();
    print_material("back before enable", GL_BACK);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glColorMaterial(GL_BACK, GL_SPECULAR);
    glEnable(GL_COLOR_MATERIAL);
    print_material("back after enable", GL_BACK);
    print_material("front untouched", GL_FRONT);
    glColor4f(1.0f, 0.0f, 0.5f, 0.5f);
    print_material("back after glColor", GL_BACK);
    glColorMaterial(GL_FRONT, GL_EMISSION);
    print_material("front after mode change", GL_FRONT);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(0.0f, 0.0f, 0.0f, 1.0f);
    print_material("front after disable", GL_FRONT);
    /* glMaterial on a tracked parameter while enabled. */
    print_material("front after colour while disabled", GL_FRONT);
    glColor4f(0.5f, 0.5f, 0.5f, 1.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    mat4(GL_FRONT, GL_DIFFUSE, 0.0f, 1.0f, 0.0f, 1.0f);
    print_material("front glMaterial on tracked", GL_FRONT);
    glDisable(GL_COLOR_MATERIAL);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
