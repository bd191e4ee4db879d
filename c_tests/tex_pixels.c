/* tex_pixels: texturing applies to glBitmap and glDrawPixels fragments, which
 * take the raster position's texture coordinates: colour images and bitmaps
 * under GL_MODULATE and GL_REPLACE with a texture enabled (each bitmap flushed
 * at once: Mesa's bitmap cache would draw it with a later state). */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(128, 64);
    unsigned char img[16 * 16 * 4], bits[16 * 2];
    GLuint tex;
    int i;

    glClearColor(0.1f, 0.1f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 128, 0, 64, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    tex_upload_checker(4, 4, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    for (i = 0; i < 16 * 16; i++) {
        img[4 * i] = (unsigned char)(i * 3);
        img[4 * i + 1] = (unsigned char)(255 - i);
        img[4 * i + 2] = 128;
        img[4 * i + 3] = 255;
    }
    for (i = 0; i < 32; i++)
        bits[i] = (unsigned char)(0xA5 ^ i);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glColor3f(1.0f, 1.0f, 0.5f);
    glTexCoord2f(0.1f, 0.1f);
    glRasterPos2i(4, 4);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexCoord2f(0.6f, 0.3f);
    glRasterPos2i(24, 4);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexCoord2f(0.3f, 0.8f);
    glRasterPos2i(44, 4);
    glBitmap(16, 16, 0, 0, 0, 0, bits);
    /* Mesa caches bitmaps and draws them with the state of a later flush. */
    glFinish();
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glTexCoord2f(0.8f, 0.8f);
    glRasterPos2i(64, 4);
    glBitmap(16, 16, 0, 0, 0, 0, bits);
    glFinish();
    glRasterPos2i(84, 4);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPixelZoom(2.0f, 1.5f);
    glTexCoord2f(0.6f, 0.6f);
    glRasterPos2i(4, 28);
    glDrawPixels(16, 16, GL_RGBA, GL_UNSIGNED_BYTE, img);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
