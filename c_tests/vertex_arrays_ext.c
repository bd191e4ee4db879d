/* vertex_arrays_ext: GL_EXT_vertex_array, the GL 1.0 extension GL 1.1's arrays
 * came from: its pointer commands (with their element count), glDrawArraysEXT,
 * glArrayElementEXT and glGetPointervEXT by their names, the EXT queries, the
 * arrays drawn and fed back (GL_4D_COLOR_TEXTURE, as piglit's
 * gl-1.0-rendermode-feedback), and errors. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"
#include <string.h>

typedef void (*draw_arrays_fn)(GLenum, GLint, GLsizei);
typedef void (*array_element_fn)(GLint);
typedef void (*get_pointerv_fn)(GLenum, GLvoid **);

static void print_state(const char *label)
{
    static const GLenum pnames[] = {
        GL_VERTEX_ARRAY_SIZE_EXT, GL_VERTEX_ARRAY_TYPE_EXT, GL_VERTEX_ARRAY_STRIDE_EXT,
        GL_COLOR_ARRAY_SIZE_EXT, GL_COLOR_ARRAY_TYPE_EXT, GL_COLOR_ARRAY_STRIDE_EXT,
        GL_NORMAL_ARRAY_TYPE_EXT, GL_NORMAL_ARRAY_STRIDE_EXT,
        GL_TEXTURE_COORD_ARRAY_SIZE_EXT, GL_TEXTURE_COORD_ARRAY_TYPE_EXT,
        GL_TEXTURE_COORD_ARRAY_STRIDE_EXT, GL_INDEX_ARRAY_TYPE_EXT,
        GL_INDEX_ARRAY_STRIDE_EXT, GL_EDGE_FLAG_ARRAY_STRIDE_EXT,
        GL_VERTEX_ARRAY_EXT, GL_COLOR_ARRAY_EXT, GL_TEXTURE_COORD_ARRAY_EXT,
    };
    GLint v[sizeof pnames / sizeof pnames[0]];
    unsigned i;
    for (i = 0; i < sizeof pnames / sizeof pnames[0]; i++)
        glGetIntegerv(pnames[i], &v[i]);
    ct_print_ints(label, v, (int)(sizeof pnames / sizeof pnames[0]));
    ct_errors("  errors");
}

/* Feeds back one triangle of glBegin/glEnd, each vertex with its own texture
 * coordinates, into `feedback` (set up by the caller), and prints it. */
