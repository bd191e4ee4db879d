/* tex_arrays: texture coordinates from vertex arrays (glTexCoordPointer with
 * 2 and 4 components, glDrawArrays, glDrawElements, glInterleavedArrays
 * GL_T2F_V3F and GL_T4F_V4F), and textured quads replayed from a display list
 * (Mesa splits those along the other diagonal). */
#include "tex_common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(200, 120);
    static const GLfloat pos[8] = {10, 10, 60, 14, 56, 55, 12, 50};
    static const GLfloat tc2[8] = {0, 0, 1.5f, 0, 1.5f, 1.5f, 0, 1.5f};
    static const GLfloat tc4[16] = {0, 0, 0, 1, 2, 0, 0, 2, 2, 2, 0, 2, 0, 1, 0, 1};
    static const GLushort idx[6] = {0, 1, 2, 0, 2, 3};
    static const GLfloat t2v3[20] = {0, 0, 130, 10, 0, 1, 0, 190, 12, 0,
                                     1, 1, 186, 58, 0, 0, 1, 128, 52, 0};
    static const GLfloat t4v4[32] = {0, 0, 0, 1, 10, 65, 0, 1, 3, 0, 0, 3, 70, 65, 0, 1,
                                     3, 3, 0, 3, 70, 110, 0, 1, 0, 1, 0, 1, 10, 110, 0, 1};
    GLuint tex, list;

    glClearColor(0.0f, 0.1f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 200, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    tex_upload_checker(8, 8, 4);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_2D);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, pos);
    glTexCoordPointer(2, GL_FLOAT, 0, tc2);
    glDrawArrays(GL_QUADS, 0, 4);
    glTranslatef(60, 0, 0);
    glTexCoordPointer(4, GL_FLOAT, 0, tc4);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_SHORT, idx);
    glLoadIdentity();
    glInterleavedArrays(GL_T2F_V3F, 0, t2v3);
    glDrawArrays(GL_QUADS, 0, 4);
    glInterleavedArrays(GL_T4F_V4F, 0, t4v4);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    tex_quad(80, 64, 130, 112, 0, 0, 0, 1.7f, 1.3f);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(140, 66);
    glTexCoord2f(2, 0.2f); glVertex2f(195, 70);
    glTexCoord2f(1.8f, 2); glVertex2f(190, 115);
    glTexCoord2f(-0.2f, 1.7f); glVertex2f(138, 108);
    glEnd();
    glEndList();
    glCallList(list);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
