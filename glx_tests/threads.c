/* Two contexts current at once on two threads, each drawing its own window, one display
 * (XInitThreads first, as Xlib requires).
 *
 * usage: threads OUTDIR   writes OUTDIR/thread{0,1}.pam
 */
#include "common.h"
#include <pthread.h>

struct job {
    Display *dpy;
    Window win;
    GLXContext ctx;
    int width, height;
    float spin;
    int ok;
};

static void *render(void *arg)
{
    struct job *j = arg;
    int frame;
    if (!glXMakeCurrent(j->dpy, j->win, j->ctx))
        return NULL;
    for (frame = 0; frame < 5; frame++) {
        draw_scene(j->width, j->height, j->spin + (float)frame);
        glXSwapBuffers(j->dpy, j->win);
    }
    j->ok = glXGetCurrentContext() == j->ctx;
    /* Which implementation drew (write_window, on the main thread, has no context). */
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    glXMakeCurrent(j->dpy, None, NULL);
    return NULL;
}

int main(int argc, char **argv)
{
    Display *dpy;
    XVisualInfo *vi;
    struct job jobs[2];
    pthread_t threads[2];
    char path[4096];
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 16, None};
    int i;

    CHECK(argc == 2, "usage: threads OUTDIR");
    CHECK(XInitThreads(), "XInitThreads");
    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    CHECK(vi != NULL, "glXChooseVisual");
    for (i = 0; i < 2; i++) {
        jobs[i].dpy = dpy;
        jobs[i].width = 128 + 32 * i;
        jobs[i].height = 96;
        jobs[i].win = open_window(dpy, vi, 0, 150 + 120 * i, jobs[i].width, jobs[i].height);
        jobs[i].ctx = glXCreateContext(dpy, vi, NULL, True);
        jobs[i].spin = 30.0f * (float)i;
        jobs[i].ok = 0;
        CHECK(jobs[i].ctx != NULL, "glXCreateContext");
    }
    for (i = 0; i < 2; i++)
        CHECK(pthread_create(&threads[i], NULL, render, &jobs[i]) == 0, "pthread_create");
    for (i = 0; i < 2; i++) {
        pthread_join(threads[i], NULL);
        CHECK(jobs[i].ok, "thread %d rendered", i);
    }
    for (i = 0; i < 2; i++) {
        snprintf(path, sizeof path, "%s/thread%d.pam", argv[1], i);
        write_window(dpy, jobs[i].win, vi, path);
        glXDestroyContext(dpy, jobs[i].ctx);
        XDestroyWindow(dpy, jobs[i].win);
    }
    XFree(vi);
    XCloseDisplay(dpy);
    return 0;
}
