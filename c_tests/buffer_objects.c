/* buffer_objects: GL 1.5 buffer objects (ARB_vertex_buffer_object). Arrays in
 * buffers, separate and interleaved, with strides and offsets; glDrawArrays,
 * glDrawElements with indices in a buffer and in client memory,
 * glDrawRangeElements, glArrayElement; glMapBuffer writes and glBufferSubData
 * updates between draws; reads past a buffer's end; a buffer deleted while its
 * array is set; a display list compiled from buffer arrays, then the buffer
 * changed; glPushClientAttrib of the bindings; queries, glGetBufferSubData
 * bytes, and the errors in order. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define OFFSET(n) ((const GLvoid *)(size_t)(n))

static void print_param(const char *what, GLenum target)
{
    GLint v[4] = {-1, -1, -1, -1};
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &v[0]);
    glGetBufferParameteriv(target, GL_BUFFER_USAGE, &v[1]);
    glGetBufferParameteriv(target, GL_BUFFER_ACCESS, &v[2]);
    glGetBufferParameteriv(target, GL_BUFFER_MAPPED, &v[3]);
    printf("%s: size %d usage 0x%04X access 0x%04X mapped %d\n", what, v[0], v[1], v[2], v[3]);
}

static void print_bindings(const char *what)
{
    static const GLenum names[] = {
        GL_ARRAY_BUFFER_BINDING, GL_ELEMENT_ARRAY_BUFFER_BINDING,
        GL_VERTEX_ARRAY_BUFFER_BINDING, GL_NORMAL_ARRAY_BUFFER_BINDING,
        GL_COLOR_ARRAY_BUFFER_BINDING, GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING,
        GL_INDEX_ARRAY_BUFFER_BINDING, GL_EDGE_FLAG_ARRAY_BUFFER_BINDING};
    GLint v[8];
    GLfloat f;
    GLboolean b;
    int i;
    for (i = 0; i < 8; i++)
        glGetIntegerv(names[i], &v[i]);
    glGetFloatv(GL_ARRAY_BUFFER_BINDING, &f);
    glGetBooleanv(GL_ARRAY_BUFFER_BINDING, &b);
    printf("%s: array %d element %d vertex %d normal %d color %d texcoord %d index %d edge %d (float %g, boolean %d)\n",
           what, v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], f, b);
}

static void print_store(const char *what, GLenum target, int offset, int n)
{
    unsigned char bytes[64];
    memset(bytes, 0xEE, sizeof bytes);
    glGetBufferSubData(target, offset, n, bytes);
    ct_print_bytes(what, bytes, n);
}

/* 16 points in a row at y, from x0, 6 pixels apart (the arrays' positions are
 * in object units of 6 pixels, see main). */
