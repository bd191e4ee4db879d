/* select_pick: GL_SELECT mode. Objects with nested names (glInitNames,
 * glPushName, glLoadName, glPopName) picked through a gluPickMatrix-style
 * projection around a point; hit records with their depth range (scaled to
 * 2^32-1 as Mesa scales it) and name stacks; clipped and culled primitives
 * make no hit; glRasterPos makes one; overflow (-1); the name-stack queries
 * and errors. Nothing is drawn in selection mode. */
#include "common.h"

static GLuint sel[256];

static void print_hits(const char *what, GLint hits)
{
    GLint i, k, p = 0;
    printf("%s: %d hits\n", what, hits);
    for (i = 0; i < hits; i++) {
        GLuint n = sel[p++];
        GLuint zmin = sel[p++], zmax = sel[p++];
        printf("  names %u, z %u..%u:", n, zmin, zmax);
        for (k = 0; k < (GLint)n; k++)
            printf(" %u", sel[p++]);
        printf("\n");
    }
}

/* gluPickMatrix(x, y, w, h, viewport) without GLU. */
static void pick_matrix(double x, double y, double w, double h, const GLint *vp)
{
    glTranslated((vp[2] - 2 * (x - vp[0])) / w, (vp[3] - 2 * (y - vp[1])) / h, 0);
    glScaled(vp[2] / w, vp[3] / h, 1.0);
}

static void objects(void)
{
    glInitNames();
    glPushName(1);
    glRectf(10, 10, 40, 40); /* object 1, z 0 */
    glPushName(10);
    glBegin(GL_TRIANGLES); /* object 1.10, tilted in z */
    glVertex3f(20, 20, -0.5f);
    glVertex3f(60, 20, 0.5f);
    glVertex3f(20, 60, 0.25f);
    glEnd();
    glPopName();
    glLoadName(2);
    glBegin(GL_LINES); /* object 2 */
    glVertex3f(0, 30, 0.75f);
    glVertex3f(100, 30, -0.75f);
    glEnd();
    glLoadName(3);
    glBegin(GL_POINTS); /* object 3 */
    glVertex3f(30, 30, 0.9f);
    glEnd();
    glLoadName(4);
    glRectf(70, 70, 90, 90); /* object 4: away from the pick point */
    glLoadName(5);
    glBegin(GL_TRIANGLES); /* object 5: back-facing, culled */
    glVertex2f(20, 20);
    glVertex2f(20, 60);
    glVertex2f(60, 20);
    glEnd();
    glLoadName(6);
    glRasterPos3f(30, 30, -1.0f); /* a raster position is a hit */
    glPopName();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(100, 100);
    GLint vp[4], iv[2], hits;
    void *ptr;

    glClearColor(0.2f, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_CULL_FACE);
    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, iv);
    ct_print_ints("max name stack depth", iv, 1);

    glSelectBuffer(256, sel);
    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, iv);
    ct_print_ints("selection buffer size", iv, 1);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &ptr);
    printf("selection pointer is the buffer: %d\n", ptr == (void *)sel);

    /* The whole view. */
    ct_pixel_projection(0, 0, 100, 100);
    glRenderMode(GL_SELECT);
    objects();
    glGetIntegerv(GL_NAME_STACK_DEPTH, iv);
    ct_print_ints("name stack depth", iv, 1);
    hits = glRenderMode(GL_RENDER);
    print_hits("whole view", hits);
    glGetIntegerv(GL_NAME_STACK_DEPTH, iv);
    ct_print_ints("name stack depth after", iv, 1);

    /* Picking a 4x4 region around (15, 15): only object 1 (and the raster
     * position outside the region is not a hit). */
    glGetIntegerv(GL_VIEWPORT, vp);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    pick_matrix(15, 15, 4, 4, vp);
    glOrtho(0, 100, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glRenderMode(GL_SELECT);
    objects();
    print_hits("pick at (15, 15)", glRenderMode(GL_RENDER));

    /* Around (30, 30): objects 1, 1.10, 2, 3 and the raster position. */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    pick_matrix(30, 30, 4, 4, vp);
    glOrtho(0, 100, 0, 100, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glRenderMode(GL_SELECT);
    objects();
    print_hits("pick at (30, 30)", glRenderMode(GL_RENDER));

    /* Overflow. */
    glSelectBuffer(5, sel);
    ct_pixel_projection(0, 0, 100, 100);
    glRenderMode(GL_SELECT);
    objects();
    printf("overflow: %d\n", glRenderMode(GL_RENDER));

    /* Errors. */
    glSelectBuffer(-1, sel);
    ct_check("negative size");
    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    glSelectBuffer(256, sel);
    ct_check("glSelectBuffer in select mode");
    glPopName();
    ct_check("pop empty name stack");
    glLoadName(3);
    ct_check("load with empty stack");
    {
        int i;
        for (i = 0; i < 64; i++)
            glPushName((GLuint)i);
        ct_check("64 pushes");
        glPushName(99);
        ct_check("65th push");
    }
    glBegin(GL_POINTS);
    glPushName(1);
    glEnd();
    ct_check("push inside begin");
    printf("leaving select: %d\n", glRenderMode(GL_RENDER));
    glPushName(1);
    glPopName();
    glPopName();
    ct_check("name stack outside select mode");

    glColor3f(0, 1, 0);
    glRectf(25, 25, 75, 75);
    ct_finish(&win, out);
    return 0;
}
