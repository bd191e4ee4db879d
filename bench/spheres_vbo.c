/* spheres_vbo: spheres_array with its strips in a buffer object (GL 1.5): one
 * GL_ARRAY_BUFFER uploaded once (GL_STATIC_DRAW), glVertexPointer and
 * glNormalPointer at offset 0 of it, glDrawArrays per strip. */
#define GL_GLEXT_PROTOTYPES 1
#include "bench.h"

static bench_grid grid;

static void draw_arrays(const bench_grid *g, int k)
{
    int i, ring = g->sphere.slices + 1;
    (void)k;
    for (i = 0; i < g->sphere.stacks; i++)
        glDrawArrays(GL_TRIANGLE_STRIP, 2 * ring * i, 2 * ring);
}

static void setup(int width, int height)
{
    int i, j, ring;
    size_t bytes;
    GLfloat *strips;
    GLuint buffer;
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
    ring = grid.sphere.slices + 1;
    bytes = sizeof(GLfloat) * 3 * 2 * (size_t)ring * (size_t)grid.sphere.stacks;
    strips = (GLfloat *)bench_alloc(bytes);
    for (i = 0; i < grid.sphere.stacks; i++) {
        const GLfloat *top = grid.sphere.normals + 3 * i * ring;
        const GLfloat *bottom = top + 3 * ring;
        for (j = 0; j < ring; j++) {
            memcpy(strips + 3 * (2 * ring * i + 2 * j), top + 3 * j, sizeof(GLfloat) * 3);
            memcpy(strips + 3 * (2 * ring * i + 2 * j + 1), bottom + 3 * j,
                   sizeof(GLfloat) * 3);
        }
    }
    glGenBuffers(1, &buffer);
    glBindBuffer(GL_ARRAY_BUFFER, buffer);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)bytes, strips, GL_STATIC_DRAW);
    free(strips);
    glVertexPointer(3, GL_FLOAT, 0, (const GLvoid *)0);
    glNormalPointer(GL_FLOAT, 0, (const GLvoid *)0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
}

static void draw(void)
{
    bench_grid_draw_each(&grid, draw_arrays);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
