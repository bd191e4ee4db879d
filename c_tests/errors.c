/* errors: glGetError after invalid enums, invalid values (glOrtho with
 * l == r, glFrustum with near <= 0, negative sizes, bad line width / point
 * size / pack alignment), calls between glBegin and glEnd
 * (GL_INVALID_OPERATION, including glGetError itself), matrix stack overflow
 * and underflow on both stacks, and first-error-sticks semantics. A failed
 * call has no effect, and the primitive around an invalid call still draws. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 120);
    GLint depth, max_depth, v[4];
    GLfloat m[16];
    unsigned char px[16];
    int i;

    ct_check("initial");
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_check("clear");

    /* Invalid enums. */
    glBegin(0x1234);
    ct_check("glBegin(0x1234)");
    glEnd();
    ct_check("glEnd after failed glBegin");
    glEnable(0x1234);
    ct_check("glEnable(0x1234)");
    glDisable(GL_FRONT);
    ct_check("glDisable(GL_FRONT)");
    printf("glIsEnabled(0x1234) = %d\n", glIsEnabled(0x1234));
    ct_check("glIsEnabled(0x1234)");
    glMatrixMode(GL_FRONT);
    ct_check("glMatrixMode(GL_FRONT)");
    glDepthFunc(GL_FRONT);
    ct_check("glDepthFunc(GL_FRONT)");
    glShadeModel(GL_FRONT);
    ct_check("glShadeModel(GL_FRONT)");
    glGetFloatv(0x1234, m);
    ct_check("glGetFloatv(0x1234)");
    glPixelStorei(0x1234, 1);
    ct_check("glPixelStorei(0x1234)");
    glReadPixels(0, 0, 1, 1, GL_FRONT, GL_UNSIGNED_BYTE, px);
    ct_check("glReadPixels(format GL_FRONT)");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_FRONT, px);
    ct_check("glReadPixels(type GL_FRONT)");
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, px);
    ct_check("glReadPixels(GL_RGBA, GL_UNSIGNED_SHORT_5_6_5)");
    glStencilFunc(GL_FRONT, 0, 0xFF);
    ct_check("glStencilFunc(GL_FRONT)");
    glStencilOp(GL_KEEP, GL_FRONT, GL_KEEP);
    ct_check("glStencilOp(GL_KEEP, GL_FRONT, GL_KEEP)");

    /* Invalid values. */
    glMatrixMode(GL_PROJECTION);
    glOrtho(1.0, 1.0, 0.0, 1.0, -1.0, 1.0);
    ct_check("glOrtho(l == r)");
    glOrtho(0.0, 1.0, 2.0, 2.0, -1.0, 1.0);
    ct_check("glOrtho(b == t)");
    glOrtho(0.0, 1.0, 0.0, 1.0, 3.0, 3.0);
    ct_check("glOrtho(n == f)");
    glFrustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0);
    ct_check("glFrustum(near = 0)");
    glFrustum(-1.0, 1.0, -1.0, 1.0, -1.0, 10.0);
    ct_check("glFrustum(near < 0)");
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, -10.0);
    ct_check("glFrustum(far < 0)");
    glFrustum(-1.0, 1.0, -1.0, 1.0, 5.0, 5.0);
    ct_check("glFrustum(near == far)");
    glFrustum(1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    ct_check("glFrustum(l == r)");
    glGetFloatv(GL_PROJECTION_MATRIX, m);
    ct_print_floats("projection unchanged", m, 16);
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, -1, 10);
    ct_check("glViewport(width -1)");
    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("viewport unchanged", v, 4);
    glScissor(0, 0, 10, -10);
    ct_check("glScissor(height -10)");
    glLineWidth(0.0f);
    ct_check("glLineWidth(0)");
    glPointSize(-1.0f);
    ct_check("glPointSize(-1)");
    glPixelStorei(GL_PACK_ALIGNMENT, 3);
    ct_check("glPixelStorei(GL_PACK_ALIGNMENT, 3)");
    glPixelStorei(GL_PACK_ROW_LENGTH, -1);
    ct_check("glPixelStorei(GL_PACK_ROW_LENGTH, -1)");
    glReadPixels(0, 0, -1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    ct_check("glReadPixels(width -1)");
    glClear(0x00100000);
    ct_check("glClear(bad bit)");

    /* First error sticks until read; later errors are dropped. */
    glEnable(0x1234);
    glViewport(0, 0, -1, -1);
    glEnd();
    ct_check("after INVALID_ENUM, INVALID_VALUE, INVALID_OPERATION");
    ct_check("and then");
    glViewport(0, 0, -1, -1);
    glEnable(0x1234);
    ct_check("after INVALID_VALUE, INVALID_ENUM");

    /* Begin/End misuse. */
    glEnd();
    ct_check("glEnd without glBegin");
    ct_pixel_projection(0, 0, 160, 120);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(10.0f, 10.0f);
    glBegin(GL_POINTS);
    glClear(GL_COLOR_BUFFER_BIT);
    glViewport(0, 0, 10, 10);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glFinish();
    glVertex2f(150.0f, 10.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(80.0f, 110.0f);
    printf("glGetError inside glBegin/glEnd returns %s\n", ct_error_name(glGetError()));
    glEnd();
    ct_check("after nested glBegin and state calls inside glBegin/glEnd");
    ct_check("and then");
    glGetIntegerv(GL_VIEWPORT, v);
    ct_print_ints("viewport not changed inside glBegin", v, 4);
    printf("depth test not enabled inside glBegin: %d\n", glIsEnabled(GL_DEPTH_TEST));
    glGetIntegerv(GL_MATRIX_MODE, v);
    printf("matrix mode still MODELVIEW: %s\n", v[0] == GL_MODELVIEW ? "yes" : "no");
    glBegin(GL_LINES);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glEnd();
    ct_check("glReadPixels inside glBegin/glEnd");
    glBegin(GL_LINES);
    glPushMatrix();
    glEnd();
    ct_check("glPushMatrix inside glBegin/glEnd");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    printf("modelview stack depth: %d\n", depth);

    /* Stack overflow / underflow, modelview. */
    glGetIntegerv(GL_MAX_MODELVIEW_STACK_DEPTH, &max_depth);
    printf("max modelview stack depth >= 32: %s\n", max_depth >= 32 ? "yes" : "no");
    glPopMatrix();
    ct_check("glPopMatrix at depth 1");
    glLoadIdentity();
    for (i = 1; i < max_depth; i++) {
        glTranslatef(1.0f, 0.0f, 0.0f);
        glPushMatrix();
    }
    ct_check("push to max depth");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    printf("at max depth: %s\n", depth == max_depth ? "yes" : "no");
    glPushMatrix();
    ct_check("one push too many");
    glGetIntegerv(GL_MODELVIEW_STACK_DEPTH, &depth);
    printf("still at max depth: %s\n", depth == max_depth ? "yes" : "no");
    for (i = 1; i < max_depth; i++)
        glPopMatrix();
    ct_check("pop back to depth 1");
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    ct_print_floats("modelview after pops", m, 16);

    /* Projection stack. */
    glMatrixMode(GL_PROJECTION);
    glGetIntegerv(GL_MAX_PROJECTION_STACK_DEPTH, &max_depth);
    printf("max projection stack depth >= 2: %s\n", max_depth >= 2 ? "yes" : "no");
    glPopMatrix();
    ct_check("projection pop at depth 1");
    for (i = 1; i < max_depth; i++)
        glPushMatrix();
    ct_check("projection push to max depth");
    glPushMatrix();
    ct_check("projection push too many");
    for (i = 1; i < max_depth; i++)
        glPopMatrix();
    glPopMatrix();
    ct_check("projection pop too many");
    glMatrixMode(GL_MODELVIEW);

    /* Valid calls after all that still work: a green triangle. */
    ct_pixel_projection(0, 0, 160, 120);
    glBegin(GL_TRIANGLES);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(100.0f, 60.0f);
    glVertex2f(150.0f, 60.0f);
    glVertex2f(125.0f, 100.0f);
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
