/* polygon_mode: glPolygonMode GL_LINE and GL_POINT for front and back faces on
 * triangles, quads, polygons, strips and fans, edge flags hiding edges, culling
 * with unfilled faces, flat colours on outlines; glPolygonOffset pulling coplanar
 * outlines and fills apart under the depth test; queries and errors. */
#include "common.h"

static void shapes(float y)
{
    int i;
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(10, y);
    glColor3f(0, 1, 0); glVertex2f(60, y + 5);
    glColor3f(0, 0, 1); glVertex2f(30, y + 50);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 1, 0); glVertex2f(70, y);
    glEdgeFlag(GL_FALSE);
    glColor3f(0, 1, 1); glVertex2f(120, y);
    glEdgeFlag(GL_TRUE);
    glColor3f(1, 0, 1); glVertex2f(120, y + 50);
    glColor3f(1, 1, 1); glVertex2f(70, y + 50);
    glEnd();
    glBegin(GL_POLYGON);
    for (i = 0; i < 6; i++) {
        double a = i * 6.283185307179586 / 6;
        glColor3f((float)(i & 1), (float)((i >> 1) & 1), 0.5f);
        glVertex2f(155.0f + 25.0f * (float)cos(a), y + 25.0f + 25.0f * (float)sin(a));
    }
    glEnd();
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 6; i++) {
        glColor3f(0.5f, (float)(i & 1), 1.0f - 0.15f * i);
        glVertex2f(190.0f + 12.0f * i, y + ((i & 1) ? 45.0f : 5.0f));
    }
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glVertex2f(285, y + 25);
    for (i = 0; i < 5; i++) {
        double a = i * 3.14159265358979 / 4;
        glColor3f(0.2f * i, 0.8f, 0.3f);
        glVertex2f(285.0f + 28.0f * (float)cos(a), y + 25.0f + 25.0f * (float)sin(a));
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLint modes[2];

    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    shapes(5.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    shapes(65.0f);
    /* Front filled, back outlined: draw the shapes mirrored (back-facing). */
    glPolygonMode(GL_FRONT, GL_FILL);
    glPolygonMode(GL_BACK, GL_LINE);
    glPushMatrix();
    glTranslatef(0.0f, 245.0f, 0.0f);
    glScalef(1.0f, -1.0f, 1.0f);
    shapes(60.0f); /* mirrored: back faces, outlined */
    glPopMatrix();
    glShadeModel(GL_FLAT);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    shapes(125.0f); /* front faces culled: nothing */
    glDisable(GL_CULL_FACE);
    glShadeModel(GL_SMOOTH);

    /* Polygon offset: a filled quad then its outline at the same depth. */
    glEnable(GL_DEPTH_TEST);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glColor3f(0.2f, 0.2f, 0.6f);
    glRectf(20, 190, 140, 235);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glColor3f(1, 1, 0);
    glRectf(20, 190, 140, 235);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glDisable(GL_DEPTH_TEST);

    glPolygonMode(GL_FRONT, GL_POINT);
    glGetIntegerv(GL_POLYGON_MODE, modes);
    printf("GL_POLYGON_MODE: %04X %04X\n", modes[0], modes[1]);
    glPolygonMode(0x1234, GL_LINE);
    ct_check("glPolygonMode bad face");
    glPolygonMode(GL_FRONT, 0x1234);
    ct_check("glPolygonMode bad mode");
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
