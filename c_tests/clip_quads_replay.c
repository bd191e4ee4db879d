/* clip_quads_replay: the shapes of clip_quads.h crossing each plane of the
 * view volume, drawn the other ways Mesa splits them: from display lists,
 * vertex arrays (glDrawArrays, glDrawElements), in GL_LINE and GL_POINT
 * polygon modes, under a user clip plane, and textured. */
#include "clip_quads.h"

static float positions[CQ_CASES][4 * CQ_MAX_VERTICES];
static float colors[CQ_CASES][3 * CQ_MAX_VERTICES];

static void draw_arrays(int c, GLenum mode, int indexed)
{
    static const GLubyte indices[CQ_MAX_VERTICES] = {0, 1, 2, 3, 4, 5};
    cq_arrays(c, mode, positions[c], colors[c]);
    glVertexPointer(4, GL_FLOAT, 0, positions[c]);
    glColorPointer(3, GL_FLOAT, 0, colors[c]);
    if (indexed)
        glDrawElements(mode, cq_count(mode), GL_UNSIGNED_BYTE, indices);
    else
        glDrawArrays(mode, 0, cq_count(mode));
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 400);
    static const GLubyte white[4 * 4] = {255, 255, 255, 255, 255, 255, 255, 255,
                                         255, 255, 255, 255, 255, 255, 255, 255};
    static const GLdouble plane[4] = {0.6, -1.0, 0.0, 0.35};
    GLuint lists, texture;
    int c;

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* Row 0: quads and row 1: quad strips, from display lists. */
    lists = glGenLists(2 * CQ_CASES);
    for (c = 0; c < CQ_CASES; c++) {
        glNewList(lists + c, GL_COMPILE);
        cq_draw(c, GL_QUADS);
        glEndList();
        glNewList(lists + CQ_CASES + c, GL_COMPILE);
        cq_draw(c, GL_QUAD_STRIP);
        glEndList();
    }
    for (c = 0; c < CQ_CASES; c++) {
        cq_cell(c, 0);
        glCallList(lists + c);
        cq_cell(c, 1);
        glCallList(lists + CQ_CASES + c);
    }

    /* Rows 2-5: vertex arrays: quads drawn, quads indexed, quad strips
     * drawn, flat polygons indexed. */
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    for (c = 0; c < CQ_CASES; c++) {
        cq_cell(c, 2);
        draw_arrays(c, GL_QUADS, 0);
        cq_cell(c, 3);
        draw_arrays(c, GL_QUADS, 1);
        cq_cell(c, 4);
        draw_arrays(c, GL_QUAD_STRIP, 0);
        glShadeModel(GL_FLAT);
        cq_cell(c, 5);
        draw_arrays(c, GL_POLYGON, 1);
        glShadeModel(GL_SMOOTH);
    }
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);

    /* Row 6: quads outlined; row 7: quad strips as points (back faces) and
     * lines (front faces). */
    for (c = 0; c < CQ_CASES; c++) {
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        cq_cell(c, 6);
        cq_draw(c, GL_QUADS);
        glPolygonMode(GL_FRONT, GL_LINE);
        glPolygonMode(GL_BACK, GL_POINT);
        glPointSize(3.0f);
        cq_cell(c, 7);
        cq_draw(c, GL_QUAD_STRIP);
        glPointSize(1.0f);
    }
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Row 8: quads under a user clip plane as well. */
    for (c = 0; c < CQ_CASES; c++) {
        cq_cell(c, 8);
        glClipPlane(GL_CLIP_PLANE0, plane);
        glEnable(GL_CLIP_PLANE0);
        cq_draw(c, GL_QUADS);
        glDisable(GL_CLIP_PLANE0);
    }

    /* Row 9: quads textured with white (GL_MODULATE keeps the colours). */
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    for (c = 0; c < CQ_CASES; c++) {
        cq_cell(c, 9);
        glTexCoord2f(0.5f, 0.5f);
        cq_draw(c, GL_QUADS);
    }
    glDisable(GL_TEXTURE_2D);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
