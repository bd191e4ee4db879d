/* vertex_arrays: glVertexPointer/glColorPointer/glNormalPointer with every type and
 * stride, glDrawArrays, glDrawElements (ubyte/ushort/uint), glDrawRangeElements,
 * glArrayElement inside glBegin/glEnd, glInterleavedArrays formats, arrays compiled
 * into a display list (dereferenced at compile time), glPushClientAttrib, queries
 * and errors. */
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    GLfloat tri_f[] = {10, 10, 60, 15, 30, 60};
    GLshort tri_s[] = {70, 10, 120, 15, 90, 60};
    GLint tri_i[] = {130, 10, 180, 15, 150, 60};
    GLdouble tri_d[] = {190, 10, 240, 15, 210, 60};
    GLubyte col_ub[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255};
    GLfloat col_f[] = {1, 1, 0, 0, 1, 1, 1, 0, 1};
    GLshort col_s[] = {32767, 0, 0, 0, 32767, 0, 0, 0, 32767};
    /* strided: x, y, pad, r, g, b */
    GLfloat strided[] = {250, 10, 0, 1, 0.5f, 0, 300, 15, 0, 0, 1, 0.5f, 270, 60, 0, 0.5f, 0, 1};
    GLfloat quad[] = {10, 80, 60, 80, 60, 130, 10, 130, 70, 80, 120, 80, 120, 130, 70, 130};
    GLubyte idx_ub[] = {0, 1, 2, 0, 2, 3};
    GLushort idx_us[] = {4, 5, 6, 4, 6, 7};
    GLuint idx_ui[] = {0, 1, 2};
    /* GL_C3F_V3F interleaved */
    GLfloat c3v3[] = {1, 0, 0, 130, 80, 0, 0, 1, 0, 180, 85, 0, 0, 0, 1, 150, 130, 0};
    /* GL_C4UB_V2F interleaved: 4 bytes colour then 2 floats */
    struct { GLubyte c[4]; GLfloat v[2]; } c4v2[3] = {
        {{255, 255, 0, 255}, {190, 80}}, {{0, 255, 255, 255}, {240, 85}}, {{255, 0, 255, 255}, {210, 130}}};
    GLfloat list_tri[] = {250, 80, 300, 85, 270, 130};
    GLuint list;
    GLint v = 0;
    void *p = NULL;
    int i;

    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, col_ub);
    glVertexPointer(2, GL_FLOAT, 0, tri_f);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glColorPointer(3, GL_FLOAT, 0, col_f);
    glVertexPointer(2, GL_SHORT, 0, tri_s);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glColorPointer(3, GL_SHORT, 0, col_s);
    glVertexPointer(2, GL_INT, 0, tri_i);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glVertexPointer(2, GL_DOUBLE, 0, tri_d);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glVertexPointer(2, GL_FLOAT, 6 * sizeof(GLfloat), strided);
    glColorPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), strided + 3);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    glDisableClientState(GL_COLOR_ARRAY);
    glColor3f(0.8f, 0.4f, 0.2f);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx_ub);
    glColor3f(0.2f, 0.4f, 0.8f);
    glDrawRangeElements(GL_TRIANGLES, 4, 7, 6, GL_UNSIGNED_SHORT, idx_us);

    glInterleavedArrays(GL_C3F_V3F, 0, c3v3);
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, idx_ui);
    glGetIntegerv(GL_COLOR_ARRAY_SIZE, &v);
    printf("after GL_C3F_V3F: colour size %d, colour array %d\n", v, glIsEnabled(GL_COLOR_ARRAY));
    glInterleavedArrays(GL_C4UB_V2F, sizeof(c4v2[0]), c4v2);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++)
        glArrayElement(i);
    glEnd();

    /* A display list records the dereferenced data: changing the array after
     * glEndList must not change what the list draws. */
    glInterleavedArrays(GL_V2F, 0, list_tri);
    glColor3f(1, 1, 1);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEndList();
    list_tri[0] = 0;
    list_tri[1] = 0;
    glCallList(list);

    /* Client attribute stack. */
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_SHORT, 8, tri_s);
    glPopClientAttrib();
    glGetIntegerv(GL_VERTEX_ARRAY_SIZE, &v);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("after pop: vertex array %d size %d pointer restored %d\n",
           glIsEnabled(GL_VERTEX_ARRAY), v, p == (void *)list_tri);
    glPopClientAttrib();
    ct_check("pop of an empty client stack");

    /* Errors. */
    glVertexPointer(5, GL_FLOAT, 0, quad);
    ct_check("glVertexPointer size 5");
    glVertexPointer(2, GL_UNSIGNED_BYTE, 0, quad);
    ct_check("glVertexPointer GL_UNSIGNED_BYTE");
    glColorPointer(4, GL_FLOAT, -4, quad);
    ct_check("glColorPointer negative stride");
    glDrawArrays(GL_TRIANGLES, 0, -1);
    ct_check("glDrawArrays count -1");
    glDrawArrays(0x1234, 0, 3);
    ct_check("glDrawArrays bad mode");
    glDrawElements(GL_TRIANGLES, 3, GL_FLOAT, idx_ui);
    ct_check("glDrawElements GL_FLOAT indices");
    glDrawRangeElements(GL_TRIANGLES, 5, 2, 3, GL_UNSIGNED_INT, idx_ui);
    ct_check("glDrawRangeElements end < start");
    glEnableClientState(GL_LIGHTING);
    ct_check("glEnableClientState(GL_LIGHTING)");
    glInterleavedArrays(0x1234, 0, quad);
    ct_check("glInterleavedArrays bad format");
    glBegin(GL_TRIANGLES);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glEnd();
    ct_check("glDrawArrays inside glBegin");
    ct_check("end");

    ct_finish(&win, out);
    return 0;
}