static void feed_back_triangle(const char *label, const GLfloat *verts,
                               const GLfloat *coords, GLfloat *feedback)
{
    GLint i, n;
    char line[64];
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++) {
        glTexCoord4fv(coords + 4 * i);
        glVertex4fv(verts + 4 * i);
    }
    glEnd();
    n = glRenderMode(GL_RENDER);
    printf("feedback %s values: %d\n", label, n);
    snprintf(line, sizeof line, "feedback %s", label);
    ct_print_floats(line, feedback, n > 0 && n <= 64 ? n : 0);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(160, 120);
    static const GLfloat verts[] = {1, 2, 0.4f, 1, 3, 4, 0.6f, 1, 5, 6, 0.8f, 1};
    static const GLfloat colors[] = {0.01f, 0.02f, 0.03f, 0.04f, 0.05f, 0.06f,
                                     0.07f, 0.08f, 0.09f, 0.10f, 0.11f, 0.12f};
    static const GLfloat coords[] = {101, 102, 103, 104, 105, 106,
                                     107, 108, 109, 110, 111, 112};
    static const GLshort tri[] = {10, 10, 70, 15, 40, 60, 90, 60, 150, 65, 120, 110};
    static const GLubyte tri_colors[] = {255, 0, 0, 0, 255, 0, 0, 0, 255,
                                         255, 255, 0, 0, 255, 255, 255, 0, 255};
    static const GLfloat normals[] = {0, 0, 1, 0, 1, 0};
    static const GLboolean flags[] = {GL_TRUE, GL_FALSE, GL_TRUE};
    static const GLubyte indices[] = {1, 2, 3};
    GLfloat feedback[64];
    GLint n, i;
    GLvoid *p = NULL;
    draw_arrays_fn draw_arrays = (draw_arrays_fn)OSMesaGetProcAddress("glDrawArraysEXT");
    array_element_fn array_element =
        (array_element_fn)OSMesaGetProcAddress("glArrayElementEXT");
    get_pointerv_fn get_pointerv = (get_pointerv_fn)OSMesaGetProcAddress("glGetPointervEXT");
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);

    printf("advertised: %d\n", strstr(ext, "GL_EXT_vertex_array ") != NULL);
    printf("entry points: %d %d %d\n", draw_arrays != NULL, array_element != NULL,
           get_pointerv != NULL);
    print_state("initial");

    /* The pointer commands with their counts, and the queries they answer. */
    glVertexPointerEXT(4, GL_FLOAT, 0, 3, verts);
    glColorPointerEXT(4, GL_FLOAT, 16, 3, colors);
    glTexCoordPointerEXT(4, GL_FLOAT, 0, 3, coords);
    glNormalPointerEXT(GL_FLOAT, 12, 2, normals);
    glIndexPointerEXT(GL_UNSIGNED_BYTE, 1, 3, indices);
    glEdgeFlagPointerEXT(1, 3, flags);
    print_state("after pointers");
    get_pointerv(GL_VERTEX_ARRAY_POINTER_EXT, &p);
    printf("vertex pointer is the array: %d\n", p == (const GLvoid *)verts);
    get_pointerv(GL_EDGE_FLAG_ARRAY_POINTER_EXT, &p);
    printf("edge flag pointer is the array: %d\n", p == (const GLvoid *)flags);
    ct_errors("pointers");

    /* Feedback of the three vertices (a fourth is not a triangle). */
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 160, 0, 120, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glEnableClientState(GL_VERTEX_ARRAY_EXT);
    glEnableClientState(GL_COLOR_ARRAY_EXT);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY_EXT);
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, feedback);
    glRenderMode(GL_FEEDBACK);
    draw_arrays(GL_TRIANGLES, 0, 4);
    n = glRenderMode(GL_RENDER);
    printf("feedback values: %d\n", n);
    ct_print_floats("feedback", feedback, n > 0 && n <= 64 ? n : 0);
    glFeedbackBuffer(64, GL_3D_COLOR_TEXTURE, feedback);
    glRenderMode(GL_FEEDBACK);
    draw_arrays(GL_TRIANGLES, 0, 3);
    n = glRenderMode(GL_RENDER);
    printf("feedback 3d values: %d\n", n);
    ct_print_floats("feedback 3d", feedback, n > 0 && n <= 64 ? n : 0);
    glDisableClientState(GL_TEXTURE_COORD_ARRAY_EXT);
    /* The same in glBegin/glEnd, each vertex with its own coordinates, through a
     * texture matrix and with T generated (no unit textures). */
    glMatrixMode(GL_TEXTURE);
    glScalef(2, 1, 1);
    glMatrixMode(GL_MODELVIEW);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glEnable(GL_TEXTURE_GEN_T);
    glFeedbackBuffer(64, GL_4D_COLOR_TEXTURE, feedback);
    feed_back_triangle("immediate", verts, coords, feedback);
    /* Again with unit 0 texturing: its texgen and matrix apply. */
    glBindTexture(GL_TEXTURE_2D, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, tri_colors);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    feed_back_triangle("textured", verts, coords, feedback);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_TEXTURE_GEN_T);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    ct_errors("feedback");

    /* Drawn: two triangles by glDrawArraysEXT, one of them again by
     * glArrayElementEXT, shifted. */
    glClearColor(0.1f, 0.1f, 0.15f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glShadeModel(GL_SMOOTH);
    glVertexPointerEXT(2, GL_SHORT, 0, 6, tri);
    glColorPointerEXT(3, GL_UNSIGNED_BYTE, 0, 6, tri_colors);
    draw_arrays(GL_TRIANGLES, 0, 6);
    glTranslatef(0, 48, 0);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 3; i++)
        array_element(i);
    glEnd();
    ct_errors("draw");
    print_state("at the end");
    /* Bad sizes, types and strides: the core commands' errors. Last, and the
     * state is not printed after them: Mesa 22.3 records GL_INVALID_VALUE for a
     * negative stride but keeps the stride. */
    glVertexPointerEXT(5, GL_FLOAT, 0, 3, verts);
    ct_errors("vertex size 5");
    glColorPointerEXT(4, GL_BITMAP, 0, 3, colors);
    ct_errors("colour type GL_BITMAP");
    glTexCoordPointerEXT(2, GL_FLOAT, -4, 3, coords);
    ct_errors("negative stride");
    glNormalPointerEXT(GL_UNSIGNED_BYTE, 0, 3, normals);
    ct_errors("normal type ubyte");
    glIndexPointerEXT(GL_FLOAT, -1, 3, indices);
    ct_errors("index negative stride");
    glEdgeFlagPointerEXT(-1, 3, flags);
    ct_errors("edge flag negative stride");

    ct_finish(&win, out);
    return 0;
}
