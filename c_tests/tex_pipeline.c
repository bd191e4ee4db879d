/* tex_pipeline: texturing with the rest of the fragment pipeline: a textured
 * floor crossing the near plane (clipped), linear fog after texturing, an
 * alpha test on the texture's alpha, lighting with separate specular (added
 * after the texture), flat shading, depth test, and a quad clipped by a user
 * clip plane. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(200, 150);
    GLfloat fog_color[4] = {0.5f, 0.5f, 0.6f, 1.0f};
    GLfloat spec[4] = {1, 1, 1, 1};
    GLfloat light_pos[4] = {0.3f, 1.0f, 1.0f, 0.0f};
    GLdouble plane[4] = {1.0, 0.3, 0.0, 0.2};
    GLuint tex[2];

    glClearColor(0.5f, 0.5f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glGenTextures(2, tex);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    tex_upload_mipmaps(16);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    tex_upload_checker(8, 8, 2);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.375, 0.375, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Floor from behind the eye to far away: clipped at the near plane. */
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 2.0f);
    glFogf(GL_FOG_END, 20.0f);
    glFogfv(GL_FOG_COLOR, fog_color);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(1.0f, 0.9f, 0.8f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex3f(-3.0f, -0.6f, 2.0f);
    glTexCoord2f(4, 0); glVertex3f(3.0f, -0.6f, 2.0f);
    glTexCoord2f(4, 12); glVertex3f(3.0f, -0.6f, -25.0f);
    glTexCoord2f(0, 12); glVertex3f(-3.0f, -0.6f, -25.0f);
    glEnd();
    glDisable(GL_FOG);

    /* Lit, separate specular, alpha tested on the texture's alpha. */
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.75f);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glPushMatrix();
    glTranslatef(-0.5f, 0.15f, -2.5f);
    glRotatef(-30.0f, 0, 1, 0);
    glNormal3f(0, 0, 1);
    tex_quad(-0.5f, -0.4f, 0.5f, 0.4f, 0.0f, 0, 0, 1, 1);
    glPopMatrix();
    glDisable(GL_ALPHA_TEST);
    glDisable(GL_LIGHTING);

    /* Flat shaded, user clip plane. */
    glShadeModel(GL_FLAT);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glPushMatrix();
    glTranslatef(0.6f, 0.2f, -2.0f);
    glRotatef(20.0f, 1, 0, 0);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0.3f, 0.3f); glTexCoord2f(0, 0); glVertex2f(-0.5f, -0.4f);
    glColor3f(0.3f, 1, 0.3f); glTexCoord2f(1, 0); glVertex2f(0.5f, -0.4f);
    glColor3f(0.6f, 0.6f, 1); glTexCoord2f(0.5f, 1); glVertex2f(0.0f, 0.5f);
    glEnd();
    glPopMatrix();
    glDisable(GL_CLIP_PLANE0);
    glShadeModel(GL_SMOOTH);

    /* Lit, fogged, textured lines and points: the texture applies before the
     * secondary colour and fog. */
    glEnable(GL_FOG);
    glEnable(GL_LIGHTING);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glLineWidth(2.0f);
    glBegin(GL_LINES);
    glNormal3f(0, 0.3f, 1);
    glTexCoord2f(0, 0.1f); glVertex3f(-1.0f, 0.5f, -2.0f);
    glTexCoord2f(2, 0.4f); glVertex3f(1.0f, 0.45f, -9.0f);
    glNormal3f(0.4f, 0.8f, 0.5f);
    glTexCoord2f(0.2f, 0); glVertex3f(-0.3f, -0.2f, -1.5f);
    glTexCoord2f(0.6f, 3); glVertex3f(-0.1f, 0.6f, -12.0f);
    glEnd();
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    glTexCoord2f(0.1f, 0.1f); glVertex3f(0.8f, 0.55f, -2.2f);
    glTexCoord2f(0.6f, 0.1f); glVertex3f(0.9f, 0.5f, -6.0f);
    glTexCoord2f(0.3f, 0.8f); glVertex3f(1.2f, 0.6f, -14.0f);
    glEnd();
    glDisable(GL_LIGHTING);
    glDisable(GL_FOG);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
