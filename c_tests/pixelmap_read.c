/* pixelmap_read: glReadPixels through the pixel transfer operations (RGBA scale and bias,
 * colour maps, depth scale and bias, stencil index shift, offset and the S->S map) in
 * several formats and types, printed; the read images drawn back (with the transfer off)
 * into the picture. Also glPixelMap{fv,uiv,usv} and glGetPixelMap{fv,uiv,usv}
 * conversions, the GL_PIXEL_MAP_*_SIZE / GL_MAX_PIXEL_MAP_TABLE / transfer queries,
 * glPushAttrib(GL_PIXEL_MODE_BIT), and the errors. */
#include "common.h"

#define W 64
#define H 48

static void print_floats_n(const char *label, const GLfloat *v, int n)
{
    ct_print_floats(label, v, n);
}

int main(int argc, char **argv)
{
    GLubyte rgba[16 * 16 * 4], back[W * 16 * 4];
    GLfloat f[16 * 4], map[256];
    GLuint ui[8], z[4];
    GLushort us[8];
    GLubyte st[8] = {0};
    GLint iv[4];
    GLfloat fv[4];
    int i;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0, 0, 0, 1);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* A source picture drawn with glDrawPixels (exact values): colour, depth and
     * stencil ramps. */
    {
        GLubyte c[16 * 16 * 4], s[16 * 16];
        GLfloat d[16 * 16];
        int j;
        for (j = 0; j < 16; j++) {
            for (i = 0; i < 16; i++) {
                GLubyte *p = c + 4 * (j * 16 + i);
                p[0] = (GLubyte)(255 - i * 16 - j);
                p[1] = (GLubyte)(i * 13 + j * 3);
                p[2] = (GLubyte)((i * j * 5) & 0xFF);
                p[3] = (GLubyte)(j * 17);
                d[j * 16 + i] = (float)(i + 16 * j) / 255.0f;
                s[j * 16 + i] = (GLubyte)((i + 16 * j) * 7);
            }
        }
        glRasterPos2i(0, 0);
        glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, c);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_ALWAYS);
        glDrawPixels(16, 16, GL_DEPTH_COMPONENT, GL_FLOAT, d);
        glDisable(GL_DEPTH_TEST);
        glDrawPixels(16, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    }

    /* Colour scale and bias. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.3f);
    glPixelTransferf(GL_BLUE_SCALE, -2.0f);
    glPixelTransferf(GL_BLUE_BIAS, 1.5f);
    glPixelTransferf(GL_ALPHA_SCALE, 1.7f);
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    ct_print_bytes("scaled rgba row 3", rgba + 3 * 16 * 4, 64);
    glReadPixels(2, 5, 4, 1, GL_RGBA, GL_FLOAT, f);
    print_floats_n("scaled float", f, 16);
    /* Not GL_LUMINANCE: Mesa 22.3 returns other pixels' components there. */
    glPixelTransferf(GL_RED_SCALE, 1); glPixelTransferf(GL_GREEN_BIAS, 0);
    glPixelTransferf(GL_BLUE_SCALE, 1); glPixelTransferf(GL_BLUE_BIAS, 0);
    glPixelTransferf(GL_ALPHA_SCALE, 1);
    glRasterPos2i(20, 0);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba);

    /* Colour maps. */
    for (i = 0; i < 5; i++)
        map[i] = (float)(4 - i) / 4.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 5, map);
    for (i = 0; i < 256; i++)
        map[i] = (float)((i * 3) % 256) / 255.0f;
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 256, map);
    map[0] = 0.25f; map[1] = 0.75f;
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, map);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    glReadPixels(0, 0, 16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
    ct_print_bytes("mapped rgba row 9", rgba + 9 * 16 * 4, 64);
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glRasterPos2i(40, 0);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, rgba);

    /* Depth scale and bias. */
    glPixelTransferf(GL_DEPTH_SCALE, 0.5f);
    glPixelTransferf(GL_DEPTH_BIAS, 0.2f);
    glReadPixels(3, 3, 4, 1, GL_DEPTH_COMPONENT, GL_FLOAT, f);
    print_floats_n("depth float", f, 4);
    glReadPixels(3, 3, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, z);
    printf("depth uint: %08x %08x %08x %08x\n", z[0], z[1], z[2], z[3]);
    glReadPixels(3, 3, 4, 1, GL_DEPTH_COMPONENT, GL_UNSIGNED_SHORT, us);
    printf("depth ushort: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
    glReadPixels(0, 0, W, 16, GL_DEPTH_COMPONENT, GL_UNSIGNED_BYTE, back);
    glPixelTransferf(GL_DEPTH_SCALE, 1);
    glPixelTransferf(GL_DEPTH_BIAS, 0);
    glRasterPos2i(0, 20);
    glDrawPixels(W, 16, GL_LUMINANCE, GL_UNSIGNED_BYTE, back);

    /* Stencil shift, offset, map. */
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, -3);
    glReadPixels(0, 0, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    ct_print_bytes("stencil shifted", st, 8);
    glReadPixels(0, 1, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_INT, ui);
    printf("stencil uint: %u %u %u %u\n", ui[0], ui[1], ui[2], ui[3]);
    glPixelTransferi(GL_INDEX_SHIFT, -2);
    glPixelTransferi(GL_INDEX_OFFSET, 0);
    for (i = 0; i < 8; i++)
        map[i] = (float)(i * 30) + 0.4f;
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 8, map);
    glPixelTransferi(GL_MAP_STENCIL, GL_TRUE);
    glReadPixels(0, 2, 8, 1, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, st);
    ct_print_bytes("stencil mapped", st, 8);
    glReadPixels(0, 0, W, 16, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, back);
    glPixelTransferi(GL_MAP_STENCIL, GL_FALSE);
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glRasterPos2i(0, 36);
    glDrawPixels(W, 12, GL_LUMINANCE, GL_UNSIGNED_BYTE, back);

    /* Map conversions. */
    ui[0] = 0; ui[1] = 0x80000000u; ui[2] = 0xFFFFFFFFu; ui[3] = 12345678u;
    glPixelMapuiv(GL_PIXEL_MAP_A_TO_A, 4, ui);
    glGetPixelMapfv(GL_PIXEL_MAP_A_TO_A, f);
    print_floats_n("A map from uiv", f, 4);
    glGetPixelMapuiv(GL_PIXEL_MAP_A_TO_A, ui + 4);
    printf("A map as uiv: %u %u %u %u\n", ui[4], ui[5], ui[6], ui[7]);
    glGetPixelMapusv(GL_PIXEL_MAP_A_TO_A, us);
    printf("A map as usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
    us[0] = 0; us[1] = 1; us[2] = 32768; us[3] = 65535;
    glPixelMapusv(GL_PIXEL_MAP_I_TO_G, 4, us);
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_G, us + 4);
    printf("I_TO_G usv: %u %u %u %u\n", us[4], us[5], us[6], us[7]);
    ui[0] = 3; ui[1] = 70000; ui[2] = 9; ui[3] = 1;
    glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 4, ui);
    glGetPixelMapfv(GL_PIXEL_MAP_I_TO_I, f);
    print_floats_n("I_TO_I", f, 4);
    glGetPixelMapusv(GL_PIXEL_MAP_I_TO_I, us);
    printf("I_TO_I usv: %u %u %u %u\n", us[0], us[1], us[2], us[3]);
    map[0] = -2.6f; map[1] = 300.5f;
    glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 2, map);
    glGetPixelMapfv(GL_PIXEL_MAP_S_TO_S, f);
    print_floats_n("S_TO_S rounded", f, 2);
    map[0] = -2.6f; map[1] = 0.3f; map[2] = 1.5f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 3, map);
    glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, f);
    print_floats_n("R_TO_R clamped", f, 3);

    /* Queries. */
    glGetIntegerv(GL_MAX_PIXEL_MAP_TABLE, iv);
    printf("max pixel map table: %d\n", iv[0]);
    for (i = 0; i < 10; i++) {
        glGetIntegerv(GL_PIXEL_MAP_I_TO_I_SIZE + i, iv);
        printf("map size 0x%04X: %d\n", GL_PIXEL_MAP_I_TO_I_SIZE + i, iv[0]);
    }
    glPixelTransferf(GL_INDEX_OFFSET, 7.9f);
    glPixelTransferf(GL_RED_BIAS, 0.125f);
    glPixelTransferi(GL_MAP_COLOR, 5);
    glGetIntegerv(GL_INDEX_OFFSET, iv);
    glGetFloatv(GL_RED_BIAS, fv);
    glGetIntegerv(GL_MAP_COLOR, iv + 1);
    printf("offset %d bias %.4f map_color %d\n", iv[0], fv[0], iv[1]);
    glPushAttrib(GL_PIXEL_MODE_BIT);
    glPixelTransferf(GL_RED_BIAS, 0.5f);
    glPixelTransferi(GL_MAP_COLOR, 0);
    map[0] = 1.0f;
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 1, map);
    glPopAttrib();
    glGetFloatv(GL_RED_BIAS, fv);
    glGetIntegerv(GL_MAP_COLOR, iv + 1);
    glGetIntegerv(GL_PIXEL_MAP_R_TO_R_SIZE, iv + 2);
    printf("popped: bias %.4f map_color %d R map size %d\n", fv[0], iv[1], iv[2]);
    glPixelTransferf(GL_RED_BIAS, 0);
    glPixelTransferi(GL_MAP_COLOR, 0);
    glPixelTransferf(GL_INDEX_OFFSET, 0);

    /* Errors. */
    glPixelTransferf(GL_LINE_WIDTH, 1.0f);
    ct_check("glPixelTransferf(GL_LINE_WIDTH)");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0, map);
    ct_check("glPixelMapfv size 0");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 257, map);
    ct_check("glPixelMapfv size 257");
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, -4, map);
    ct_check("glPixelMapfv size -4");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, map);
    ct_check("glPixelMapfv I_TO_R size 3");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_I, 3, map);
    ct_check("glPixelMapfv I_TO_I size 3");
    glPixelMapfv(GL_RGBA, 2, map);
    ct_check("glPixelMapfv bad map");
    glGetPixelMapfv(GL_RGBA, f);
    ct_check("glGetPixelMapfv bad map");
    glBegin(GL_POINTS);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glEnd();
    ct_check("glPixelTransferf inside glBegin");
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
