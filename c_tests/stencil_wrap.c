/* stencil_wrap: GL 1.4's GL_INCR_WRAP and GL_DECR_WRAP (EXT_stencil_wrap)
 * beside the saturating GL_INCR and GL_DECR, under write masks, as stencil
 * values read back (stdout) and as colours drawn where the stencil test
 * passes. */
#include "common.h"

static void rect(float x, float y, float w, float h)
{
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + w, y);
    glVertex2f(x + w, y + h);
    glVertex2f(x, y + h);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 80);
    const GLenum ops[4] = {GL_INCR_WRAP, GL_DECR_WRAP, GL_INCR, GL_DECR};
    const GLuint masks[2] = {0xFF, 0x0F};
    GLubyte values[8];
    GLint op;
    int i, m, k;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0xFE);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    ct_pixel_projection(0, 0, 160, 80);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    /* Columns: the four operations, under each write mask; cell (i, m) has
     * its operation applied three times (from 0xFE: wraps past 0xFF, or
     * saturates). The bottom row starts from 0x01 instead. */
    for (m = 0; m < 2; m++) {
        glStencilMask(masks[m]);
        for (i = 0; i < 4; i++) {
            glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
            for (k = 0; k < 3; k++)
                rect(20.0f * (4 * m + i), 40.0f, 20.0f, 40.0f);
        }
    }
    glStencilMask(0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    rect(0, 0, 160, 40);
    for (i = 0; i < 4; i++) {
        glStencilOp(GL_KEEP, GL_KEEP, ops[i]);
        for (k = 0; k < 2; k++)
            rect(40.0f * i, 0.0f, 40.0f, 40.0f);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    ct_check("drawn");

    glReadPixels(0, 60, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &values[0]);
    for (i = 0; i < 8; i++)
        glReadPixels(10 + 20 * i, 60, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &values[i]);
    printf("from 0xfe, three times:");
    for (i = 0; i < 8; i++)
        printf(" 0x%02x", values[i]);
    printf("\n");
    for (i = 0; i < 4; i++)
        glReadPixels(20 + 40 * i, 20, 1, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, &values[i]);
    printf("from 0x01, twice: 0x%02x 0x%02x 0x%02x 0x%02x\n", values[0], values[1], values[2],
           values[3]);

    /* Colour where the stencil holds each value seen. */
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    for (i = 0; i < 256; i++) {
        glStencilFunc(GL_EQUAL, i, 0xFF);
        glColor3f((float)(i & 7) / 7.0f, (float)((i >> 3) & 7) / 7.0f,
                  (float)(i >> 6) / 3.0f);
        rect(0, 0, 160, 80);
    }
    glStencilOp(GL_INCR_WRAP, GL_DECR_WRAP, GL_KEEP);
    glGetIntegerv(GL_STENCIL_FAIL, &op);
    printf("stencil fail op 0x%x\n", op);
    glGetIntegerv(GL_STENCIL_PASS_DEPTH_FAIL, &op);
    printf("depth fail op 0x%x\n", op);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
