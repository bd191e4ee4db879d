/* linestipple_patterns: glLineStipple with factors 1..3 and several patterns on lines in
 * every direction, GL_LINES (the pattern restarts at each segment), strips and loops (it
 * carries on, also across fractional segment lengths), smooth and flat colours, depth;
 * the stipple queries, glPushAttrib(GL_LINE_BIT / GL_ENABLE_BIT), display lists and the
 * factor clamp are printed. */
#include "common.h"

#define W 160
#define H 160

int main(int argc, char **argv)
{
    static const GLushort patterns[4] = {0x0F0F, 0xAAAA, 0x3F07, 0x8001};
    GLint v[2];
    GLboolean on;
    GLuint list;
    int i, f;
    ct_window win = ct_open(W, H);

    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v[0]);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
    ct_print_ints("default pattern, repeat", v, 2);
    glLineStipple(0, 0x1234);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
    printf("factor 0 clamps to %d\n", v[1]);
    glLineStipple(1000, 0x1234);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
    printf("factor 1000 clamps to %d\n", v[1]);
    glBegin(GL_LINES);
    glLineStipple(2, 0xFFFF);
    glEnd();
    ct_check("glLineStipple inside glBegin");

    ct_pixel_projection(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_LINE_STIPPLE);

    /* Horizontal, vertical and diagonal lines, each pattern at factors 1..3. */
    for (f = 1; f <= 3; f++) {
        for (i = 0; i < 4; i++) {
            float y = 4.5f + (float)((f - 1) * 4 + i) * 3.0f;
            glLineStipple(f, patterns[i]);
            glBegin(GL_LINES);
            glColor3f(1, 0.2f * i, 0.3f * f);
            glVertex2f(2.5f, y);
            glColor3f(0, 1, 0.5f);
            glVertex2f(75.5f, y);
            glColor3f(0.3f * f, 1, 0.2f * i);
            glVertex2f(80.5f + (float)((f - 1) * 4 + i) * 3.0f, 2.0f);
            glVertex2f(80.5f + (float)((f - 1) * 4 + i) * 3.0f, 40.0f);
            glEnd();
        }
    }
    /* GL_LINES restart per segment: a fan of short diagonal segments. */
    glLineStipple(1, 0x00FF);
    glBegin(GL_LINES);
    for (i = 0; i < 8; i++) {
        glColor3f(1, 1, 0);
        glVertex2f(10.0f + 8.0f * i, 45.3f);
        glColor3f(0, 0, 1);
        glVertex2f(16.7f + 8.0f * i, 70.9f);
    }
    glEnd();
    /* A strip with fractional segment lengths: the counter carries over. */
    glLineStipple(2, 0x0F0F);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 12; i++) {
        glColor3f((float)i / 11.0f, 0.5f, 1.0f - (float)i / 11.0f);
        glVertex2f(85.0f + 5.7f * i, 50.0f + (i % 2 ? 13.3f : 0.0f));
    }
    glEnd();
    /* A loop (its closing segment continues the pattern), flat shaded, steep edges. */
    glShadeModel(GL_FLAT);
    glLineStipple(3, 0x5F3A);
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0); glVertex2f(20.2f, 80.1f);
    glColor3f(0, 1, 0); glVertex2f(70.6f, 85.4f);
    glColor3f(0, 0, 1); glVertex2f(60.3f, 150.7f);
    glColor3f(1, 1, 1); glVertex2f(25.9f, 130.2f);
    glEnd();
    glShadeModel(GL_SMOOTH);
    /* Depth-tested stippled lines crossing a triangle. */
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(0.3f, 0.3f, 0.3f);
    glVertex3f(90, 80, 0); glVertex3f(155, 90, 0); glVertex3f(120, 155, 0);
    glEnd();
    glLineStipple(1, 0xC3C3);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glColor3f(1, 0.5f, 0);
        glVertex3f(85, 85.0f + 12.0f * i, -0.5f + 0.2f * i);
        glColor3f(0, 1, 1);
        glVertex3f(158, 100.0f + 9.0f * i, 0.5f - 0.2f * i);
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);

    /* State: push/pop, display lists. */
    glLineStipple(2, 0x1111);
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(3, 0x2222);
    glDisable(GL_LINE_STIPPLE);
    glPopAttrib();
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v[0]);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
    on = glIsEnabled(GL_LINE_STIPPLE);
    printf("after pop: 0x%04X %d enabled %d\n", (unsigned)v[0], v[1], on);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_LINE_STIPPLE);
    glPopAttrib();
    printf("enable bit restores: %d\n", glIsEnabled(GL_LINE_STIPPLE));
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLineStipple(1, 0x0FF0);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0, 1);
    glVertex2f(5, 155); glVertex2f(80, 152); glVertex2f(150, 158);
    glEnd();
    glEndList();
    glLineStipple(3, 0x7777);
    glCallList(list);
    glGetIntegerv(GL_LINE_STIPPLE_PATTERN, &v[0]);
    glGetIntegerv(GL_LINE_STIPPLE_REPEAT, &v[1]);
    printf("after list: 0x%04X %d\n", (unsigned)v[0], v[1]);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
