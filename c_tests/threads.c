/* threads: two threads, each with its own OSMesa context current, render
 * different scenes at the same time (many frames, so their calls interleave);
 * the main thread then puts both final images side by side. Contexts are per
 * thread: neither thread's state or pixels may leak into the other's. */
#include "common.h"
#include <pthread.h>

#define W 160
#define H 120

typedef struct {
    int id;
    unsigned char *pixels; /* RGBA, bottom row first */
} job;

static void *render(void *arg)
{
    job *j = (job *)arg;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    unsigned char *buf = (unsigned char *)calloc(W * H, 4);
    int frame;
    if (!ctx || !buf || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H))
        ct_die("thread context");
    for (frame = 0; frame < 200; frame++) {
        float t = (float)frame / 200.0f;
        if (j->id == 0)
            glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
        else
            glClearColor(0.4f, 0.1f, 0.1f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        if (j->id == 0)
            glOrtho(0, W, 0, H, -1, 1);
        else
            glFrustum(-1, 1, -0.75, 0.75, 1, 10);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        if (j->id == 1) {
            glTranslatef(0.0f, 0.0f, -3.0f);
            glRotatef(30.0f + 10.0f * t, 0.3f, 1.0f, 0.2f);
            glEnable(GL_DEPTH_TEST);
        }
        glShadeModel(j->id == 0 ? GL_SMOOTH : GL_FLAT);
        glBegin(j->id == 0 ? GL_TRIANGLES : GL_QUADS);
        if (j->id == 0) {
            glColor3f(1, 0, 0); glVertex2f(10, 10);
            glColor3f(0, 1, 0); glVertex2f(150, 30);
            glColor3f(0, 0, 1); glVertex2f(70, 110);
        } else {
            glColor3f(1, 1, 0);
            glVertex3f(-1, -1, 1); glVertex3f(1, -1, 1); glVertex3f(1, 1, 1); glVertex3f(-1, 1, 1);
            glColor3f(0, 1, 1);
            glVertex3f(1, -1, -1); glVertex3f(1, -1, 1); glVertex3f(1, 1, 1); glVertex3f(1, 1, -1);
            glColor3f(1, 0, 1);
            glVertex3f(-1, 1, -1); glVertex3f(-1, 1, 1); glVertex3f(1, 1, 1); glVertex3f(1, 1, -1);
        }
        glEnd();
        glFinish();
    }
    if (OSMesaGetCurrentContext() != ctx)
        ct_die("current context changed under a thread");
    glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, j->pixels);
    OSMesaDestroyContext(ctx);
    free(buf);
    return NULL;
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    unsigned char *canvas = (unsigned char *)calloc(2 * W * H, 4);
    job jobs[2];
    pthread_t threads[2];
    int i, y;
    for (i = 0; i < 2; i++) {
        jobs[i].id = i;
        jobs[i].pixels = (unsigned char *)calloc(W * H, 4);
        if (pthread_create(&threads[i], NULL, render, &jobs[i]) != 0)
            ct_die("pthread_create");
    }
    for (i = 0; i < 2; i++)
        pthread_join(threads[i], NULL);
    for (i = 0; i < 2; i++)
        for (y = 0; y < H; y++)
            memcpy(canvas + ((size_t)y * 2 * W + (size_t)i * W) * 4,
                   jobs[i].pixels + (size_t)y * W * 4, W * 4);
    printf("main thread current context: %s\n", OSMesaGetCurrentContext() ? "set" : "none");
    ct_write_pam(out, 2 * W, H, canvas, 1);
    return 0;
}
