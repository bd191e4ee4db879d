/* fog: GL_LINEAR, GL_EXP and GL_EXP2 fog over a receding floor and depth-spread
 * quads under glFrustum, fog colour and density, lit and unlit, lines and points;
 * fog state queries and errors. */
#include "common.h"

static void floor_and_posts(void)
{
    int i, j;
    for (i = 0; i < 10; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 10; j++) {
            glColor3f((i + j) & 1 ? 1.0f : 0.3f, 0.8f, 0.4f);
            glVertex3f(-5.0f + j, -1.0f, -2.0f - i * 2.0f);
            glVertex3f(-5.0f + j, -1.0f, -4.0f - i * 2.0f);
        }
        glEnd();
    }
    glColor3f(1.0f, 0.2f, 0.2f);
    for (i = 0; i < 6; i++) {
        float z = -3.0f - i * 3.0f;
        glBegin(GL_QUADS);
        glVertex3f(-0.3f + i * 0.4f - 1.0f, -1.0f, z);
        glVertex3f(0.3f + i * 0.4f - 1.0f, -1.0f, z);
        glVertex3f(0.3f + i * 0.4f - 1.0f, 1.5f, z);
        glVertex3f(-0.3f + i * 0.4f - 1.0f, 1.5f, z);
        glEnd();
    }
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glVertex3f(-4.0f, 1.0f + 0.1f * i, -2.0f - i * 2.5f);
        glVertex3f(4.0f, 1.0f + 0.1f * i, -2.0f - i * 2.5f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLfloat fog_color[4] = {0.5f, 0.6f, 0.7f, 1.0f};
    GLenum modes[3] = {GL_LINEAR, GL_EXP, GL_EXP2};
    GLfloat v[4];
    GLint mode;
    int i;

    glClearColor(0.5f, 0.6f, 0.7f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_FOG);
    glFogfv(GL_FOG_COLOR, fog_color);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 18.0f);
    glFogf(GL_FOG_DENSITY, 0.12f);
    for (i = 0; i < 3; i++) {
        glViewport(i * 106, 120, 106, 120);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 30.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glFogi(GL_FOG_MODE, (GLint)modes[i]);
        floor_and_posts();
    }
    /* Lit, with EXP2 and a denser fog. */
    glViewport(0, 0, 160, 120);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glFogf(GL_FOG_DENSITY, 0.2f);
    glNormal3f(0, 0, 1);
    floor_and_posts();
    glDisable(GL_LIGHTING);
    /* Flat shading with linear fog. */
    glViewport(160, 0, 160, 120);
    glShadeModel(GL_FLAT);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    floor_and_posts();

    glGetIntegerv(GL_FOG_MODE, &mode);
    glGetFloatv(GL_FOG_COLOR, v);
    printf("fog mode %04X\n", mode);
    ct_print_floats("fog colour", v, 4);
    glFogf(GL_FOG_DENSITY, -1.0f);
    ct_check("negative density");
    glFogi(GL_FOG_MODE, 0x1234);
    ct_check("bad fog mode");
    glFogf(0x1234, 1.0f);
    ct_check("bad fog parameter");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
