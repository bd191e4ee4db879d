/* buffer_map_range: ARB_map_buffer_range. Vertex and index buffers written through
 * glMapBufferRange (parts of a store, invalidating the range or the buffer,
 * unsynchronized, explicit flushes with glFlushMappedBufferRange) and drawn; a read
 * mapping of what was written; the mapping's state (GL_BUFFER_ACCESS,
 * GL_BUFFER_ACCESS_FLAGS, GL_BUFFER_MAP_OFFSET, GL_BUFFER_MAP_LENGTH, the pointer) after
 * glMapBufferRange and glMapBuffer; and the errors in Mesa's order. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define OFFSET(n) ((const GLvoid *)(size_t)(n))

typedef struct {
    GLfloat pos[2];
    GLubyte color[4];
} vertex;

static void print_mapping(const char *what, GLenum target)
{
    GLint v[6] = {-1, -1, -1, -1, -1, -1};
    glGetBufferParameteriv(target, GL_BUFFER_SIZE, &v[0]);
    glGetBufferParameteriv(target, GL_BUFFER_ACCESS, &v[1]);
    glGetBufferParameteriv(target, GL_BUFFER_MAPPED, &v[2]);
    glGetBufferParameteriv(target, GL_BUFFER_ACCESS_FLAGS, &v[3]);
    glGetBufferParameteriv(target, GL_BUFFER_MAP_OFFSET, &v[4]);
    glGetBufferParameteriv(target, GL_BUFFER_MAP_LENGTH, &v[5]);
    printf("%s: size %d access 0x%04X mapped %d flags 0x%X offset %d length %d\n", what, v[0],
           v[1], v[2], v[3], v[4], v[5]);
    ct_check("queries");
}

/* A quad of `vertex` at (x, y), `size` wide, corners coloured by `seed`. */
static void fill_quad(vertex *v, float x, float y, float size, int seed)
{
    int i;
    for (i = 0; i < 4; i++) {
        v[i].pos[0] = x + ((i == 1 || i == 2) ? size : 0);
        v[i].pos[1] = y + (i >= 2 ? size : 0);
        v[i].color[0] = (GLubyte)(60 * (i + seed) % 256);
        v[i].color[1] = (GLubyte)(255 - 50 * i);
        v[i].color[2] = (GLubyte)(90 * seed % 256);
        v[i].color[3] = 255;
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(128, 128);
    GLuint bufs[2];
    vertex *v;
    GLushort *idx;
    vertex back[4];
    static const GLushort quad_indices[6] = {0, 1, 2, 0, 2, 3};
    void *p, *pointer;
    int i;

    glClearColor(0.1f, 0.1f, 0.1f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 128, 128);
    printf("extension listed: %d\n",
           strstr((const char *)glGetString(GL_EXTENSIONS), "GL_ARB_map_buffer_range ") != NULL);

    glGenBuffers(2, bufs);
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glBufferData(GL_ARRAY_BUFFER, 4 * 4 * sizeof(vertex), NULL, GL_DYNAMIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, bufs[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, 6 * sizeof(GLushort), NULL, GL_DYNAMIC_DRAW);
    print_mapping("unmapped", GL_ARRAY_BUFFER);

    /* 1. the whole vertex buffer, written and invalidated */
    v = glMapBufferRange(GL_ARRAY_BUFFER, 0, 4 * sizeof(vertex),
                         GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    ct_check("map quad 0");
    print_mapping("quad 0", GL_ARRAY_BUFFER);
    fill_quad(v, 8, 8, 48, 1);
    printf("unmap: %d\n", glUnmapBuffer(GL_ARRAY_BUFFER));
    print_mapping("unmapped again", GL_ARRAY_BUFFER);

    /* 2. the second quad's range, unsynchronized; the pointer is the range's */
    v = glMapBufferRange(GL_ARRAY_BUFFER, 4 * sizeof(vertex), 4 * sizeof(vertex),
                         GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_RANGE_BIT |
                             GL_MAP_UNSYNCHRONIZED_BIT);
    ct_check("map quad 1");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &pointer);
    printf("pointer is the range's: %d\n", pointer == (void *)v);
    print_mapping("quad 1", GL_ARRAY_BUFFER);
    fill_quad(v, 72, 8, 48, 2);
    glUnmapBuffer(GL_ARRAY_BUFFER);

    /* 3. two quads at once with explicit flushes of each */
    v = glMapBufferRange(GL_ARRAY_BUFFER, 8 * sizeof(vertex), 8 * sizeof(vertex),
                         GL_MAP_WRITE_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
    ct_check("map quads 2 and 3");
    print_mapping("quads 2 and 3", GL_ARRAY_BUFFER);
    fill_quad(v, 8, 72, 48, 3);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4 * sizeof(vertex));
    ct_check("flush quad 2");
    fill_quad(v + 4, 72, 72, 48, 4);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 4 * sizeof(vertex), 4 * sizeof(vertex));
    ct_check("flush quad 3");
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 4 * sizeof(vertex), 4 * sizeof(vertex) + 1);
    ct_check("flush past the mapping");
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, -1, 4);
    ct_check("flush at a negative offset");
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, -4);
    ct_check("flush a negative length");
    glFlushMappedBufferRange(GL_TEXTURE_2D, 0, 4);
    ct_check("flush another target");
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glFlushMappedBufferRange(GL_ARRAY_BUFFER, 0, 4);
    ct_check("flush unmapped");

    /* indices through a write mapping of all of them */
    idx = glMapBufferRange(GL_ELEMENT_ARRAY_BUFFER, 0, 6 * sizeof(GLushort), GL_MAP_WRITE_BIT);
    for (i = 0; i < 6; i++)
        idx[i] = quad_indices[i];
    glUnmapBuffer(GL_ELEMENT_ARRAY_BUFFER);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (i = 0; i < 4; i++) {
        size_t quad = (size_t)i * 4 * sizeof(vertex);
        glVertexPointer(2, GL_FLOAT, sizeof(vertex), OFFSET(quad));
        glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(vertex), OFFSET(quad + 2 * sizeof(GLfloat)));
        glDrawRangeElements(GL_TRIANGLES, 0, 3, 6, GL_UNSIGNED_SHORT, OFFSET(0));
    }
    ct_check("draws");

    /* a read mapping of quad 3's range, and glMapBuffer's state */
    v = glMapBufferRange(GL_ARRAY_BUFFER, 12 * sizeof(vertex), 4 * sizeof(vertex), GL_MAP_READ_BIT);
    memcpy(back, v, sizeof back);
    printf("read back: %g %g %d %d\n", back[2].pos[0], back[2].pos[1], back[2].color[0],
           back[3].color[1]);
    print_mapping("read", GL_ARRAY_BUFFER);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_WRITE);
    print_mapping("glMapBuffer read-write", GL_ARRAY_BUFFER);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    p = glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    print_mapping("glMapBuffer write-only", GL_ARRAY_BUFFER);
    p = glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT);
    printf("map while mapped: %d", p == NULL);
    ct_check("");
    glUnmapBuffer(GL_ARRAY_BUFFER);

    /* errors, one at a time, in Mesa's order of checks */
    p = glMapBufferRange(GL_TEXTURE_2D, 0, 4, GL_MAP_READ_BIT);
    printf("another target: %d", p == NULL);
    ct_check("");
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT);
    ct_check("no buffer bound");
    glBindBuffer(GL_ARRAY_BUFFER, bufs[0]);
    glMapBufferRange(GL_ARRAY_BUFFER, -4, 4, 0x100);
    ct_check("negative offset and unknown bits");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, -4, 0x100);
    ct_check("negative length and unknown bits");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 0, GL_MAP_READ_BIT);
    ct_check("length 0");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 100000, 0x100);
    ct_check("past the end and unknown bits");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 100000, GL_MAP_INVALIDATE_RANGE_BIT);
    ct_check("past the end, neither read nor write");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_RANGE_BIT);
    ct_check("read and invalidate the range");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
    ct_check("read and invalidate the buffer");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_UNSYNCHRONIZED_BIT);
    ct_check("read unsynchronized");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT | GL_MAP_FLUSH_EXPLICIT_BIT);
    ct_check("read with explicit flushes");
    glMapBufferRange(GL_ARRAY_BUFFER, 0, 100000, GL_MAP_WRITE_BIT);
    ct_check("past the end");
    glMapBufferRange(GL_ARRAY_BUFFER, 8, 4 * 4 * sizeof(vertex) - 7, GL_MAP_WRITE_BIT);
    ct_check("one byte past the end");
    glMapBufferRange(GL_ARRAY_BUFFER, 8, 4 * 4 * sizeof(vertex) - 8, GL_MAP_WRITE_BIT);
    ct_check("up to the end");
    print_mapping("up to the end", GL_ARRAY_BUFFER);
    glBufferData(GL_ARRAY_BUFFER, 16, NULL, GL_STREAM_DRAW);
    print_mapping("replaced while mapped", GL_ARRAY_BUFFER);
    glBegin(GL_POINTS);
    p = glMapBufferRange(GL_ARRAY_BUFFER, 0, 4, GL_MAP_READ_BIT);
    glEnd();
    printf("inside glBegin: %d", p == NULL);
    ct_check("");
    ct_check("end");

    ct_finish(&win, out);
    return 0;
}
