/* example_scene: the demo picture (400x300): a sky gradient, a perspective
 * checkerboard floor, a rotated RGB colour cube, a smooth-shaded triangle and a
 * pyramid that cuts into the floor, all depth tested. Usage:
 *     example_scene out.pam */
#include "common.h"

#define W 400
#define H 300

/* Unit cube corners; each corner's colour is its position (the RGB cube). */
static const float corner[8][3] = {
    { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 },
    { 0, 0, 1 }, { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 },
};
static const int face[6][4] = {
    { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 },
    { 2, 3, 7, 6 }, { 1, 2, 6, 5 }, { 0, 4, 7, 3 },
};

static void sky(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(0.02f, 0.02f, 0.08f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glColor3f(0.25f, 0.45f, 0.85f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
}

static void floor_tiles(void)
{
    int i, j;
    glBegin(GL_QUADS);
    for (i = -10; i < 10; i++) {
        for (j = -24; j < 2; j++) {
            float fade = 1.0f + j / 30.0f;
            if ((i + j) & 1)
                glColor3f(0.85f * fade, 0.85f * fade, 0.8f * fade);
            else
                glColor3f(0.15f * fade, 0.2f * fade, 0.25f * fade);
            glVertex3f((float)i, -1.0f, (float)j);
            glVertex3f((float)i, -1.0f, (float)(j + 1));
            glVertex3f((float)(i + 1), -1.0f, (float)(j + 1));
            glVertex3f((float)(i + 1), -1.0f, (float)j);
        }
    }
    glEnd();
}

static void cube(void)
{
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        for (k = 0; k < 4; k++) {
            const float *c = corner[face[f][k]];
            glColor3fv(c);
            glVertex3f(c[0] - 0.5f, c[1] - 0.5f, c[2] - 0.5f);
        }
    }
    glEnd();
}

static void pyramid(void)
{
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1.0f, 0.9f, 0.2f);
    glVertex3f(0.0f, 1.0f, 0.0f);
    glColor3f(0.9f, 0.3f, 0.0f);
    glVertex3f(-0.7f, -0.6f, 0.7f);
    glColor3f(0.6f, 0.1f, 0.0f);
    glVertex3f(0.7f, -0.6f, 0.7f);
    glColor3f(0.9f, 0.3f, 0.0f);
    glVertex3f(0.7f, -0.6f, -0.7f);
    glColor3f(0.6f, 0.1f, 0.0f);
    glVertex3f(-0.7f, -0.6f, -0.7f);
    glColor3f(0.9f, 0.3f, 0.0f);
    glVertex3f(-0.7f, -0.6f, 0.7f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    sky();

    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.8, 0.8, -0.6, 0.6, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.3f, -4.5f);
    glRotatef(12.0f, 1.0f, 0.0f, 0.0f);
    floor_tiles();

    glPushMatrix();
    glTranslatef(0.1f, 0.15f, -0.3f);
    glRotatef(28.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-40.0f, 0.0f, 1.0f, 0.0f);
    glScalef(1.3f, 1.3f, 1.3f);
    cube();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-2.1f, -0.2f, -1.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(-0.8f, -0.8f, 0.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(0.8f, -0.8f, 0.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(0.0f, 0.9f, 0.0f);
    glEnd();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(2.0f, -0.55f, -1.5f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    pyramid();
    glPopMatrix();

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
