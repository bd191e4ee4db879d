/* multi_draw: GL 1.4's glMultiDrawArrays and glMultiDrawElements
 * (EXT_multi_draw_arrays): each sub-draw drawn as its glDrawArrays /
 * glDrawElements, with zero counts skipped: quads, strips and fans, lit and
 * unlit, textured, smooth and flat, from client memory and from buffer
 * objects (vertices and indices), compiled into display lists (GL_COMPILE and
 * GL_COMPILE_AND_EXECUTE). On stdout the errors as Mesa raises them: the
 * primcount, the mode, the type and the counts, in Mesa's order, inside
 * glBegin/glEnd, and in lists (raised when the list runs). */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 256
#define H 256
#define N 64

static GLfloat pos[N][3], nrm[N][3], col[N][4], tex[N][2];

/* Grid vertices: row r (0..7), column c (0..7): vertex 8r + c. */
static void make_arrays(void)
{
    int r, c;
    for (r = 0; r < 8; r++)
        for (c = 0; c < 8; c++) {
            int i = 8 * r + c;
            pos[i][0] = (float)c / 7.0f * 0.9f + 0.05f;
            pos[i][1] = (float)r / 7.0f * 0.9f + 0.05f;
            pos[i][2] = 0.1f * (float)((r + c) % 3) - 0.1f;
            nrm[i][0] = 0.2f * (float)(c - 3);
            nrm[i][1] = 0.15f * (float)(r - 4);
            nrm[i][2] = 1.0f;
            col[i][0] = (float)c / 7.0f;
            col[i][1] = (float)r / 7.0f;
            col[i][2] = 1.0f - (float)(r + c) / 14.0f;
            col[i][3] = 1.0f;
            tex[i][0] = (float)c / 7.0f * 2.0f;
            tex[i][1] = (float)r / 7.0f * 2.0f;
        }
}

/* Nine quads, four corners each (red, green, blue, white): 2 rows of 4 and one
 * reaching out of the view volume on the left. */
static GLfloat qpos[36][2], qcol[36][3];

