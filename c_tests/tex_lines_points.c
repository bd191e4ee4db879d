/* tex_lines_points: textured lines (x-major, y-major, wide, a strip under
 * perspective) and points of several sizes, with a 2D checkerboard (LINEAR and
 * NEAREST) and a 1D ramp texture. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 120);
    unsigned char ramp[16 * 4];
    GLuint tex[3];
    int i;

    for (i = 0; i < 16; i++) {
        ramp[4 * i] = (unsigned char)(i * 16);
        ramp[4 * i + 1] = (unsigned char)(255 - i * 16);
        ramp[4 * i + 2] = (unsigned char)(i % 2 ? 200 : 40);
        ramp[4 * i + 3] = 255;
    }
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glGenTextures(3, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    tex_upload_checker(8, 8, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_upload_mipmaps(16);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_1D, tex[2]);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, ramp);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glColor3f(1, 1, 1);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glTexCoord2f(0, i / 6.0f); glVertex2f(5, 5 + i * 3.3f);
        glTexCoord2f(2, i / 6.0f); glVertex2f(75, 9 + i * 3.7f);
        glTexCoord2f(i / 6.0f, 0); glVertex2f(85 + i * 4.2f, 4);
        glTexCoord2f(i / 6.0f, 1.5f); glVertex2f(88 + i * 4.5f, 55);
    }
    glEnd();
    glLineWidth(3.0f);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 0.5f, 0.5f); glTexCoord2f(0, 0); glVertex2f(10, 40);
    glColor3f(0.5f, 1, 0.5f); glTexCoord2f(1, 0.3f); glVertex2f(40, 60);
    glColor3f(0.5f, 0.5f, 1); glTexCoord2f(0.2f, 1); glVertex2f(70, 45);
    glEnd();
    glLineWidth(1.0f);
    /* Points. */
    glColor3f(1, 1, 1);
    for (i = 0; i < 8; i++) {
        glPointSize(1.0f + i);
        glBegin(GL_POINTS);
        glTexCoord2f(i / 8.0f + 0.05f, 0.3f);
        glVertex2f(10 + i * 12.0f, 75);
        glEnd();
    }
    /* Minified lines with mipmaps. */
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glBegin(GL_LINES);
    for (i = 0; i < 5; i++) {
        glTexCoord2f(0, 0); glVertex2f(100, 62 + i * 2.0f);
        glTexCoord2f(8.0f * (i + 1), 1); glVertex2f(155, 70 + i * 2.0f);
    }
    glEnd();
    /* 1D texture on lines and points (2D off). */
    glDisable(GL_TEXTURE_2D);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_LINES);
    glTexCoord1f(0); glVertex2f(5, 95);
    glTexCoord1f(1); glVertex2f(155, 100);
    glTexCoord1f(-0.5f); glVertex2f(5, 105);
    glTexCoord1f(1.5f); glVertex2f(155, 112);
    glEnd();
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++) {
        glTexCoord1f(i / 10.0f);
        glVertex2f(8 + i * 15.0f, 88);
    }
    glEnd();
    /* Perspective strip. */
    glDisable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -0.75, 0.75, 1, 20);
    glMatrixMode(GL_MODELVIEW);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 6; i++) {
        glTexCoord2f(i * 0.4f, i * 0.25f);
        glVertex3f(0.2f + (i % 2) * 0.5f, -0.6f + i * 0.05f, -1.5f - i * 2.0f);
    }
    glEnd();
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
