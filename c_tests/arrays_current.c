/* arrays_current: what vertex-array draws leave as the current colour, normal and
 * texture coordinates (Mesa: glDrawArrays and glDrawElements leave them as they were;
 * glArrayElement sets them as glColor would; a display list made of array draws sets
 * them to its last vertex's when called), and a triangle drawn after each with the
 * current colour. */
#include "common.h"

#define W 96
#define H 32

static const GLfloat verts[] = {0, 0, 1, 0, 0, 1};
static const GLubyte colors[] = {255, 0, 0, 0, 255, 0, 0, 0, 255};
static const GLfloat normals[] = {1, 0, 0, 0, 1, 0, 0, 0, -1};
static const GLfloat texcoords[] = {0.25f, 0.5f, 0.75f, 0.125f, 0.5f, 1.0f};

static void print_current(const char *what)
{
    GLfloat c[4], n[3], t[4];
    char label[96];
    glGetFloatv(GL_CURRENT_COLOR, c);
    glGetFloatv(GL_CURRENT_NORMAL, n);
    glGetFloatv(GL_CURRENT_TEXTURE_COORDS, t);
    snprintf(label, sizeof label, "%s: colour", what);
    ct_print_floats(label, c, 4);
    snprintf(label, sizeof label, "%s: normal", what);
    ct_print_floats(label, n, 3);
    snprintf(label, sizeof label, "%s: texcoord", what);
    ct_print_floats(label, t, 4);
}

/* A triangle at column `k` in the current colour (no arrays). */
static void triangle(int k)
{
    glBegin(GL_TRIANGLES);
    glVertex2f((float)(k * 16 + 2), 2);
    glVertex2f((float)(k * 16 + 14), 2);
    glVertex2f((float)(k * 16 + 8), 14);
    glEnd();
}

static void arrays(int on)
{
    void (*f)(GLenum) = on ? glEnableClientState : glDisableClientState;
    f(GL_COLOR_ARRAY);
    f(GL_NORMAL_ARRAY);
    f(GL_TEXTURE_COORD_ARRAY);
}

int main(int argc, char **argv)
{
    static const GLubyte idx[] = {0, 1, 2};
    GLuint list;
    ct_window win = ct_open(W, H);
    ct_pixel_projection(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glVertexPointer(2, GL_FLOAT, 0, verts);
    glColorPointer(3, GL_UNSIGNED_BYTE, 0, colors);
    glNormalPointer(GL_FLOAT, 0, normals);
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords);
    glEnableClientState(GL_VERTEX_ARRAY);

    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glTranslatef(40, 18, 0);
    glScalef(10, 10, 1);

    glColor3f(1, 1, 1);
    glNormal3f(0, 0, 1);
    glTexCoord2f(0, 0);
    arrays(1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    arrays(0);
    print_current("after glDrawArrays");

    glColor3f(0.5f, 0.5f, 1);
    arrays(1);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
    arrays(0);
    print_current("after glDrawElements");

    arrays(1);
    glBegin(GL_TRIANGLES);
    glArrayElement(0);
    glArrayElement(1);
    glArrayElement(2);
    glEnd();
    arrays(0);
    print_current("after glArrayElement");

    glColor3f(1, 1, 0);
    arrays(1);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    print_current("after compiling glDrawArrays");
    glCallList(list);
    arrays(0);
    print_current("after calling it");
    glPopMatrix();

    glColor3f(1, 1, 1);
    arrays(1);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    arrays(0);
    triangle(0);
    glColor3f(0.2f, 0.8f, 0.2f);
    arrays(1);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_BYTE, idx);
    arrays(0);
    triangle(1);
    ct_check("end");
    ct_finish(&win, ct_path(argc, argv));
    return 0;
}
