/* tex_copy: glCopyTexImage2D / glCopyTexSubImage2D from the framebuffer,
 * glCopyTexImage1D / glCopyTexSubImage1D, glTexSubImage2D with unpack skips
 * and row length, and glTexSubImage1D; each result drawn on a quad. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(200, 140);
    unsigned char px[16 * 16 * 4], sub[10 * 10 * 3];
    GLuint tex[4];
    int i;

    glClearColor(0.2f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 140, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    /* Something to copy: smooth triangles in the corner. */
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(0, 0);
    glColor3f(0, 1, 0); glVertex2f(32, 0);
    glColor3f(0, 0, 1); glVertex2f(0, 32);
    glColor3f(1, 1, 0); glVertex2f(32, 0);
    glColor3f(0, 1, 1); glVertex2f(32, 32);
    glColor3f(1, 0, 1); glVertex2f(0, 32);
    glEnd();
    glGenTextures(4, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 32, 32, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_upload_checker(16, 16, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 6, 10, 12, 8, 7);
    /* A sub-image from a larger client image: skip 2 rows and 3 pixels of a
     * 10-wide RGB image. */
    for (i = 0; i < 10 * 10 * 3; i++)
        sub[i] = (unsigned char)(i * 7);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 10);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 2);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 3);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 9, 1, 5, 4, GL_RGB, GL_UNSIGNED_BYTE, sub);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    glPixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    glPixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    /* 1D copies of a framebuffer row. */
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 20, 32, 0);
    glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 8, 0, 3, 8);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    tex_checker(px, 16, 1, 4);
    glTexSubImage1D(GL_TEXTURE_1D, 0, 24, 6, GL_RGBA, GL_UNSIGNED_BYTE, px);
    /* A luminance copy. */
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 0, 0, 16, 16, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);

    glColor3f(1, 1, 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    tex_quad(40, 4, 104, 68, 0, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_quad(110, 4, 174, 68, 0, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[3]);
    tex_quad(40, 74, 80, 114, 0, 0, 0, 1, 1);
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    tex_quad(90, 74, 190, 134, 0, 0, 0, 1, 1);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
