/* tex_checker: a checkerboard textured quad in perspective, NEAREST on the
 * left and LINEAR on the right (magnified near, minified far), plus a small
 * screen-aligned quad and a GL_MODULATE quad with vertex colours. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(256, 192);
    GLuint tex[2];

    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    tex_upload_checker(16, 16, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_upload_checker(16, 16, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 0.5, 50.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Receding floors. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-1.2f, -0.5f, -0.6f);
    glTexCoord2f(2, 0); glVertex3f(-0.05f, -0.5f, -0.6f);
    glTexCoord2f(2, 6); glVertex3f(-0.05f, -0.5f, -12.0f);
    glTexCoord2f(0, 6); glVertex3f(-1.2f, -0.5f, -12.0f);
    glEnd();
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(0.05f, -0.5f, -0.6f);
    glTexCoord2f(2, 0); glVertex3f(1.2f, -0.5f, -0.6f);
    glTexCoord2f(2, 6); glVertex3f(1.2f, -0.5f, -12.0f);
    glTexCoord2f(0, 6); glVertex3f(0.05f, -0.5f, -12.0f);
    glEnd();

    /* A tilted magnified quad, LINEAR, with MODULATE and vertex colours. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glPushMatrix();
    glTranslatef(0.3f, 0.25f, -1.5f);
    glRotatef(35.0f, 0.3f, 1.0f, 0.2f);
    glBegin(GL_TRIANGLE_FAN);
    glColor3f(1, 1, 1); glTexCoord2f(0, 0); glVertex2f(-0.3f, -0.2f);
    glColor3f(1, 0.5f, 0.5f); glTexCoord2f(1, 0); glVertex2f(0.3f, -0.2f);
    glColor3f(0.5f, 1, 0.5f); glTexCoord2f(1, 1); glVertex2f(0.3f, 0.2f);
    glColor3f(0.5f, 0.5f, 1); glTexCoord2f(0, 1); glVertex2f(-0.3f, 0.2f);
    glEnd();
    glPopMatrix();

    /* Screen-aligned, NEAREST, texel-for-pixel and x2. */
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glColor3f(1, 1, 1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 256, 0, 192, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    tex_quad(4, 150, 20, 166, 0, 0, 0, 1, 1);
    tex_quad(30, 150, 62, 182, 0, 0, 0, 1, 1);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_quad(70, 150, 102, 182, 0, 0, 0, 1, 1);
    tex_quad(110, 150, 123, 163, 0, 0.1f, 0.2f, 0.9f, 1.3f);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
