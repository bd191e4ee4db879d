/* cull: glCullFace(GL_FRONT / GL_BACK / GL_FRONT_AND_BACK) and culling off,
 * under glFrontFace(GL_CCW) (top row) and GL_CW (bottom row); each tile has a
 * CCW triangle (red), a CW triangle (blue), a strip, a CW quad, a polygon
 * mirrored by glScalef(-1, 1, 1), and a point and a line (never culled). */
#include "common.h"

static void contents(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); /* counter-clockwise */
    glVertex2f(5.0f, 70.0f);
    glVertex2f(35.0f, 70.0f);
    glVertex2f(20.0f, 110.0f);
    glColor3f(0.0f, 0.0f, 1.0f); /* clockwise */
    glVertex2f(40.0f, 70.0f);
    glVertex2f(60.0f, 110.0f);
    glVertex2f(75.0f, 70.0f);
    glEnd();
    /* Strip: every triangle counter-clockwise in GL's strip convention. */
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3f(0.0f, 0.4f + (i % 2) * 0.6f, 0.0f);
        glVertex2f(5.0f + (i / 2) * 10.0f, (i % 2) ? 65.0f : 45.0f);
    }
    glEnd();
    glBegin(GL_QUADS); /* clockwise */
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(45.0f, 45.0f);
    glVertex2f(45.0f, 65.0f);
    glVertex2f(75.0f, 65.0f);
    glVertex2f(75.0f, 45.0f);
    glEnd();
    /* Counter-clockwise in object space, mirrored to clockwise. */
    glPushMatrix();
    glTranslatef(80.0f, 0.0f, 0.0f);
    glScalef(-1.0f, 1.0f, 1.0f);
    glBegin(GL_POLYGON);
    glColor3f(1.0f, 0.0f, 1.0f);
    for (i = 0; i < 6; i++) {
        double a = i * 6.283185307179586 / 6.0;
        glVertex2f(20.0f + 14.0f * (float)cos(a), 22.0f + 14.0f * (float)sin(a));
    }
    glEnd();
    glPopMatrix();
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_POINTS);
    glVertex2f(60.5f, 20.5f);
    glEnd();
    glBegin(GL_LINES);
    glVertex2f(50.0f, 5.0f);
    glVertex2f(75.0f, 35.0f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    static const GLenum faces[3] = { GL_BACK, GL_FRONT, GL_FRONT_AND_BACK };
    GLint v;
    int col, row;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGetIntegerv(GL_CULL_FACE_MODE, &v);
    printf("default cull face BACK: %s\n", v == GL_BACK ? "yes" : "no");
    glGetIntegerv(GL_FRONT_FACE, &v);
    printf("default front face CCW: %s\n", v == GL_CCW ? "yes" : "no");
    printf("cull enabled by default: %d\n", glIsEnabled(GL_CULL_FACE));

    for (row = 0; row < 2; row++) {
        glFrontFace(row == 0 ? GL_CCW : GL_CW);
        for (col = 0; col < 4; col++) {
            ct_pixel_projection(col * 80, (1 - row) * 120, 80, 120);
            if (col == 0) {
                glDisable(GL_CULL_FACE);
            } else {
                glEnable(GL_CULL_FACE);
                glCullFace(faces[col - 1]);
            }
            contents();
        }
    }
    glGetIntegerv(GL_CULL_FACE_MODE, &v);
    printf("cull face FRONT_AND_BACK: %s\n", v == GL_FRONT_AND_BACK ? "yes" : "no");
    glGetIntegerv(GL_FRONT_FACE, &v);
    printf("front face CW: %s\n", v == GL_CW ? "yes" : "no");
    printf("cull enabled: %d\n", glIsEnabled(GL_CULL_FACE));
    glCullFace(GL_LEFT);
    ct_check("glCullFace(GL_LEFT)");
    glFrontFace(GL_FRONT);
    ct_check("glFrontFace(GL_FRONT)");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
