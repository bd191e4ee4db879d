/* linestipple_polygon: line stipple on polygon edges drawn with glPolygonMode(GL_LINE):
 * the draw module restarts the pattern at every independent, strip and fan triangle, at
 * the first triangle of each quad and polygon, and after a filled triangle, and draws
 * each triangle's edges in the order v2->v0, v0->v1, v1->v2. Triangles, a strip, a fan,
 * quads, a quad strip, a polygon, and front lines with back faces filled. */
#include "common.h"

#define W 128
#define H 128

int main(int argc, char **argv)
{
    int i;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x0F0F);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);

    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0);
    glVertex2f(5.5f, 5.5f); glVertex2f(40.3f, 8.2f); glVertex2f(20.7f, 38.9f);
    glColor3f(1, 0.5f, 0);
    glVertex2f(45, 5); glVertex2f(60, 35); glVertex2f(44, 30);
    glEnd();
    glLineStipple(2, 0x33FF);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0, 0, 1);
    for (i = 0; i < 6; i++)
        glVertex2f(66.0f + 12.0f * (float)(i / 2), i % 2 ? 38.0f : 4.0f);
    glEnd();
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(0, 1, 1);
    glVertex2f(25, 65);
    for (i = 0; i < 6; i++)
        glVertex2f(25.0f + 20.0f * cosf((float)i * 0.6f), 65.0f + 20.0f * sinf((float)i * 0.6f));
    glEnd();
    glLineStipple(1, 0x7777);
    glBegin(GL_QUADS);
    glColor3f(0, 1, 0);
    glVertex2f(55, 45); glVertex2f(85, 47); glVertex2f(83, 80); glVertex2f(57, 78);
    glVertex2f(90, 45); glVertex2f(123, 45); glVertex2f(123, 60); glVertex2f(90, 60);
    glEnd();
    glLineStipple(3, 0x5555);
    glBegin(GL_QUAD_STRIP);
    glColor3f(1, 1, 0);
    for (i = 0; i < 6; i++)
        glVertex2f(90.0f + 10.0f * (float)(i / 2), i % 2 ? 90.0f : 66.0f);
    glEnd();
    glLineStipple(1, 0x00FF);
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 1);
    for (i = 0; i < 7; i++)
        glVertex2f(30.0f + 24.0f * cosf((float)i * 0.9f), 105.0f + 18.0f * sinf((float)i * 0.9f));
    glEnd();
    /* Front faces as lines, back faces filled: a filled triangle restarts the pattern. */
    glPolygonMode(GL_BACK, GL_FILL);
    glLineStipple(1, 0x0F0F);
    glBegin(GL_TRIANGLE_STRIP);
    glColor3f(0.8f, 0.8f, 0.8f);
    glVertex2f(62, 95); glVertex2f(62, 124); glVertex2f(78, 95);
    glVertex2f(70, 124); glVertex2f(88, 97); glVertex2f(86, 124);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
