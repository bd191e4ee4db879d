/* GLX extension functions as libglvnd hands them out (its dispatch stubs, then the
 * vendor's): glXCreateContextAttribsARB (libGLX dispatches it by config) making a 1.5
 * compatibility context and refusing a 3.2 core one; glXSwapIntervalEXT (dispatched by
 * drawable, read back with glXQueryDrawable); glXSwapIntervalMESA /
 * glXGetSwapIntervalMESA (dispatched by the current context). Prints "ok ..." per
 * group and GL_RENDERER.
 *
 * usage: glvnd_api
 */
#include "common.h"

typedef GLXContext (*CreateContextAttribs)(Display *, GLXFBConfig, GLXContext, Bool, const int *);
typedef void (*SwapIntervalEXT)(Display *, GLXDrawable, int);
typedef int (*SwapIntervalMESA)(unsigned int);
typedef int (*GetSwapIntervalMESA)(void);

static int ignore_errors(Display *dpy, XErrorEvent *e)
{
    (void)dpy;
    (void)e;
    return 0;
}

int main(void)
{
    int fb_attribs[] = {GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT,
                        GLX_DOUBLEBUFFER, True, None};
    int compat[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
    int core[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 2,
                  GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
    Display *dpy = XOpenDisplay(NULL);
    GLXFBConfig *configs;
    XVisualInfo *vi;
    GLXContext ctx, refused;
    Window win;
    unsigned int interval = 0;
    int n = 0;
    CreateContextAttribs create = (CreateContextAttribs)glXGetProcAddressARB(
        (const GLubyte *)"glXCreateContextAttribsARB");
    SwapIntervalEXT swap_ext =
        (SwapIntervalEXT)glXGetProcAddressARB((const GLubyte *)"glXSwapIntervalEXT");
    SwapIntervalMESA swap_mesa =
        (SwapIntervalMESA)glXGetProcAddressARB((const GLubyte *)"glXSwapIntervalMESA");
    GetSwapIntervalMESA get_mesa =
        (GetSwapIntervalMESA)glXGetProcAddressARB((const GLubyte *)"glXGetSwapIntervalMESA");

    CHECK(dpy != NULL, "XOpenDisplay");
    CHECK(create && swap_ext && swap_mesa && get_mesa, "glXGetProcAddressARB");
    configs = glXChooseFBConfig(dpy, DefaultScreen(dpy), fb_attribs, &n);
    CHECK(configs != NULL && n > 0, "glXChooseFBConfig");
    vi = glXGetVisualFromFBConfig(dpy, configs[0]);
    CHECK(vi != NULL, "glXGetVisualFromFBConfig");
    win = open_window(dpy, vi, 0, 0, 32, 32);

    XSetErrorHandler(ignore_errors);
    refused = create(dpy, configs[0], NULL, True, core);
    XSync(dpy, False);
    CHECK(refused == NULL, "a 3.2 core context is refused");
    ctx = create(dpy, configs[0], NULL, True, compat);
    CHECK(ctx != NULL, "glXCreateContextAttribsARB 1.5");
    CHECK(glXMakeCurrent(dpy, win, ctx), "glXMakeCurrent");
    CHECK(glXGetCurrentContext() == ctx, "glXGetCurrentContext");
    printf("GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    printf("ok create_context_attribs\n");

    swap_ext(dpy, win, 3);
    glXQueryDrawable(dpy, win, GLX_SWAP_INTERVAL_EXT, &interval);
    CHECK(interval == 3, "glXSwapIntervalEXT then GLX_SWAP_INTERVAL_EXT: %u", interval);
    printf("ok swap_interval_ext\n");

    CHECK(swap_mesa(2) == 0, "glXSwapIntervalMESA");
    CHECK(get_mesa() == 2, "glXGetSwapIntervalMESA: %d", get_mesa());
    printf("ok swap_interval_mesa\n");

    CHECK(glXMakeCurrent(dpy, None, NULL), "release");
    CHECK(get_mesa() == 0, "no current context: 0");
    CHECK(swap_mesa(1) != 0, "no current context: GLX_BAD_CONTEXT");
    printf("ok no_current_context\n");
    glXDestroyContext(dpy, ctx);
    XFree(vi);
    XFree(configs);
    XCloseDisplay(dpy);
    return 0;
}
