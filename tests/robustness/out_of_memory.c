/* out_of_memory: run under a lowered address-space limit (ulimit -v, see
 * tests/robustness.rs). Requests whose memory the caller sizes fail with
 * GL_OUT_OF_MEMORY (GL_FALSE from OSMesaMakeCurrent), leave the state as it
 * was, and the program goes on drawing. Prints one line per request. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>

static unsigned char small[64 * 64 * 4];

#define STRIP_VERTICES 4000000L

static void draw_and_probe(const char *what)
{
    unsigned char px[4] = {0, 0, 0, 0};
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(3.0f, -1.0f);
    glVertex2f(-1.0f, 3.0f);
    glEnd();
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf("%s: draws %d %d %d, error 0x%x\n", what, px[0], px[1], px[2], glGetError());
}

int main(void)
{
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, NULL);
    static const GLubyte texels[4 * 4 * 4];
    GLint width = -1;
    GLuint list;
    unsigned char *huge;
    GLboolean made;
    float *strip;
    long i;

    if (!ctx || !OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 64, 64)) {
        printf("no context\n");
        return 1;
    }
    draw_and_probe("start");

    /* A 16384x16384 RGBA texture (1 GiB of texels) with no data. */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 16384, 16384, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    printf("huge texture: error 0x%x\n", glGetError());
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    printf("texture kept: width %d\n", width);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 16384, 16384, 0);
    printf("huge copied texture: error 0x%x\n", glGetError());
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &width);
    printf("texture kept: width %d\n", width);
    draw_and_probe("after textures");

    /* glCopyPixels through pixel transfer of a 16384x16384 rectangle. */
    glPixelTransferf(GL_RED_SCALE, 0.5f);
    glRasterPos2f(-1.0f, -1.0f);
    glCopyPixels(0, 0, 16384, 16384, GL_COLOR);
    printf("huge copy: error 0x%x\n", glGetError());
    glPixelTransferf(GL_RED_SCALE, 1.0f);
    draw_and_probe("after copy");

    /* Two billion list names. */
    list = glGenLists(INT_MAX);
    printf("lists: first %u, error 0x%x, is list %d %d\n", list, glGetError(),
           glIsList(list), glIsList((GLuint)INT_MAX));
    glDeleteLists(1, INT_MAX);
    printf("lists deleted: is list %d\n", glIsList(1));

    /* A 1.5 GiB buffer object store with no data: refused, the old store kept. */
    glBindBuffer(GL_ARRAY_BUFFER, 1);
    glBufferData(GL_ARRAY_BUFFER, 16, texels, GL_STATIC_DRAW);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)1536 << 20, NULL, GL_STATIC_DRAW);
    printf("huge buffer: error 0x%x\n", glGetError());
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &width);
    printf("buffer kept: size %d\n", width);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    /* An 8192x8192 drawable with depth, stencil and accumulation (~1.1 GiB):
     * refused, and the context stays bound to its small buffer. */
    huge = malloc((size_t)8192 * 8192 * 4);
    made = huge ? OSMesaMakeCurrent(ctx, huge, GL_UNSIGNED_BYTE, 8192, 8192) : GL_FALSE;
    printf("huge drawable: made %d\n", made);
    free(huge);
    if (!OSMesaMakeCurrent(ctx, small, GL_UNSIGNED_BYTE, 64, 64))
        printf("small drawable refused\n");
    draw_and_probe("after drawable");

    /* A 4-million-vertex triangle strip (one primitive, so drawn in one piece):
     * its vertices fit, the buffers to transform them do not. Filled, textured
     * or not, it waits in the deferred queue and fails when the queue is drawn;
     * outlined (drawn at once) it fails in glDrawArrays. */
    strip = malloc(sizeof(float) * 2 * STRIP_VERTICES);
    if (strip) {
        for (i = 0; i < STRIP_VERTICES; i++) {
            strip[2 * i] = (i & 1) ? 0.5f : -0.5f;
            strip[2 * i + 1] = -0.5f + (float)i / STRIP_VERTICES;
        }
        glEnableClientState(GL_VERTEX_ARRAY);
        glVertexPointer(2, GL_FLOAT, 0, strip);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, STRIP_VERTICES);
        glFinish();
        printf("huge strip: error 0x%x\n", glGetError());
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glEnable(GL_TEXTURE_2D);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, STRIP_VERTICES);
        printf("huge textured strip: error 0x%x\n", glGetError());
        glDisable(GL_TEXTURE_2D);
        glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, STRIP_VERTICES);
        printf("huge outlined strip: error 0x%x\n", glGetError());
        glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        glDisableClientState(GL_VERTEX_ARRAY);
        free(strip);
    }
    draw_and_probe("after strips");

    /* Not memory, but an error found after the command: still explained. */
    glRenderMode(GL_SELECT);
    printf("select without a buffer: error 0x%x\n", glGetError());
    glRenderMode(GL_RENDER);

    OSMesaDestroyContext(ctx);
    printf("survived\n");
    return 0;
}
