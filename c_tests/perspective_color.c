/* perspective_color: colour interpolation under glFrustum must be
 * perspective-correct: a receding floor quad, a tilted strip of alternating
 * colours and a triangle spanning near to far. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.4, 0.4, -0.3, 0.3, 0.5, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Floor from z=-0.6 to z=-60: near edge red, far edge blue. */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-2.0f, -0.6f, -0.6f);
    glVertex3f(2.0f, -0.6f, -0.6f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(2.0f, -0.6f, -60.0f);
    glVertex3f(-2.0f, -0.6f, -60.0f);
    glEnd();

    /* Receding strip of 10 bands, colours alternate at each vertex pair. */
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 10; i++) {
        float z = -1.0f - i * 2.0f;
        if (i % 2)
            glColor3f(1.0f, 1.0f, 1.0f);
        else
            glColor3f(0.0f, 0.6f, 0.0f);
        glVertex3f(-1.5f, 0.2f, z);
        glVertex3f(-0.9f, 0.7f, z);
    }
    glEnd();

    /* One triangle from near (z=-0.8) to far (z=-40). */
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(0.1f, 0.0f, -0.8f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex3f(0.3f, 0.1f, -0.8f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex3f(12.0f, 10.0f, -40.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
