/* The quad-strip sphere scenes (#19's shape of a program's frame): 8 x 6 lit spheres of
 * 50 stacks, each stack one glBegin(GL_QUAD_STRIP) of 100 vertices (2400 strips, 235200
 * triangles a frame), GL_NORMALIZE, a directional light and a spotlight; the frames are
 * drawn back to back (no glFinish between them) or read back each. */
#ifndef BENCH_QUAD_STRIPS_H
#define BENCH_QUAD_STRIPS_H
#include "bench.h"

static bench_grid quad_grid;
static int quad_vertex_colors;

static void quad_sphere(const bench_grid *g, int k)
{
    (void)k;
    bench_sphere_draw_as(&g->sphere, GL_QUAD_STRIP, NULL, quad_vertex_colors);
}

static void quad_draw(void)
{
    bench_grid_draw_each(&quad_grid, quad_sphere);
}

/* Sets the scene up: with vertex_colors, a glColor per vertex, GL_FLAT and
 * GL_COLOR_MATERIAL (ambient and diffuse follow the colour). */
static void quad_setup(int width, int height, int vertex_colors)
{
    bench_perspective(width, height);
    bench_lights();
    quad_vertex_colors = vertex_colors;
    glShadeModel(vertex_colors ? GL_FLAT : GL_SMOOTH);
    if (vertex_colors) {
        glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
        glEnable(GL_COLOR_MATERIAL);
    }
    quad_grid = bench_grid_make(8, 6, 49, 50, vertex_colors);
}

#endif
