/* accum_ops: the accumulation buffer's arithmetic, in bands: GL_LOAD, GL_ACCUM, GL_ADD,
 * GL_MULT and GL_RETURN with values that exercise truncation, rounding, clamping on return
 * and wrap-around, glClear(GL_ACCUM_BUFFER_BIT) under the scissor box, GL_RETURN under a
 * colour mask and the scissor box, glAccum in display lists and glPushAttrib; the queries
 * and errors are printed. */
#include "common.h"

#define W 96
#define H 96

/* A W x H image blending the corner colours (bilinear, in bytes), drawn with
 * glDrawPixels so that the source colours are exact. */
static void gradient(const float c[4][4])
{
    static unsigned char img[W * H * 4];
    int x, y, k;
    for (y = 0; y < H; y++) {
        for (x = 0; x < W; x++) {
            float s = (float)x / (W - 1), t = (float)y / (H - 1);
            for (k = 0; k < 4; k++) {
                float v = (1 - t) * ((1 - s) * c[0][k] + s * c[1][k]) +
                          t * ((1 - s) * c[3][k] + s * c[2][k]);
                img[(y * W + x) * 4 + k] = (unsigned char)(v * 255.0f + 0.5f);
            }
        }
    }
    glRasterPos2i(0, 0);
    glDrawPixels(W, H, GL_RGBA, GL_UNSIGNED_BYTE, img);
}

static void band(int y0, int y1)
{
    glScissor(0, y0, W, y1 - y0);
}

int main(int argc, char **argv)
{
    static const float g1[4][4] = {
        {0, 0, 0, 1}, {1, 0, 0.5f, 1}, {1, 1, 1, 0.5f}, {0, 1, 0.25f, 0}};
    static const float g2[4][4] = {
        {1, 1, 0, 1}, {0, 0.5f, 1, 0}, {0.2f, 0, 0.7f, 1}, {0.9f, 0.3f, 0, 0.6f}};
    GLint bits[4];
    GLfloat v[4];
    GLuint list;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    ct_window win = ct_bind(ctx, OSMESA_RGBA, W, H);

    glGetIntegerv(GL_ACCUM_RED_BITS, &bits[0]);
    glGetIntegerv(GL_ACCUM_GREEN_BITS, &bits[1]);
    glGetIntegerv(GL_ACCUM_BLUE_BITS, &bits[2]);
    glGetIntegerv(GL_ACCUM_ALPHA_BITS, &bits[3]);
    ct_print_ints("accum bits", bits, 4);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
    ct_print_floats("default accum clear", v, 4);
    glClearAccum(2.0f, -3.0f, 0.25f, -0.5f);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
    ct_print_floats("clamped accum clear", v, 4);
    glAccum(GL_INCR, 1.0f);
    ct_check("glAccum(GL_INCR)");
    glBegin(GL_POINTS);
    glAccum(GL_LOAD, 1.0f);
    glEnd();
    ct_check("glAccum inside glBegin");

    ct_pixel_projection(0, 0, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 0.4f);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    glEnable(GL_SCISSOR_TEST);

    /* Band 0: LOAD 0.5 + ACCUM 0.5 of two images, RETURN 1. */
    band(0, 12);
    gradient(g1);
    glAccum(GL_LOAD, 0.5f);
    gradient(g2);
    glAccum(GL_ACCUM, 0.5f);
    glAccum(GL_RETURN, 1.0f);

    /* Band 1: eight weighted accumulations (motion-blur style), 1/8 each. */
    band(12, 24);
    {
        int i;
        glClear(GL_ACCUM_BUFFER_BIT);
        for (i = 0; i < 8; i++) {
            glClear(GL_COLOR_BUFFER_BIT);
            glPushMatrix();
            glTranslatef((float)i * 3.3f, 0, 0);
            glBegin(GL_TRIANGLES);
            glColor3f(1, 0.3f + 0.05f * i, 0.1f);
            glVertex2f(5, 12); glVertex2f(40, 14); glVertex2f(20, 24);
            glEnd();
            glPopMatrix();
            glAccum(GL_ACCUM, 0.125f);
        }
        glAccum(GL_RETURN, 1.0f);
    }

    /* Band 2: LOAD, MULT by 0.7, ADD 0.1, RETURN 1.5 (clamps). */
    band(24, 36);
    gradient(g1);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_MULT, 0.7f);
    glAccum(GL_ADD, 0.1f);
    glAccum(GL_RETURN, 1.5f);

    /* Band 3: negative values: ADD -0.3 then RETURN 2 (negatives clamp to 0). */
    band(36, 48);
    gradient(g2);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_ADD, -0.3f);
    glAccum(GL_MULT, -1.0f);
    glAccum(GL_ACCUM, 1.0f);
    glAccum(GL_RETURN, 2.0f);

    /* Band 4: wrap-around: LOAD 1 twice accumulated (2.0 > the range). */
    band(48, 60);
    gradient(g1);
    glAccum(GL_LOAD, 1.0f);
    glAccum(GL_ACCUM, 1.0f);
    glAccum(GL_RETURN, 0.5f);

    /* Band 5: accum clear under a narrower scissor, RETURN with a colour mask. */
    band(60, 72);
    gradient(g2);
    glAccum(GL_LOAD, 1.0f);
    glClearAccum(0.0001f, 0.3f, -0.2f, 0.77f);
    glScissor(20, 62, 40, 8);
    glClear(GL_ACCUM_BUFFER_BIT);
    band(60, 72);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_TRUE);
    glAccum(GL_RETURN, 1.0f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* Band 6: display list of accum ops, push/pop of the accum clear value. */
    band(72, 84);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glAccum(GL_LOAD, 0.9f);
    glAccum(GL_MULT, 0.333f);
    glAccum(GL_ADD, 0.05f);
    glAccum(GL_RETURN, 2.5f);
    glClearAccum(0.5f, 0.5f, 0.5f, 0.5f);
    glEndList();
    gradient(g1);
    glPushAttrib(GL_ACCUM_BUFFER_BIT);
    glCallList(list);
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
    ct_print_floats("accum clear in list", v, 4);
    glPopAttrib();
    glGetFloatv(GL_ACCUM_CLEAR_VALUE, v);
    ct_print_floats("accum clear popped", v, 4);

    /* Band 7: tiny values returned at large scale show the 16-bit rounding. */
    band(84, 96);
    glClearAccum(0.0001f, 0.001f, 0.0003f, 0.002f);
    glClear(GL_ACCUM_BUFFER_BIT);
    gradient(g2);
    glAccum(GL_ACCUM, 0.01f);
    glAccum(GL_RETURN, 97.0f);

    glDisable(GL_SCISSOR_TEST);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
