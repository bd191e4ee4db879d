/* spheres_vbo: spheres_array with its strips in a buffer object (GL 1.5): one
 * GL_ARRAY_BUFFER uploaded once (GL_STATIC_DRAW), glVertexPointer and
 * glNormalPointer at offset 0 of it, glDrawArrays per strip. */
#define GL_GLEXT_PROTOTYPES 1
#include "bench.h"

static bench_grid grid;

static void setup(int width, int height)
{
    size_t bytes;
    GLfloat *strips;
    GLuint buffer;
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
    strips = bench_sphere_strips(&grid.sphere, &bytes);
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
    bench_grid_draw_each(&grid, bench_grid_sphere_arrays);
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
