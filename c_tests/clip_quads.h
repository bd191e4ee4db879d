/* clip_quads.h - the geometry shared by clip_quads.c and clip_quads_replay.c:
 * quads, quad strips and polygons with a distinct colour at every vertex, each
 * crossing one or more planes of the view volume, one to a 40x40 viewport.
 * The projection is the identity, so object coordinates are clip coordinates. */
#ifndef CT_CLIP_QUADS_H
#define CT_CLIP_QUADS_H

#include "common.h"

#define CQ_CASES 8
#define CQ_MAX_VERTICES 6

/* Vertex k of the shape for clip case `c` (0 left, 1 right, 2 bottom, 3 top,
 * 4 near, 5 far, 6 left and top, 7 every plane with w != 1), as x y z w. */
static inline void cq_vertex(int c, int k, float *out)
{
    /* A skewed hexagon around the centre, not a parallelogram, so each way of
     * cutting it into triangles interpolates the colours differently. */
    static const float ring[CQ_MAX_VERTICES][2] = {
        {-0.8f, -0.7f}, {0.1f, -0.85f}, {0.75f, -0.5f},
        {0.85f, 0.6f},  {-0.1f, 0.8f},  {-0.7f, 0.45f},
    };
    float x = ring[k][0], y = ring[k][1], z = 0.3f * ring[k][0] - 0.2f * ring[k][1];
    float w = 1.0f;
    switch (c) {
    case 0: x = x * 1.3f - 0.5f; break;
    case 1: x = x * 1.2f + 0.6f; break;
    case 2: y = y * 1.3f - 0.55f; break;
    case 3: y = y * 1.25f + 0.5f; break;
    case 4: z = 1.6f * ring[k][0] - 0.5f; break;
    case 5: z = 1.5f * ring[k][1] + 0.6f; break;
    case 6: x = x * 1.4f - 0.5f; y = y * 1.3f + 0.5f; break;
    default:
        w = 1.0f + 0.15f * (float)k;
        x *= 1.9f * w;
        y *= 1.8f * w;
        z = (2.2f * ring[k][1] - 0.4f) * w;
        break;
    }
    out[0] = x;
    out[1] = y;
    out[2] = z;
    out[3] = w;
}

static inline void cq_color(int k, float *out)
{
    static const float palette[CQ_MAX_VERTICES][3] = {
        {1.0f, 0.1f, 0.1f}, {0.1f, 1.0f, 0.2f}, {0.15f, 0.2f, 1.0f},
        {1.0f, 1.0f, 0.1f}, {0.1f, 0.9f, 1.0f}, {1.0f, 0.2f, 0.9f},
    };
    out[0] = palette[k][0];
    out[1] = palette[k][1];
    out[2] = palette[k][2];
}

/* The order of the ring's vertices for each primitive: quads take 0 1 2 3 (the
 * last two ignored), a quad strip walks the ring as 0 1 5 2 4 3 (two quads),
 * a polygon takes all six. */
static inline int cq_count(GLenum mode)
{
    return mode == GL_QUADS ? 4 : 6;
}

static inline int cq_index(GLenum mode, int i)
{
    static const int strip[CQ_MAX_VERTICES] = {0, 1, 5, 2, 4, 3};
    return mode == GL_QUAD_STRIP ? strip[i] : i;
}

/* Fills `positions` (x y z w) and `colors` (r g b) for one shape. */
static inline void cq_arrays(int c, GLenum mode, float *positions, float *colors)
{
    int i;
    for (i = 0; i < cq_count(mode); i++) {
        cq_vertex(c, cq_index(mode, i), positions + 4 * i);
        cq_color(cq_index(mode, i), colors + 3 * i);
    }
}

/* Draws one shape with glBegin/glEnd. */
static inline void cq_draw(int c, GLenum mode)
{
    float p[4 * CQ_MAX_VERTICES], col[3 * CQ_MAX_VERTICES];
    int i;
    cq_arrays(c, mode, p, col);
    glBegin(mode);
    for (i = 0; i < cq_count(mode); i++) {
        glColor3fv(col + 3 * i);
        glVertex4fv(p + 4 * i);
    }
    glEnd();
}

/* Identity matrices, the cell's 40x40 viewport at column `col`, row `row`. */
static inline void cq_cell(int col, int row)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glViewport(col * 40, row * 40, 40, 40);
}

#endif