int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 160);
    /* separate arrays: positions (x, y) then colours (ubyte) */
    GLfloat quad[] = {10, 10, 40, 10, 40, 40, 10, 40};
    GLubyte quad_colors[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 0, 255};
    /* interleaved with padding: x, y, pad, r, g, b */
    GLfloat strided[] = {50, 10, 0, 1, 0.5f, 0, 80, 10, 0, 0, 1, 0.5f, 80, 40, 0, 0.5f, 0, 1,
                         50, 40, 0, 1, 1, 1};
    /* GL_C3F_V3F at an offset of 16 bytes */
    GLfloat c3v3[] = {1, 0, 1, 90, 10, 0, 0, 1, 1, 120, 10, 0, 1, 1, 0, 120, 40, 0, 0.5f, 0.5f, 0.5f, 90, 40, 0};
    GLushort idx_us[] = {0, 1, 2, 0, 2, 3};
    GLubyte idx_ub[] = {0, 1, 2, 2, 3, 0};
    GLuint bufs[6], names[3], extra;
    GLint param[1];
    GLuint list;
    unsigned char bytes[64];
    GLfloat *mapped;
    GLboolean ok;
    void *p;
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 160, 160);

    printf("extension listed: %d\n",
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_vertex_buffer_object ") != NULL);
    glGenBuffers(6, bufs);
    printf("names: %u %u %u %u %u %u\n", bufs[0], bufs[1], bufs[2], bufs[3], bufs[4], bufs[5]);
    printf("glIsBuffer before bind: %d\n", glIsBuffer(bufs[0]));
    print_bindings("initial");

    /* 1. separate arrays in two buffers, glDrawArrays */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    printf("glIsBuffer after bind: %d\n", glIsBuffer(bufs[0]));
    print_param("new buffer", GL_ARRAY_BUFFER);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad, quad, GL_STATIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad_colors, quad_colors, GL_STREAM_DRAW);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    print_bindings("separate");
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    ct_check("separate arrays");

    /* 2. interleaved by hand in one buffer, stride 24, colour at offset 12 */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[2]);
    glBufferData(GL_ARRAY_BUFFER, sizeof strided, strided, GL_DYNAMIC_DRAW);
    glVertexPointer(2, GL_FLOAT, 6 * sizeof(GLfloat), OFFSET(0));
    glColorPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), OFFSET(3 * sizeof(GLfloat)));
    glDrawElements(GL_TRIANGLES, 6, GL_UNSIGNED_BYTE, idx_ub);
    ct_check("strided, client indices");

    /* 3. glInterleavedArrays at an offset, indices in an element buffer */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[3]);
    glBufferData(GL_ARRAY_BUFFER, 16 + sizeof c3v3, NULL, GL_STATIC_COPY);
    glBufferSubData(GL_ARRAY_BUFFER, 16, sizeof c3v3, c3v3);
    glInterleavedArrays(GL_C3F_V3F, 0, OFFSET(16));
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    printf("interleaved vertex pointer: %lu\n", (unsigned long)(size_t)p);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[4]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, sizeof idx_us, idx_us, GL_STATIC_DRAW);
    print_bindings("interleaved");
    glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_SHORT, OFFSET(0));
    glDrawRangeElements(GL_TRIANGLES, 0, 3, 3, GL_UNSIGNED_SHORT, OFFSET(3 * sizeof(GLushort)));
    ct_check("element buffer");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);

    /* 4. glMapBuffer writes, then glBufferSubData between draws */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    mapped = (GLfloat *)glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    print_param("mapped", GL_ARRAY_BUFFER);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    printf("map pointer matches: %d, first value %g\n", p == (void *)mapped, mapped ? mapped[0] : -1.0);
    if (mapped)
        for (i = 0; i < 8; i++)
            mapped[i] += (i % 2) ? 40 : 0; /* one row up */
    ok = glUnmapBuffer(GL_ARRAY_BUFFER);
    printf("glUnmapBuffer: %d\n", ok);
    print_param("unmapped", GL_ARRAY_BUFFER);
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    printf("map pointer after unmap is NULL: %d\n", p == NULL);
    glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, bufs[1]);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(0));
    glDisableClientState(GL_NORMAL_ARRAY);
    glDrawArrays(GL_QUADS, 0, 4);
    {
        GLubyte white[] = {255, 255, 255, 255, 255, 255, 255, 255};
        glBufferSubData(GL_ARRAY_BUFFER, 4, sizeof white, white);
    }
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    {
        GLfloat right[] = {50, 50, 80, 50, 80, 80, 50, 80};
        glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof right, right);
    }
    glDrawArrays(GL_QUADS, 0, 4);
    ct_check("map and sub data");
    print_store("position store", GL_ARRAY_BUFFER, 0, 32);
    print_store("colour store", GL_ELEMENT_ARRAY_BUFFER, 0, 0);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[1]);
    print_store("colour store", GL_ARRAY_BUFFER, 0, 16);
    print_store("colour store from 10", GL_ARRAY_BUFFER, 10, 6);

    /* 5. reads past the end: elements past it read as zero; indices past the end
     * of an element buffer read as 0 */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
    glPointSize(5);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[1]);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(8));
    glPushMatrix();
    glTranslatef(90, 50, 0);
    glDrawArrays(GL_POINTS, 0, 4); /* colours 2, 3 past the end: black */
    glTranslatef(0, 20, 0);
    glDrawArrays(GL_POINTS, 2, 4); /* vertices 4, 5 past the end: at the origin */
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[4]);
    glTranslatef(20, 0, 0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(0));
    glDrawElements(GL_POINTS, 5, GL_UNSIGNED_SHORT, OFFSET(6)); /* 0 2 3, then 0 0 */
    glDrawElements(GL_POINTS, 2, GL_UNSIGNED_SHORT, OFFSET(14)); /* past the end: none */
    glDrawElements(GL_POINTS, 2, GL_UNSIGNED_SHORT, OFFSET(3)); /* misaligned: none */
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glPopMatrix();
    ct_check("past the end");

    /* 6. a display list compiled from buffer arrays copies the data; buffer
     * commands in a list run at once */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[2]);
    glVertexPointer(2, GL_FLOAT, 6 * sizeof(GLfloat), OFFSET(0));
    glColorPointer(3, GL_FLOAT, 6 * sizeof(GLfloat), OFFSET(3 * sizeof(GLfloat)));
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glTranslatef(0, 90, 0);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glBufferSubData(GL_ARRAY_BUFFER, 0, 8, quad);
    glTranslatef(0, -90, 0);
    glEndList();
    ct_check("list compiled");
    print_bindings("after glEndList");
    glBindBuffer(GL_ARRAY_BUFFER, bufs[2]);
    for (i = 0; i < 4; i++)
        strided[6 * i + 1] += 1000; /* off-screen if the list read the buffer */
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof strided, strided);
    print_store("list's buffer", GL_ARRAY_BUFFER, 0, 8);
    glCallList(list);
    ct_check("list called");

    /* 7. glPushClientAttrib saves the bindings */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[1]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[4]);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(4));
    print_bindings("changed");
    glPopClientAttrib();
    print_bindings("popped");
    glPushClientAttrib(GL_CLIENT_PIXEL_STORE_BIT);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glPopClientAttrib();
    print_bindings("pixel store popped");

    /* 8. deleting buffers unbinds them everywhere; a pushed array keeps its data */
    glBindBuffer(GL_ARRAY_BUFFER, bufs[5]);
    glBufferData(GL_ARRAY_BUFFER, sizeof quad_colors, quad_colors, GL_DYNAMIC_COPY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof quad, quad);
    glVertexPointer(2, GL_FLOAT, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, bufs[5]);
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDeleteBuffers(1, &bufs[5]);
    print_bindings("deleted while pushed");
    printf("glIsBuffer of the deleted: %d\n", glIsBuffer(bufs[5]));
    glPopClientAttrib();
    print_bindings("popped after delete");
    printf("glIsBuffer after pop: %d\n", glIsBuffer(bufs[5]));
    glPushMatrix();
    glTranslatef(110, 100, 0);
    glDrawArrays(GL_QUADS, 0, 4);
    glPopMatrix();
    ct_check("draw after pop");
    glDeleteBuffers(2, bufs);
    glGetPointerv(GL_VERTEX_ARRAY_POINTER, &p);
    print_bindings("deleted 1 and 2");
    printf("vertex pointer kept: %lu, glIsBuffer %d %d\n", (unsigned long)(size_t)p,
           glIsBuffer(bufs[0]), glIsBuffer(bufs[1]));
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
    glGenBuffers(3, names);
    printf("names after deletion: %u %u %u\n", names[0], names[1], names[2]);
    glBindBuffer(GL_ARRAY_BUFFER, 77);
    glGenBuffers(1, &extra);
    printf("name after binding 77: %u, glIsBuffer(77) %d\n", extra, glIsBuffer(77));

    /* 9. errors, in order */
    glBindBuffer(0x1234, 1);
    ct_check("glBindBuffer bad target");
    glGenBuffers(-1, names);
    ct_check("glGenBuffers -1");
    glDeleteBuffers(-1, names);
    ct_check("glDeleteBuffers -1");
    glBufferData(0x1234, -1, NULL, 0x1234);
    ct_check("glBufferData bad target");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, -1, NULL, 0x1234);
    ct_check("glBufferData nothing bound");
    glBufferData(GL_ARRAY_BUFFER, -1, NULL, 0x1234);
    ct_check("glBufferData size -1");
    glBufferData(GL_ARRAY_BUFFER, 8, NULL, 0x1234);
    ct_check("glBufferData bad usage");
    {
        static const GLenum usages[] = {GL_STREAM_DRAW, GL_STREAM_READ, GL_STREAM_COPY,
                                        GL_STATIC_DRAW, GL_STATIC_READ, GL_STATIC_COPY,
                                        GL_DYNAMIC_DRAW, GL_DYNAMIC_READ, GL_DYNAMIC_COPY};
        for (i = 0; i < 9; i++) {
            GLint usage = 0;
            glBufferData(GL_ARRAY_BUFFER, 4 * i, NULL, usages[i]);
            glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_USAGE, &usage);
            printf("usage %d: 0x%04X", i, usage);
            ct_check("");
        }
    }
    glBufferData(GL_ARRAY_BUFFER, 16, quad, GL_STATIC_DRAW);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1 << 62, NULL, GL_STATIC_DRAW);
    ct_check("glBufferData huge");
    glBufferData(GL_ARRAY_BUFFER, 16, quad, GL_STATIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 4, 16, quad);
    ct_check("glBufferSubData past the end");
    glBufferSubData(GL_ARRAY_BUFFER, -1, -1, quad);
    ct_check("glBufferSubData size -1 offset -1");
    glBufferSubData(GL_ARRAY_BUFFER, -1, 2, quad);
    ct_check("glBufferSubData offset -1");
    glBufferSubData(GL_ARRAY_BUFFER, 16, 0, quad);
    ct_check("glBufferSubData 0 bytes at the end");
    glBufferSubData(GL_ARRAY_BUFFER, 17, 0, quad);
    ct_check("glBufferSubData 0 bytes past the end");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 8, NULL);
    ct_check("glBufferSubData NULL");
    glBufferSubData(0x1234, 0, 8, quad);
    ct_check("glBufferSubData bad target");
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 8, quad);
    ct_check("glBufferSubData nothing bound");
    glGetBufferSubData(GL_ARRAY_BUFFER, 8, 9, bytes);
    ct_check("glGetBufferSubData past the end");
    glGetBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 4, bytes);
    ct_check("glGetBufferSubData nothing bound");
    print_store("after the errors", GL_ARRAY_BUFFER, 0, 16);
    p = glMapBuffer(GL_ARRAY_BUFFER, 0x1234);
    printf("map bad access: %d", p == NULL);
    ct_check("");
    p = glMapBuffer(0x1234, 0x1234);
    printf("map bad target and access: %d", p == NULL);
    ct_check("");
    p = glMapBuffer(0x1234, GL_READ_ONLY);
    printf("map bad target: %d", p == NULL);
    ct_check("");
    p = glMapBuffer(GL_ELEMENT_ARRAY_BUFFER, GL_READ_ONLY);
    printf("map nothing bound: %d", p == NULL);
    ct_check("");
    ok = glUnmapBuffer(GL_ARRAY_BUFFER);
    printf("unmap not mapped: %d", ok);
    ct_check("");
    ok = glUnmapBuffer(0x1234);
    printf("unmap bad target: %d", ok);
    ct_check("");
    glGetBufferParameteriv(GL_ARRAY_BUFFER, 0x1234, param);
    ct_check("glGetBufferParameteriv bad pname");
    glGetBufferParameteriv(0x1234, GL_BUFFER_SIZE, param);
    ct_check("glGetBufferParameteriv bad target");
    glGetBufferParameteriv(GL_ELEMENT_ARRAY_BUFFER, 0x1234, param);
    ct_check("glGetBufferParameteriv nothing bound, bad pname");
    glGetBufferPointerv(GL_ARRAY_BUFFER, 0x1234, &p);
    ct_check("glGetBufferPointerv bad pname");
    glGetBufferPointerv(GL_ELEMENT_ARRAY_BUFFER, 0x1234, &p);
    ct_check("glGetBufferPointerv nothing bound, bad pname");
    glGetBufferPointerv(GL_ELEMENT_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &p);
    ct_check("glGetBufferPointerv nothing bound");
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    print_param("write-only", GL_ARRAY_BUFFER);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    printf("map twice: %d", p == NULL);
    ct_check("");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, quad);
    ct_check("glBufferSubData while mapped");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 40, quad);
    ct_check("glBufferSubData while mapped, past the end");
    glGetBufferSubData(GL_ARRAY_BUFFER, 0, 4, bytes);
    ct_check("glGetBufferSubData while mapped");
    glBufferData(GL_ARRAY_BUFFER, 8, quad, GL_STREAM_READ);
    ct_check("glBufferData while mapped");
    print_param("replaced while mapped", GL_ARRAY_BUFFER);
    glBufferData(GL_ARRAY_BUFFER, 0, NULL, GL_STREAM_READ);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    printf("map empty: %d", p == NULL);
    ct_check("");
    glBegin(GL_POINTS);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glGenBuffers(1, names);
    ok = glIsBuffer(77);
    glEnd();
    printf("glIsBuffer inside glBegin: %d", ok);
    ct_check("");
    ct_check("end");

    ct_finish(&win, out);
    return 0;
}
