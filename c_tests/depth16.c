/* depth16: a 16-bit depth buffer without stencil (200x150 window): two
 * interpenetrating slanted quads and a perspective pair of crossing planes;
 * readback of cleared and flat drawn depths as USHORT, UINT and FLOAT. */
#include "common.h"

static void print_depth(const char *label, int x, int y)
{
    GLushort s;
    GLuint u;
    GLfloat f;
    char tmp[32];
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, &s);
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, &u);
    glReadPixels(x, y, 1, 1, GL_DEPTH_COMPONENT, GL_FLOAT, &f);
    ct_format_float(tmp, f, 5);
    printf("%s: ushort 0x%04x uint 0x%08x float %s\n", label, s, u, tmp);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open_ext(OSMESA_RGBA, 16, 0, 200, 150);
    GLint bits;

    glGetIntegerv(GL_DEPTH_BITS, &bits);
    printf("depth bits: %d\n", bits);
    glGetIntegerv(GL_STENCIL_BITS, &bits);
    printf("stencil bits: %d\n", bits);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    print_depth("cleared 0.5", 3, 3);
    glClearDepth(1.0 / 3.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    print_depth("cleared 1/3", 3, 3);
    glClearDepth(1.0);
    glClear(GL_DEPTH_BUFFER_BIT);
    print_depth("cleared 1.0", 3, 3);

    glEnable(GL_DEPTH_TEST);
    ct_pixel_projection(0, 0, 200, 150);
    /* Flat quad at window depth 0.25 (object z = 0.5 with glOrtho -1..1). */
    glColor3f(0.3f, 0.3f, 0.3f);
    glBegin(GL_QUADS);
    glVertex3f(0.0f, 0.0f, 0.5f);
    glVertex3f(20.0f, 0.0f, 0.5f);
    glVertex3f(20.0f, 20.0f, 0.5f);
    glVertex3f(0.0f, 20.0f, 0.5f);
    glEnd();
    print_depth("drawn 0.25", 10, 10);

    /* Two slanted quads crossing each other. */
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex3f(20.0f, 20.0f, 0.9f);
    glVertex3f(100.0f, 20.0f, -0.9f);
    glVertex3f(100.0f, 130.0f, -0.9f);
    glVertex3f(20.0f, 130.0f, 0.9f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex3f(20.0f, 30.0f, -0.7f);
    glVertex3f(100.0f, 30.0f, 0.8f);
    glVertex3f(100.0f, 120.0f, 0.6f);
    glVertex3f(20.0f, 120.0f, -0.5f);
    glEnd();

    /* Perspective: two planes crossing at a shallow angle, far away. */
    glViewport(100, 0, 100, 150);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.1, 0.1, -0.15, 0.15, 0.1, 1000.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glBegin(GL_QUADS);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-5.0f, -5.0f, -40.0f);
    glVertex3f(5.0f, -5.0f, -40.0f);
    glVertex3f(5.0f, 5.0f, -60.0f);
    glVertex3f(-5.0f, 5.0f, -60.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex3f(-5.0f, -5.0f, -45.0f);
    glVertex3f(5.0f, -5.0f, -45.0f);
    glVertex3f(5.0f, 5.0f, -52.0f);
    glVertex3f(-5.0f, 5.0f, -52.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
