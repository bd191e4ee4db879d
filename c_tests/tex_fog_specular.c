/* tex_fog_specular: separate specular colour with fog on triangles, untextured
 * (left) and textured (right): the sum of the textured colour and the specular
 * is not clamped before fog mixes in the fog colour (Mesa fragment program
 * order), only the result is. */
#include "tex_common.h"
int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 120);
    GLfloat fog_color[4] = {0.5f, 0.5f, 0.6f, 1.0f};
    GLfloat spec[4] = {1, 1, 1, 1};
    GLfloat light_pos[4] = {0.3f, 0.5f, 1.0f, 0.0f};
    GLuint tex; int k;
    glClearColor(0.2f, 0.2f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    tex_upload_checker(8, 8, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glMatrixMode(GL_PROJECTION);
    glFrustum(-0.5, 0.5, -0.375, 0.375, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0.5f);
    glFogf(GL_FOG_END, 6.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 5.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    for (k = 0; k < 2; k++) {
        if (k) glEnable(GL_TEXTURE_2D);
        glLoadIdentity();
        glTranslatef(k ? 0.45f : -0.45f, 0, -1.5f);
        glRotatef(20, 1, 0, 0);
        glBegin(GL_QUADS);
        glNormal3f(-0.3f, -0.3f, 1); glTexCoord2f(0, 0); glVertex3f(-0.4f, -0.4f, 0);
        glNormal3f(0.3f, -0.3f, 1); glTexCoord2f(1, 0); glVertex3f(0.4f, -0.4f, 0);
        glNormal3f(0.3f, 0.3f, 1); glTexCoord2f(1, 1); glVertex3f(0.4f, 0.4f, -1.5f);
        glNormal3f(-0.3f, 0.3f, 1); glTexCoord2f(0, 1); glVertex3f(-0.4f, 0.4f, -1.5f);
        glEnd();
    }
    ct_finish(&win, out);
    return 0;
}
