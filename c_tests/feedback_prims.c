/* feedback_prims: GL_FEEDBACK mode. Points, lines (strips and loops, with
 * GL_LINE_RESET_TOKEN), triangles, quads and polygons fed back as triangles,
 * primitives clipped by the view volume and by a user clip plane, culling,
 * glPassThrough, glBitmap / glDrawPixels / glCopyPixels tokens, GL_2D / GL_3D / GL_3D_COLOR /
 * GL_4D_COLOR_TEXTURE vertices, overflow (-1), the render-mode queries and
 * errors. The buffers are printed token by token; nothing is drawn while in
 * feedback mode (the image shows only what GL_RENDER draws afterwards). */
#include "common.h"

static GLfloat buf[4096];

static int vertex_size(GLenum type)
{
    switch (type) {
    case GL_2D: return 2;
    case GL_3D: return 3;
    case GL_3D_COLOR: return 7;
    case GL_3D_COLOR_TEXTURE: return 11;
    default: return 12; /* GL_4D_COLOR_TEXTURE */
    }
}

/* Four decimals: Mesa's LLVM vertex and viewport arithmetic (fused multiply-adds)
 * can differ from softgl's in the last bit of a float (9.999999 for 10). */
static int print_vertex(const GLfloat *v, int n)
{
    char tmp[64];
    int i;
    printf("   ");
    for (i = 0; i < n; i++) {
        ct_format_float(tmp, v[i], 4);
        printf(" %s", tmp);
    }
    printf("\n");
    return n;
}

static void print_feedback(const char *what, GLint count, GLenum type)
{
    int i = 0, n = vertex_size(type), k, c;
    printf("%s: %d values\n", what, count);
    if (count < 0)
        return;
    while (i < count) {
        GLenum token = (GLenum)buf[i++];
        switch (token) {
        case GL_POINT_TOKEN:
            printf("  POINT\n");
            i += print_vertex(buf + i, n);
            break;
        case GL_LINE_TOKEN:
        case GL_LINE_RESET_TOKEN:
            printf("  %s\n", token == GL_LINE_TOKEN ? "LINE" : "LINE_RESET");
            i += print_vertex(buf + i, n);
            i += print_vertex(buf + i, n);
            break;
        case GL_POLYGON_TOKEN:
            c = (int)buf[i++];
            printf("  POLYGON %d\n", c);
            for (k = 0; k < c; k++)
                i += print_vertex(buf + i, n);
            break;
        case GL_BITMAP_TOKEN:
        case GL_DRAW_PIXEL_TOKEN:
        case GL_COPY_PIXEL_TOKEN:
            printf("  %s\n", token == GL_BITMAP_TOKEN ? "BITMAP"
                             : token == GL_DRAW_PIXEL_TOKEN ? "DRAW_PIXEL" : "COPY_PIXEL");
            i += print_vertex(buf + i, n);
            break;
        case GL_PASS_THROUGH_TOKEN:
            printf("  PASS_THROUGH %.4f\n", buf[i++]);
            break;
        default:
            printf("  unknown token %f\n", buf[i - 1]);
            return;
        }
    }
}

