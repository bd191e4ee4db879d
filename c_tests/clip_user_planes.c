/* clip_user_planes: glClipPlane with one to six planes enabled, planes set under
 * different modelview matrices (stored in eye space), clipping triangles, quads,
 * lines and points; glGetClipPlane returns eye-space equations; errors. */
#include "common.h"

static void scene(void)
{
    int i;
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(-0.9f, -0.9f);
    glColor3f(0, 1, 0); glVertex2f(0.9f, -0.9f);
    glColor3f(0, 0, 1); glVertex2f(0.9f, 0.9f);
    glColor3f(1, 1, 1); glVertex2f(-0.9f, 0.9f);
    glEnd();
    glColor3f(1, 1, 0);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glVertex2f(-1.0f, -0.95f + 0.25f * i);
        glVertex2f(1.0f, -0.85f + 0.25f * i);
    }
    glEnd();
    glBegin(GL_POINTS);
    for (i = 0; i < 40; i++)
        glVertex2f(-0.95f + 0.048f * i, 0.95f - 0.047f * i);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLdouble eq[6][4] = {{1, 0, 0, 0.5}, {-1, 0, 0, 0.6}, {0, 1, 0, 0.4},
                         {0, -1, 0, 0.7}, {1, 1, 0, 0.8}, {-1, 1, 0, 0.9}};
    GLdouble back[4];
    int n, i;

    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    for (n = 0; n < 6; n++) {
        glViewport((n % 3) * 106, (n / 3) * 120, 106, 120);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glRotatef(10.0f * n, 0, 0, 1); /* the planes are set under this rotation */
        for (i = 0; i <= n; i++) {
            glClipPlane(GL_CLIP_PLANE0 + i, eq[i]);
            glEnable(GL_CLIP_PLANE0 + i);
        }
        glLoadIdentity();
        scene();
        for (i = 0; i <= n; i++)
            glDisable(GL_CLIP_PLANE0 + i);
    }
    glLoadIdentity();
    glTranslatef(1.0f, 0.0f, 0.0f);
    glClipPlane(GL_CLIP_PLANE2, eq[0]);
    glGetClipPlane(GL_CLIP_PLANE2, back);
    {
        GLfloat f[4];
        for (i = 0; i < 4; i++)
            f[i] = (GLfloat)back[i];
        ct_print_floats("plane under translate(1,0,0)", f, 4);
    }
    glClipPlane(GL_CLIP_PLANE0 + 8, eq[0]);
    ct_check("glClipPlane(GL_CLIP_PLANE0 + 8)");
    printf("GL_CLIP_PLANE2 enabled: %d\n", glIsEnabled(GL_CLIP_PLANE2));
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
