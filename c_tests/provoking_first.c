/* provoking_first: EXT/ARB_provoking_vertex. The modes of provoking.h under
 * GL_FIRST_VERTEX_CONVENTION in four 320 x 240 quadrants: GL_FLAT on the left
 * (each primitive's colour is its first vertex's; quads keep their last, as
 * GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION reads false on Mesa), GL_SMOOTH on the
 * right (how each polygon splits into triangles); the bottom row as drawn, the top
 * row with a user clip plane that clips nothing, which takes Mesa's draw pipeline.
 * Prints the queries, the errors, the state across glPushAttrib and display lists,
 * and the colour at the centre of each flat polygon primitive. */
#define GL_GLEXT_PROTOTYPES 1
#include "provoking.h"

static void print_convention(const char *what)
{
    GLint v = -1;
    glGetIntegerv(GL_PROVOKING_VERTEX, &v);
    printf("%s: %s\n", what,
           v == GL_FIRST_VERTEX_CONVENTION  ? "first"
           : v == GL_LAST_VERTEX_CONVENTION ? "last"
                                            : "?");
    ct_check(what);
}

static void quadrant(int x0, int y0, GLenum shade, int clip_plane)
{
    static const GLdouble keep_all[4] = {0, 0, 0, 1};
    glPushMatrix();
    glTranslatef((GLfloat)x0, (GLfloat)y0, 0);
    glShadeModel(shade);
    if (clip_plane) {
        glClipPlane(GL_CLIP_PLANE0, keep_all);
        glEnable(GL_CLIP_PLANE0);
    }
    draw_modes();
    glDisable(GL_CLIP_PLANE0);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(640, 480);
    const char *ext = (const char *)glGetString(GL_EXTENSIONS);
    GLboolean quads = 7;
    GLuint list;
    /* The EXT name through OSMesaGetProcAddress; the core one linked. */
    void (*provoking_ext)(GLenum) =
        (void (*)(GLenum))OSMesaGetProcAddress("glProvokingVertexEXT");

    if (!provoking_ext)
        ct_die("no glProvokingVertexEXT");

    printf("GL_EXT_provoking_vertex listed: %d\n",
           strstr(ext, "GL_EXT_provoking_vertex ") != NULL);
    printf("GL_ARB_provoking_vertex listed: %d\n",
           strstr(ext, "GL_ARB_provoking_vertex ") != NULL);
    print_convention("initial");
    glGetBooleanv(GL_QUADS_FOLLOW_PROVOKING_VERTEX_CONVENTION, &quads);
    printf("quads follow the convention: %d\n", quads);
    ct_check("quads query");

    provoking_ext(GL_FLAT);
    ct_errors("glProvokingVertexEXT(GL_FLAT)");
    glBegin(GL_TRIANGLES);
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glEnd();
    ct_errors("glProvokingVertex inside glBegin");
    print_convention("after the errors");

    /* Neither glPushAttrib group keeps it on Mesa. */
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    glPushAttrib(GL_ALL_ATTRIB_BITS);
    provoking_ext(GL_LAST_VERTEX_CONVENTION);
    glPopAttrib();
    print_convention("set last inside glPushAttrib(GL_ALL_ATTRIB_BITS)");

    /* Compiled, not executed, by GL_COMPILE; executed by glCallList. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    provoking_ext(GL_FIRST_VERTEX_CONVENTION);
    glEndList();
    print_convention("after compiling first");
    glCallList(list);
    print_convention("after calling the list");

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 640, 480);
    quadrant(0, 0, GL_FLAT, 0);
    quadrant(320, 0, GL_SMOOTH, 0);
    quadrant(0, 240, GL_FLAT, 1);
    quadrant(320, 240, GL_SMOOTH, 1);
    print_centres("flat", 0, 0);
    print_centres("flat, clip plane", 0, 240);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
