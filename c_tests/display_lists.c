/* display_lists: glGenLists/glNewList/glEndList/glCallList(s)/glListBase/
 * glDeleteLists/glIsList: GL_COMPILE vs GL_COMPILE_AND_EXECUTE, nested lists,
 * every glCallLists type, matrices, colours, lighting and glBegin/glEnd inside
 * lists, queries during compilation (executed, not recorded), and errors. */
#include "common.h"

static void quad(float x, float y, float s)
{
    glBegin(GL_QUADS);
    glVertex2f(x, y);
    glVertex2f(x + s, y);
    glVertex2f(x + s, y + s);
    glVertex2f(x, y + s);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLuint base, nested, lit;
    GLint value = -1;
    GLubyte ub[3] = {0, 1, 2};
    GLshort sh[2] = {2, 0};
    GLuint ui[2] = {1, 2};
    GLfloat fl[2] = {0.0f, 2.0f};
    GLubyte two[4] = {0, 1, 0, 2};
    GLfloat light_pos[4] = {1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat red[4] = {1.0f, 0.2f, 0.1f, 1.0f};
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    base = glGenLists(3);
    printf("glGenLists(3) = %u, glIsList(base+2) = %d, glIsList(base+3) = %d\n",
           base, glIsList(base + 2), glIsList(base + 3));

    /* base: a red quad at the current origin; base+1: green; base+2: blue. */
    glNewList(base, GL_COMPILE);
    glColor3f(1.0f, 0.0f, 0.0f);
    quad(0.0f, 0.0f, 18.0f);
    glTranslatef(22.0f, 0.0f, 0.0f);
    glEndList();
    glNewList(base + 1, GL_COMPILE);
    glGetIntegerv(GL_LIST_INDEX, &value); /* executes now */
    glColor3f(0.0f, 1.0f, 0.0f);
    quad(0.0f, 0.0f, 18.0f);
    glTranslatef(22.0f, 0.0f, 0.0f);
    glEndList();
    printf("GL_LIST_INDEX while compiling base+1: %d\n", value - (GLint)base);
    glGetIntegerv(GL_LIST_INDEX, &value);
    printf("GL_LIST_INDEX after glEndList: %d\n", value);
    glNewList(base + 2, GL_COMPILE_AND_EXECUTE); /* draws once now, at (10, 10) */
    glPushMatrix();
    glTranslatef(10.0f, 10.0f, 0.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    quad(0.0f, 0.0f, 18.0f);
    glPopMatrix();
    glEndList();

    /* Each glCallLists type, one row each, with the list base. */
    glListBase(base);
    {
        struct { GLenum type; GLsizei n; const void *names; } rows[] = {
            {GL_UNSIGNED_BYTE, 3, ub}, {GL_SHORT, 2, sh}, {GL_UNSIGNED_INT, 2, ui},
            {GL_FLOAT, 2, fl}, {GL_2_BYTES, 2, two},
        };
        for (i = 0; i < 5; i++) {
            glPushMatrix();
            glTranslatef(60.0f, 40.0f + 22.0f * i, 0.0f);
            glCallLists(rows[i].n, rows[i].type, rows[i].names);
            glPopMatrix();
        }
    }
    glListBase(0);

    /* Nested: a list calling other lists, called twice. */
    nested = glGenLists(1);
    glNewList(nested, GL_COMPILE);
    glCallList(base);
    glCallList(base + 1);
    glCallList(base + 1);
    glEndList();
    glPushMatrix();
    glTranslatef(10.0f, 160.0f, 0.0f);
    glCallList(nested);
    glCallList(nested);
    glPopMatrix();

    /* Lighting state recorded in a list. */
    lit = glGenLists(1);
    glNewList(lit, GL_COMPILE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, red);
    glNormal3f(0.0f, 0.0f, 1.0f);
    quad(220.0f, 20.0f, 60.0f);
    glDisable(GL_LIGHTING);
    glEndList();
    red[1] = 1.0f; /* must not affect the recorded copy */
    glCallList(lit);

    /* Deleting and re-using names. */
    glDeleteLists(base + 1, 1);
    printf("after delete: glIsList(base+1) = %d, glIsList(base) = %d\n",
           glIsList(base + 1), glIsList(base));
    glCallList(base + 1); /* no longer exists: nothing */
    glCallList(987654);   /* never existed: nothing */
    ct_check("calling missing lists");

    /* Errors. */
    glEndList();
    ct_check("glEndList without glNewList");
    glNewList(0, GL_COMPILE);
    ct_check("glNewList(0)");
    glNewList(nested + 5, 0x1234);
    ct_check("glNewList bad mode");
    glNewList(nested + 5, GL_COMPILE);
    glNewList(nested + 6, GL_COMPILE);
    ct_check("glNewList inside glNewList");
    glEndList();
    glCallLists(-1, GL_UNSIGNED_BYTE, ub);
    ct_check("glCallLists(-1)");
    glCallLists(1, 0x1234, ub);
    ct_check("glCallLists bad type");
    printf("glGenLists(0) = %u\n", glGenLists(0));
    glGenLists(-1);
    ct_check("glGenLists(-1)");
    glGetIntegerv(GL_MAX_LIST_NESTING, &value);
    printf("GL_MAX_LIST_NESTING >= 64: %d\n", value >= 64);
    ct_check("end");

    ct_finish(&win, out);
    return 0;
}
