/* tex_transfer: texture images through the pixel transfer operations. A colour-index
 * bitmap and byte indices through index shift / offset and the I->RGBA maps; RGBA byte
 * and float images through scale and bias, and through the R->R .. A->A maps with
 * GL_MAP_COLOR; each texture drawn with GL_REPLACE on a quad (GL_NEAREST), and read
 * back with glGetTexImage (printed). */
#include "tex_common.h"

static void upload_and_draw(float x, float y, GLenum format, GLenum type, const void *data,
                            int w, int h, const char *label)
{
    unsigned char back[8 * 8 * 4];
    int i;
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, format, type, data);
    glEnable(GL_TEXTURE_2D);
    tex_quad(x, y, x + 40, y + 40, 0, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_2D);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    printf("%s:", label);
    for (i = 0; i < 4 * 4; i++)
        printf(" %d", back[i]);
    printf("\n");
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(200, 100);
    static const GLubyte bitmap[8] = {0xA5, 0x3C, 0xF0, 0x0F, 0x81, 0x7E, 0x55, 0xAA};
    static const GLfloat r_map[] = {0.1f, 0.9f}, g_map[] = {0.3f, 0.0f};
    static const GLfloat b_map[] = {1.0f, 0.2f}, a_map[] = {1.0f, 0.6f};
    static const GLfloat ramp[8] = {0.0f, 0.15f, 0.3f, 0.45f, 0.6f, 0.75f, 0.9f, 1.0f};
    static const GLfloat half_ramp[4] = {1.0f, 0.66f, 0.33f, 0.0f};
    GLubyte indices[4 * 4], rgba[4 * 4 * 4];
    GLfloat floats[4 * 4 * 4];
    int i;

    for (i = 0; i < 16; i++) {
        indices[i] = (GLubyte)(i * 3);
        rgba[4 * i + 0] = (GLubyte)(i * 16);
        rgba[4 * i + 1] = (GLubyte)(255 - i * 13);
        rgba[4 * i + 2] = (GLubyte)(i * 7 + 40);
        rgba[4 * i + 3] = (GLubyte)(200 - i * 5);
        floats[4 * i + 0] = (float)i / 15.0f;
        floats[4 * i + 1] = 1.0f - (float)i / 20.0f;
        floats[4 * i + 2] = 0.37f;
        floats[4 * i + 3] = 0.8f;
    }
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);

    /* Colour indices: 1-bit bitmap, then bytes with shift and offset, 8-entry maps. */
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 2, r_map);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 2, g_map);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 2, b_map);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, a_map);
    upload_and_draw(5, 5, GL_COLOR_INDEX, GL_BITMAP, bitmap, 8, 8, "bitmap indices");
    glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 8, ramp);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_G, 8, ramp);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_B, 4, half_ramp);
    glPixelMapfv(GL_PIXEL_MAP_I_TO_A, 2, a_map);
    glPixelTransferi(GL_INDEX_SHIFT, 1);
    glPixelTransferi(GL_INDEX_OFFSET, 3);
    upload_and_draw(55, 5, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, indices, 4, 4, "byte indices");
    glPixelTransferi(GL_INDEX_SHIFT, 0);
    glPixelTransferi(GL_INDEX_OFFSET, 0);

    /* Colours: scale and bias, on bytes and floats. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glPixelTransferf(GL_GREEN_BIAS, 0.25f);
    glPixelTransferf(GL_BLUE_SCALE, 2.0f);
    glPixelTransferf(GL_ALPHA_BIAS, -0.3f);
    upload_and_draw(105, 5, GL_RGBA, GL_UNSIGNED_BYTE, rgba, 4, 4, "bytes scaled");
    upload_and_draw(155, 5, GL_RGBA, GL_FLOAT, floats, 4, 4, "floats scaled");

    /* Colour maps. */
    glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 8, ramp);
    glPixelMapfv(GL_PIXEL_MAP_G_TO_G, 4, half_ramp);
    glPixelMapfv(GL_PIXEL_MAP_B_TO_B, 2, b_map);
    glPixelMapfv(GL_PIXEL_MAP_A_TO_A, 2, a_map);
    glPixelTransferi(GL_MAP_COLOR, GL_TRUE);
    upload_and_draw(5, 55, GL_RGBA, GL_UNSIGNED_BYTE, rgba, 4, 4, "bytes mapped");
    upload_and_draw(55, 55, GL_RGBA, GL_FLOAT, floats, 4, 4, "floats mapped");
    glPixelTransferi(GL_MAP_COLOR, GL_FALSE);
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    glPixelTransferf(GL_GREEN_BIAS, 0.0f);
    glPixelTransferf(GL_BLUE_SCALE, 1.0f);
    glPixelTransferf(GL_ALPHA_BIAS, 0.0f);
    upload_and_draw(105, 55, GL_RGBA, GL_UNSIGNED_BYTE, rgba, 4, 4, "bytes plain");
    printf("error 0x%x\n", glGetError());
    ct_finish(&win, out);
    return 0;
}
