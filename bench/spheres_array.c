/* spheres_array: the spheres scene from vertex arrays: each sphere's strips laid out
 * once (a unit sphere: the normal is the position), drawn with glDrawArrays per strip
 * from one array used as both glVertexPointer and glNormalPointer. */
#include "bench.h"

static bench_grid grid;
static GLfloat *strips; /* stacks strips of 2 * (slices + 1) xyz */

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
    bench_perspective(width, height);
    bench_lights();
    glShadeModel(GL_SMOOTH);
    grid = bench_grid_make(8, 6, 32, 32, 0);
    ring = grid.sphere.slices + 1;
    strips = (GLfloat *)bench_alloc(sizeof(GLfloat) * 3 * 2 * (size_t)ring *
                                    (size_t)grid.sphere.stacks);
    for (i = 0; i < grid.sphere.stacks; i++) {
        const GLfloat *top = grid.sphere.normals + 3 * i * ring;
        const GLfloat *bottom = top + 3 * ring;
        for (j = 0; j < ring; j++) {
            memcpy(strips + 3 * (2 * ring * i + 2 * j), top + 3 * j, sizeof(GLfloat) * 3);
            memcpy(strips + 3 * (2 * ring * i + 2 * j + 1), bottom + 3 * j,
                   sizeof(GLfloat) * 3);
        }
    }
    glVertexPointer(3, GL_FLOAT, 0, strips);
    glNormalPointer(GL_FLOAT, 0, strips);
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
