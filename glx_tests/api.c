/* softgl's GLX API behaviour that has no image to compare: proc addresses, refused
 * context attributes, destroy-while-current, bad handles and XIDs failing cleanly.
 * Prints one "ok ..." line per check and exits 0 when all pass. Mesa differs on some of
 * these by design (it provides GL 4.5 core), so this runs on softgl only. */
#include "common.h"
#include <GL/glxext.h>

static int x_errors;
static int on_x_error(Display *dpy, XErrorEvent *e)
{
    (void)dpy;
    (void)e;
    x_errors++;
    return 0;
}

int main(void)
{
    Display *dpy;
    XVisualInfo *vi;
    Window win;
    GLXContext ctx, again;
    GLXFBConfig *configs;
    int n = 0, major = 0, minor = 0;
    unsigned char pixel[4] = {0, 0, 0, 0};
    int attribs[] = {GLX_RGBA, GLX_DOUBLEBUFFER, None};
    int core[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 3, GLX_CONTEXT_MINOR_VERSION_ARB, 2,
                  GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB, None};
    int gl21[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 2, GLX_CONTEXT_MINOR_VERSION_ARB, 1, None};
    int gl15[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5, None};
    PFNGLXCREATECONTEXTATTRIBSARBPROC create_attribs;
    const char *extensions;

    dpy = XOpenDisplay(NULL);
    CHECK(dpy != NULL, "XOpenDisplay");
    XSetErrorHandler(on_x_error);

    CHECK(glXQueryVersion(dpy, &major, &minor) && major == 1 && minor == 4, "version %d.%d",
          major, minor);
    CHECK(!glXQueryVersion(NULL, &major, &minor), "NULL display");
    extensions = glXQueryExtensionsString(dpy, DefaultScreen(dpy));
    CHECK(extensions && strstr(extensions, "GLX_ARB_create_context"), "extensions");
    printf("ok version and extensions: %s\n", extensions);

    CHECK(glXGetProcAddressARB((const GLubyte *)"glVertex3f") != NULL, "glVertex3f");
    CHECK(glXGetProcAddress((const GLubyte *)"glXSwapBuffers") != NULL, "glXSwapBuffers");
    CHECK(glXGetProcAddressARB((const GLubyte *)"glNotAFunctionAtAll") == NULL, "unknown");
    CHECK(glXGetProcAddressARB((const GLubyte *)"XOpenDisplay") == NULL, "not ours");
    printf("ok glXGetProcAddressARB\n");

    configs = glXGetFBConfigs(dpy, DefaultScreen(dpy), &n);
    CHECK(configs && n > 0, "glXGetFBConfigs");
    create_attribs = (PFNGLXCREATECONTEXTATTRIBSARBPROC)glXGetProcAddressARB(
        (const GLubyte *)"glXCreateContextAttribsARB");
    CHECK(create_attribs != NULL, "glXCreateContextAttribsARB");
    CHECK(create_attribs(dpy, configs[0], NULL, True, core) == NULL, "core 3.2 refused");
    CHECK(create_attribs(dpy, configs[0], NULL, True, gl21) == NULL, "2.1 refused");
    again = create_attribs(dpy, configs[0], NULL, True, gl15);
    CHECK(again != NULL, "1.5 compatibility");
    glXDestroyContext(dpy, again);
    CHECK(create_attribs(dpy, (GLXFBConfig)(void *)&n, NULL, True, gl15) == NULL,
          "bad config pointer");
    printf("ok glXCreateContextAttribsARB\n");

    vi = glXChooseVisual(dpy, DefaultScreen(dpy), attribs);
    CHECK(vi != NULL, "glXChooseVisual");
    win = open_window(dpy, vi, 0, 400, 64, 64);
    ctx = glXCreateContext(dpy, vi, NULL, True);
    CHECK(ctx != NULL && glXIsDirect(dpy, ctx), "glXCreateContext");

    /* Bad XIDs and handles fail cleanly, without reaching the program's error handler. */
    CHECK(!glXMakeCurrent(dpy, (GLXDrawable)0x7ffff01, ctx), "bad drawable");
    CHECK(!glXMakeCurrent(dpy, win, (GLXContext)(void *)&n), "bad context");
    CHECK(!glXMakeCurrent(NULL, win, ctx), "NULL display");
    CHECK(glXCreateWindow(dpy, configs[0], (Window)0x7ffff02, NULL) == 0, "bad window");
    glXDestroyContext(dpy, (GLXContext)(void *)&n);
    glXSwapBuffers(dpy, (GLXDrawable)0x7ffff03);
    XSync(dpy, False);
    CHECK(x_errors == 0, "%d X errors reached the program", x_errors);
    printf("ok bad handles\n");

    /* Destroy while current: the context stays usable until released. */
    CHECK(glXMakeCurrent(dpy, win, ctx), "glXMakeCurrent");
    glXDestroyContext(dpy, ctx);
    CHECK(glXGetCurrentContext() == ctx, "still current");
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    CHECK(pixel[0] == 255 && pixel[1] == 0, "rendered %d %d", pixel[0], pixel[1]);
    glXSwapBuffers(dpy, win);
    CHECK(glXMakeCurrent(dpy, None, NULL), "release");
    CHECK(glXGetCurrentContext() == NULL, "released");
    CHECK(!glXMakeCurrent(dpy, win, ctx), "a destroyed context cannot be made current");
    printf("ok destroy while current\n");

    /* Re-create, copy state, make current again. */
    ctx = glXCreateContext(dpy, vi, NULL, True);
    again = glXCreateContext(dpy, vi, NULL, True);
    CHECK(ctx && again, "re-create");
    CHECK(glXMakeCurrent(dpy, win, ctx), "make current");
    glClearColor(0.0f, 1.0f, 0.0f, 1.0f);
    CHECK(glXMakeCurrent(dpy, None, NULL), "release");
    glXCopyContext(dpy, ctx, again, GL_ALL_ATTRIB_BITS);
    CHECK(glXMakeCurrent(dpy, win, again), "make current the copy");
    glClear(GL_COLOR_BUFFER_BIT);
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
    CHECK(pixel[0] == 0 && pixel[1] == 255, "copied clear colour: %d %d", pixel[0], pixel[1]);
    CHECK(glXSwapIntervalMESA(1) == 0 && glXGetSwapIntervalMESA() == 1, "swap interval");
    glXMakeCurrent(dpy, None, NULL);
    glXDestroyContext(dpy, ctx);
    glXDestroyContext(dpy, again);
    printf("ok glXCopyContext\n");

    /* A debug context (GLX_CONTEXT_DEBUG_BIT_ARB): GL_CONTEXT_FLAG_DEBUG_BIT and debug
     * output on from the start, an error logged as a message; what Mesa's debug
     * contexts give (measured through EGL, egl_tests/pbuffer.c). */
    {
        int debug_attribs[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 1, GLX_CONTEXT_MINOR_VERSION_ARB, 5,
                               GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_DEBUG_BIT_ARB, None};
        GLint flags = -1, logged = -1;
        GLXFBConfig window_config = NULL;
        int i, id;
        /* The window's visual's config. */
        for (i = 0; i < n && !window_config; i++)
            if (glXGetFBConfigAttrib(dpy, configs[i], GLX_VISUAL_ID, &id) == Success &&
                (VisualID)id == vi->visualid)
                window_config = configs[i];
        CHECK(window_config != NULL, "the window's config");
        ctx = create_attribs(dpy, window_config, NULL, True, debug_attribs);
        CHECK(ctx != NULL, "debug context");
        CHECK(glXMakeCurrent(dpy, win, ctx), "make the debug context current");
        glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
        CHECK(flags == GL_CONTEXT_FLAG_DEBUG_BIT, "context flags 0x%x", flags);
        CHECK(glIsEnabled(GL_DEBUG_OUTPUT) && !glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS),
              "debug output on, not synchronous");
        glEnable(0x1234);
        glGetIntegerv(GL_DEBUG_LOGGED_MESSAGES, &logged);
        CHECK(glGetError() == GL_INVALID_ENUM && logged == 1, "error logged: %d", logged);
        glXMakeCurrent(dpy, None, NULL);
        glXDestroyContext(dpy, ctx);
        ctx = create_attribs(dpy, window_config, NULL, True, gl15);
        CHECK(ctx && glXMakeCurrent(dpy, win, ctx), "a 1.5 context");
        glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
        CHECK(flags == 0 && !glIsEnabled(GL_DEBUG_OUTPUT), "not a debug context: 0x%x", flags);
        glXMakeCurrent(dpy, None, NULL);
        glXDestroyContext(dpy, ctx);
    }
    printf("ok debug context\n");

    XSync(dpy, False);
    CHECK(x_errors == 0, "%d X errors reached the program", x_errors);
    XFree(configs);
    XFree(vi);
    XDestroyWindow(dpy, win);
    XCloseDisplay(dpy);
    return 0;
}