static void make_quads(void)
{
    static const GLfloat corner[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    static const GLfloat color[4][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
    int k, j;
    for (k = 0; k < 9; k++)
        for (j = 0; j < 4; j++) {
            float x0 = k < 8 ? 0.05f + 0.23f * (float)(k % 4) : -0.1f;
            float y0 = k < 8 ? 0.05f + 0.46f * (float)(k / 4) : 0.3f;
            qpos[4 * k + j][0] = x0 + 0.2f * corner[j][0] + 0.03f * (float)(j == 2);
            qpos[4 * k + j][1] = y0 + 0.4f * corner[j][1] - 0.05f * (float)(j == 3);
            memcpy(qcol[4 * k + j], color[j], sizeof color[j]);
        }
}

static void at(float x, float y)
{
    glLoadIdentity();
    glTranslatef(x, y, 0);
}

int main(int argc, char **argv)
{
    const char *path = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    static const GLubyte checker[4 * 4 * 3] = {
        230, 230, 230, 70,  70,  70,  230, 230, 230, 70,  70,  70,
        70,  70,  70,  230, 230, 230, 70,  70,  70,  230, 230, 230,
        230, 230, 230, 70,  70,  70,  230, 230, 230, 70,  70,  70,
        70,  70,  70,  230, 230, 230, 70,  70,  70,  230, 230, 230,
    };
    /* Strips: rows 0-1, 2-3 and 4-5 of the grid as quad strips / triangle strips
     * (16 vertices each, interleaved rows). */
    static GLushort strips[3][16];
    static GLubyte quads[2][12];
    static const GLint first[4] = {0, 8, 40, 60};
    static const GLsizei count[4] = {8, 0, 4, 4};
    static const GLsizei strip_count[3] = {16, 12, 0};
    static const GLsizei quad_count[2] = {12, 8};
    const void *strip_ptr[3], *quad_ptr[2];
    const float light_pos[4] = {0.3f, 0.4f, 1.0f, 0.0f};
    GLuint texture, buffers[2], list;
    int i, s;

    make_arrays();
    for (s = 0; s < 3; s++) {
        for (i = 0; i < 8; i++) {
            strips[s][2 * i] = (GLushort)(8 * (2 * s + 1) + i);
            strips[s][2 * i + 1] = (GLushort)(8 * (2 * s) + i);
        }
        strip_ptr[s] = strips[s];
    }
    for (s = 0; s < 2; s++) {
        for (i = 0; i < 3; i++) {
            int base = 8 * (6 * s + 0) + 2 * i + s;
            quads[s][4 * i + 0] = (GLubyte)base;
            quads[s][4 * i + 1] = (GLubyte)(base + 1);
            quads[s][4 * i + 2] = (GLubyte)(base + 9);
            quads[s][4 * i + 3] = (GLubyte)(base + 8);
        }
        quad_ptr[s] = quads[s];
    }

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0, 4, 0, 4, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, checker);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glEnable(GL_LIGHT0);
    glEnable(GL_COLOR_MATERIAL);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    glColorPointer(4, GL_FLOAT, 0, col);
    glNormalPointer(GL_FLOAT, 0, nrm);
    glTexCoordPointer(2, GL_FLOAT, 0, tex);

    /* Row 0: glMultiDrawArrays of quads (the last draw reaching out of the view
     * volume, so Mesa cuts its quads the other way), strips, fans; flat; lit. */
    make_quads();
    at(0, 0);
    {
        static const GLint qfirst[3] = {0, 8, 20};
        static const GLsizei qcount[3] = {8, 4, 16};
        glVertexPointer(2, GL_FLOAT, 0, qpos);
        glColorPointer(3, GL_FLOAT, 0, qcol);
        glMultiDrawArrays(GL_QUADS, qfirst, qcount, 3);
        glVertexPointer(3, GL_FLOAT, 0, pos);
        glColorPointer(4, GL_FLOAT, 0, col);
    }
    at(1, 0);
    glMultiDrawArrays(GL_TRIANGLE_STRIP, first, count, 4);
    at(2, 0);
    glShadeModel(GL_FLAT);
    glMultiDrawArrays(GL_QUAD_STRIP, first, count, 3);
    glShadeModel(GL_SMOOTH);
    at(3, 0);
    glEnable(GL_LIGHTING);
    glMultiDrawArrays(GL_TRIANGLE_FAN, first, count, 4);
    glDisable(GL_LIGHTING);

    /* Row 1: glMultiDrawElements: quad strips, lit and textured quads, lines. */
    at(0, 1);
    glMultiDrawElements(GL_QUAD_STRIP, strip_count, GL_UNSIGNED_SHORT, strip_ptr, 3);
    at(1, 1);
    glEnable(GL_LIGHTING);
    glMultiDrawElements(GL_QUADS, quad_count, GL_UNSIGNED_BYTE, quad_ptr, 2);
    glDisable(GL_LIGHTING);
    at(2, 1);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glMultiDrawElements(GL_TRIANGLE_STRIP, strip_count, GL_UNSIGNED_SHORT, strip_ptr, 2);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY);
    glDisable(GL_TEXTURE_2D);
    at(3, 1);
    glMultiDrawElements(GL_LINE_STRIP, strip_count, GL_UNSIGNED_SHORT, strip_ptr, 3);
    glMultiDrawArrays(GL_POINTS, first, count, 4);

    /* Row 2: buffer objects: vertices in one, indices in another. */
    glGenBuffers(2, buffers);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, sizeof(pos), pos, GL_STATIC_DRAW);
    glVertexPointer(3, GL_FLOAT, 0, (const void *)0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    at(0, 2);
    glMultiDrawArrays(GL_QUAD_STRIP, first, count, 4);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof(strips), strips, GL_STATIC_DRAW);
    {
        const void *offsets[3] = {(const void *)0, (const void *)32, (const void *)64};
        const void *with_null[2] = {(const void *)0, (const void *)64};
        at(1, 2);
        glMultiDrawElements(GL_TRIANGLE_STRIP, strip_count, GL_UNSIGNED_SHORT, offsets, 3);
        /* Offset 0 is a NULL pointer: fine with an element buffer. */
        at(2, 2);
        glEnable(GL_LIGHTING);
        glMultiDrawElements(GL_QUAD_STRIP, strip_count, GL_UNSIGNED_SHORT, with_null, 2);
        glDisable(GL_LIGHTING);
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glVertexPointer(3, GL_FLOAT, 0, pos);
    /* Without an element buffer, one NULL among the pointers draws nothing. */
    {
        const void *with_null[2] = {strips[0], NULL};
        at(3, 2);
        glMultiDrawElements(GL_QUAD_STRIP, strip_count, GL_UNSIGNED_SHORT, with_null, 2);
        ct_check("NULL index pointer");
    }

    /* Row 3: display lists. */
    list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    at(0, 3);
    glMultiDrawArrays(GL_QUADS, first, count, 4);
    at(1, 3);
    glMultiDrawElements(GL_QUAD_STRIP, strip_count, GL_UNSIGNED_SHORT, strip_ptr, 3);
    glEndList();
    /* Changing the arrays after compiling changes nothing in the list. */
    glColorPointer(4, GL_FLOAT, 0, nrm);
    glCallList(list);
    glColorPointer(4, GL_FLOAT, 0, col);
    /* (A state change compiled after a draw, before glEndList, would apply to the
     * draw as executed: Mesa executes the change before it ends its buffered
     * vertices.) */
    glShadeModel(GL_FLAT);
    glNewList(list + 1, GL_COMPILE_AND_EXECUTE);
    at(2, 3);
    glMultiDrawElements(GL_QUADS, quad_count, GL_UNSIGNED_BYTE, quad_ptr, 2);
    glEndList();
    glShadeModel(GL_SMOOTH);
    at(3, 3);
    glEnable(GL_TEXTURE_2D);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glMultiDrawArrays(GL_TRIANGLES, first, count, 4);
    glDisable(GL_TEXTURE_2D);
    ct_check("no error so far");

    /* Errors, outside lists. */
    {
        GLint f2[2] = {0, 0};
        GLsizei c2[2] = {3, -1};
        GLubyte idx[3] = {0, 1, 2};
        const void *ip[2] = {idx, idx};
        glMultiDrawArrays(0x55, f2, c2, -1);
        ct_check("arrays: bad mode, negative primcount");
        glMultiDrawArrays(0x55, f2, c2, 2);
        ct_check("arrays: bad mode, negative count");
        glMultiDrawArrays(GL_TRIANGLES, f2, c2, 2);
        ct_check("arrays: negative count");
        f2[0] = -1;
        c2[1] = 3;
        /* (No arrays enabled: Mesa would read the element before the array.) */
        glDisableClientState(GL_VERTEX_ARRAY);
        glMultiDrawArrays(GL_TRIANGLES, f2, c2, 2);
        ct_check("arrays: negative first");
        glEnableClientState(GL_VERTEX_ARRAY);
        glMultiDrawArrays(GL_TRIANGLES, f2, c2, 0);
        ct_check("arrays: primcount 0");
        glBegin(GL_TRIANGLES);
        glMultiDrawArrays(GL_TRIANGLES, f2, c2, -1);
        glEnd();
        ct_check("arrays: inside begin/end");
        c2[1] = -1;
        glMultiDrawElements(0x55, c2, 0x1234, ip, -1);
        ct_check("elements: all bad");
        glMultiDrawElements(GL_POINTS, c2, 0x1234, ip, 2);
        ct_check("elements: bad type, negative count");
        glMultiDrawElements(GL_POINTS, c2, GL_UNSIGNED_BYTE, ip, 2);
        ct_check("elements: negative count");
        c2[1] = 3;
        glMultiDrawElements(0x55, c2, GL_UNSIGNED_BYTE, ip, 2);
        ct_check("elements: bad mode");
        glBegin(GL_TRIANGLES);
        glMultiDrawElements(GL_POINTS, c2, GL_UNSIGNED_BYTE, ip, 2);
        glEnd();
        ct_check("elements: inside begin/end");

        /* In lists: nothing at compile time, the error when the list runs. */
        c2[1] = -1;
        glNewList(list + 2, GL_COMPILE);
        glMultiDrawArrays(0x55, f2, c2, -1);
        ct_check("list arrays compiled");
        glEndList();
        glCallList(list + 2);
        ct_check("list arrays: bad mode, negative primcount");
        glNewList(list + 3, GL_COMPILE);
        glMultiDrawArrays(GL_POINTS, f2, c2, -1);
        glEndList();
        glCallList(list + 3);
        ct_check("list arrays: negative primcount");
        glNewList(list + 4, GL_COMPILE);
        glMultiDrawElements(GL_POINTS, c2, 0x1234, ip, 2);
        glEndList();
        glCallList(list + 4);
        ct_check("list elements: bad type, negative count");
        glNewList(list + 5, GL_COMPILE);
        glMultiDrawElements(0x55, c2, 0x1234, ip, 2);
        glEndList();
        glCallList(list + 5);
        ct_check("list elements: bad mode and type, negative count");
        glNewList(list + 6, GL_COMPILE);
        glMultiDrawElements(GL_POINTS, c2, GL_UNSIGNED_BYTE, ip, -1);
        glEndList();
        glCallList(list + 6);
        ct_check("list elements: negative primcount");
        glNewList(list + 7, GL_COMPILE_AND_EXECUTE);
        glMultiDrawArrays(0x55, f2, c2, 2);
        ct_check("list arrays compiled and executed");
        glEndList();
    }

    ct_finish(&win, path);
    return 0;
}