static void scene(void)
{
    static const GLubyte bits[2] = {0xF0, 0xF0};
    static const GLubyte pixel[4] = {255, 0, 0, 255};
    glBegin(GL_POINTS);
    glColor3f(1, 0, 0); glVertex2f(10, 10);
    glColor3f(0, 1, 0); glVertex2f(-5, 10); /* outside the view volume */
    glColor3f(0, 0, 1); glVertex3f(50, 60, 0.5f);
    glEnd();
    glBegin(GL_LINE_STRIP);
    glColor3f(1, 1, 0); glVertex2f(20, 20);
    glColor3f(0, 1, 1); glVertex2f(80, 20);
    glColor3f(1, 0, 1); glVertex2f(80, 80);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex2f(50, 50);
    glColor3f(0, 0, 0); glVertex2f(150, 50); /* clipped at x = 100 */
    glColor3f(0.5f, 0.5f, 0.5f); glVertex2f(-10, 90);
    glVertex2f(-20, 90); /* wholly outside */
    glEnd();
    glBegin(GL_LINE_LOOP);
    glColor3f(1, 0, 0); glVertex2f(10, 90);
    glColor3f(0, 1, 0); glVertex2f(30, 90);
    glColor3f(0, 0, 1); glVertex2f(20, 95);
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex3f(10, 30, -0.5f);
    glColor3f(0, 1, 0); glVertex3f(40, 30, 0);
    glColor3f(0, 0, 1); glVertex3f(10, 70, 0.5f);
    /* Crosses the right edge x = 100: clipped into a quadrilateral. */
    glColor3f(1, 1, 0); glVertex2f(60, 40);
    glColor3f(0, 1, 1); glVertex2f(140, 40);
    glColor3f(1, 0, 1); glVertex2f(60, 80);
    glEnd();
    glBegin(GL_QUADS);
    glColor3f(1, 0, 0); glVertex2f(50, 0);
    glColor3f(0, 1, 0); glVertex2f(60, 0);
    glColor3f(0, 0, 1); glVertex2f(60, 10);
    glColor3f(1, 1, 1); glVertex2f(50, 10);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 0, 0); glVertex2f(70, 0);
    glColor3f(0, 1, 0); glVertex2f(80, 0);
    glColor3f(0, 0, 1); glVertex2f(85, 5);
    glColor3f(1, 1, 0); glVertex2f(80, 10);
    glColor3f(0, 1, 1); glVertex2f(70, 10);
    glEnd();
    glPassThrough(42.5f);
    glColor3f(0.25f, 0.5f, 1.0f);
    glRasterPos2f(30, 40);
    glBitmap(4, 2, 0, 0, 5, 0, bits);
    glBitmap(4, 2, 0, 0, 5, 0, bits);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
    glRasterPos2f(-30, 40); /* invalid: no tokens */
    glBitmap(4, 2, 0, 0, 5, 0, bits);
    glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    glCopyPixels(0, 0, 2, 2, GL_COLOR);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(100, 100);
    static const GLdouble plane[4] = {-1, 0, 0, 45}; /* x <= 45 */
    GLint count, iv[2];
    GLfloat pixel[4];
    void *ptr;

    glClearColor(0, 0, 0.5f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 100, 100);

    glGetIntegerv(GL_RENDER_MODE, iv);
    printf("render mode: 0x%04X\n", iv[0]);
    glFeedbackBuffer(4096, GL_3D_COLOR, buf);
    glGetIntegerv(GL_FEEDBACK_BUFFER_SIZE, iv);
    glGetIntegerv(GL_FEEDBACK_BUFFER_TYPE, iv + 1);
    printf("feedback buffer size %d type 0x%04X\n", iv[0], iv[1]);
    glGetPointerv(GL_FEEDBACK_BUFFER_POINTER, &ptr);
    printf("feedback pointer is the buffer: %d\n", ptr == (void *)buf);

    printf("enter feedback: %d\n", glRenderMode(GL_FEEDBACK));
    glGetIntegerv(GL_RENDER_MODE, iv);
    printf("render mode: 0x%04X\n", iv[0]);
    scene();
    glFeedbackBuffer(16, GL_2D, buf);
    ct_check("glFeedbackBuffer in feedback mode");
    count = glRenderMode(GL_RENDER);
    print_feedback("GL_3D_COLOR", count, GL_3D_COLOR);

    /* GL_2D with a user clip plane and culling of back faces. */
    glFeedbackBuffer(4096, GL_2D, buf);
    glClipPlane(GL_CLIP_PLANE0, plane);
    glEnable(GL_CLIP_PLANE0);
    glEnable(GL_CULL_FACE);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glVertex2f(20, 20); glVertex2f(70, 20); glVertex2f(20, 70); /* front, clipped */
    glVertex2f(20, 20); glVertex2f(20, 70); glVertex2f(70, 20); /* back: culled */
    glEnd();
    glBegin(GL_POINTS);
    glVertex2f(40, 5);
    glVertex2f(50, 5); /* outside the plane */
    glEnd();
    count = glRenderMode(GL_RENDER);
    print_feedback("GL_2D clip plane and culling", count, GL_2D);
    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CULL_FACE);

    /* Unfilled polygons: outlines (the first edge of each as LINE_RESET) with
     * flat colours, points; a degenerate triangle counts as back-facing. */
    glFeedbackBuffer(4096, GL_3D_COLOR, buf);
    glPolygonMode(GL_FRONT, GL_LINE);
    glPolygonMode(GL_BACK, GL_POINT);
    glShadeModel(GL_FLAT);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glColor3f(1, 0, 0); glVertex2f(10, 10);
    glColor3f(0, 1, 0); glVertex2f(30, 10);
    glColor3f(0, 0, 1); glVertex2f(10, 30);
    glVertex2f(50, 50); glVertex2f(60, 60); glVertex2f(70, 70);
    glEnd();
    glBegin(GL_POLYGON);
    glColor3f(1, 1, 0); glVertex2f(40, 10);
    glColor3f(0, 1, 1); glVertex2f(60, 10);
    glColor3f(1, 0, 1); glVertex2f(60, 30);
    glColor3f(1, 1, 1); glVertex2f(40, 30);
    glEnd();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_QUADS); /* back-facing: points */
    glColor3f(1, 0, 0); glVertex2f(70, 10);
    glColor3f(0, 1, 0); glVertex2f(70, 30);
    glColor3f(0, 0, 1); glVertex2f(90, 30);
    glColor3f(1, 1, 1); glVertex2f(90, 10);
    glEnd();
    count = glRenderMode(GL_RENDER);
    print_feedback("unfilled", count, GL_3D_COLOR);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* GL_4D_COLOR_TEXTURE under a perspective projection (w != 1). */
    glFeedbackBuffer(4096, GL_4D_COLOR_TEXTURE, buf);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1, 1, -1, 1, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTexCoord4f(0.5f, 0.25f, 0.0f, 1.0f);
    glRenderMode(GL_FEEDBACK);
    glBegin(GL_TRIANGLES);
    glColor4f(1, 0, 0, 0.5f); glVertex3f(-1, -1, -2);
    glColor4f(0, 1, 0, 1); glVertex3f(1, -1, -2);
    glColor4f(0, 0, 1, 1); glVertex3f(0, 2, -4);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1); glVertex3f(0, 0, -2);
    glColor3f(0, 0, 0); glVertex3f(0, 0, 0); /* crosses the near plane */
    glEnd();
    count = glRenderMode(GL_RENDER);
    print_feedback("GL_4D_COLOR_TEXTURE", count, GL_4D_COLOR_TEXTURE);

    /* Overflow: glRenderMode returns -1, the buffer holds what fitted. */
    ct_pixel_projection(0, 0, 100, 100);
    buf[5] = -7;
    glFeedbackBuffer(5, GL_3D, buf);
    glRenderMode(GL_FEEDBACK);
    glPassThrough(1);
    glBegin(GL_POINTS);
    glVertex2f(10, 20);
    glVertex2f(30, 40);
    glEnd();
    count = glRenderMode(GL_RENDER);
    printf("overflow: %d, buffer %.1f %.1f %.1f %.1f %.1f, untouched %.1f\n", count,
           buf[0], buf[1], buf[2], buf[3], buf[4], buf[5]);

    /* Errors. */
    glFeedbackBuffer(-1, GL_2D, buf);
    ct_check("negative size");
    glFeedbackBuffer(4, GL_RGB, buf);
    ct_check("bad type");
    glRenderMode(GL_POINT);
    ct_check("bad render mode");
    glBegin(GL_POINTS);
    glRenderMode(GL_FEEDBACK);
    glEnd();
    ct_check("glRenderMode inside begin");
    glPassThrough(3);
    ct_check("glPassThrough in render mode");

    /* Back to GL_RENDER: this is drawn. */
    glColor3f(1, 1, 0);
    glRectf(40, 40, 60, 60);
    glFinish();
    glReadPixels(50, 50, 1, 1, GL_RGBA, GL_FLOAT, pixel);
    ct_print_floats("pixel drawn in render mode", pixel, 4);

    ct_finish(&win, out);
    return 0;
}
