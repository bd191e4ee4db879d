/* tex_dlist: texture commands compiled into display lists: glTexImage2D (the
 * image is copied at compile time: changing the client memory afterwards does
 * not change the list), glBindTexture, glTexParameteri, glTexEnvi/fv,
 * glTexGeni, glTexSubImage2D; and glPushAttrib(GL_TEXTURE_BIT) restoring
 * bindings, parameters and the environment. */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 100);
    unsigned char px[8 * 8 * 4];
    GLfloat env[4] = {0.0f, 0.3f, 1.0f, 1.0f};
    GLfloat plane[4] = {0.05f, 0.0f, 0.0f, 0.0f};
    GLuint tex[2], list;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(2, tex);
    tex_checker(px, 8, 8, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_BLEND);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, env);
    glEndList();
    memset(px, 255, sizeof px); /* must not reach the list */
    glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
    glBindTexture(GL_TEXTURE_2D, tex[1]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px + 4 * 8 * 4);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    glEndList();
    glEnable(GL_TEXTURE_2D);
    glCallList(list);
    glColor3f(1.0f, 0.6f, 0.2f);
    tex_quad(5, 5, 45, 45, 0, 0, 0, 1, 1);
    glPushAttrib(GL_TEXTURE_BIT);
    glCallList(list + 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_GEN_S);
    tex_quad(55, 5, 95, 45, 0, 0, 0, 1, 1);
    glPopAttrib();
    /* Back to tex[0], GL_BLEND, no texgen. */
    tex_quad(105, 5, 145, 45, 0, 0, 0, 2, 2);
    glPushAttrib(GL_TEXTURE_BIT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glPopAttrib();
    /* The parameter change is undone. */
    tex_quad(5, 55, 45, 95, 0, 0, 0, 1, 1);
    glCallList(list + 1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tex_quad(55, 55, 95, 95, 0, 0, 0, 1, 1);
    /* Incomplete textures turn texturing off: a missing mipmap level, and a
     * level of another internal format. */
    glDeleteTextures(2, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glColor3f(0.2f, 0.8f, 0.3f);
    tex_quad(105, 55, 125, 75, 0, 0, 0, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 2, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    tex_quad(130, 55, 150, 75, 0, 0, 0, 1, 1);
    glTexImage2D(GL_TEXTURE_2D, 3, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    tex_quad(105, 78, 150, 98, 0, 0, 0, 1, 1);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
