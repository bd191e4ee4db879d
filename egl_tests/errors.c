/* EGL errors for bad arguments, through libglvnd (cc errors.c -lEGL -lOpenGL -lpthread).
 * Each line of stdout is one bad call and the error eglGetError gives after it, as the
 * EGL 1.5 spec (and EGL_KHR_create_context, EGL_EXT_device_query) says; tests/egl.rs
 * compares softgl's lines with Mesa's. Calls where softgl and Mesa answer differently by
 * design (what each supports) print to stderr instead.
 *
 * Usage: errors surfaceless|device */
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#define BOGUS ((void *)(size_t)0x40)

#define E(what, call)                                                       \
    do {                                                                    \
        (void)(call);                                                       \
        printf("%-64s 0x%04x\n", what, (unsigned)eglGetError());            \
    } while (0)

/* A call where Mesa's error is not the one the spec names, or either is allowed: its
 * error goes to stderr, not compared. */
#define D(what, call)                                                       \
    do {                                                                    \
        (void)(call);                                                       \
        fprintf(stderr, "%-64s 0x%04x\n", what, (unsigned)eglGetError());   \
    } while (0)

static EGLDisplay dpy;
static EGLContext thread_ctx;
static pthread_mutex_t mutex = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t cond = PTHREAD_COND_INITIALIZER;
static int stage = 0;

static void wait_stage(int s)
{
    pthread_mutex_lock(&mutex);
    while (stage < s)
        pthread_cond_wait(&cond, &mutex);
    pthread_mutex_unlock(&mutex);
}

static void set_stage(int s)
{
    pthread_mutex_lock(&mutex);
    stage = s;
    pthread_cond_broadcast(&cond);
    pthread_mutex_unlock(&mutex);
}

/* Holds thread_ctx current (surfaceless) until the main thread has tried to take it. */
static void *holder(void *arg)
{
    (void)arg;
    eglBindAPI(EGL_OPENGL_API);
    EGLBoolean ok = eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, thread_ctx);
    set_stage(ok ? 1 : -1);
    wait_stage(2);
    eglReleaseThread();
    return NULL;
}

int main(int argc, char **argv)
{
    const char *platform = argc > 1 ? argv[1] : "surfaceless";
    PFNEGLGETPLATFORMDISPLAYEXTPROC get_platform_display =
        (PFNEGLGETPLATFORMDISPLAYEXTPROC)eglGetProcAddress("eglGetPlatformDisplayEXT");
    PFNEGLQUERYDEVICESEXTPROC query_devices =
        (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string =
        (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    if (!get_platform_display || !query_devices || !query_device_string) {
        printf("missing EGL_EXT_platform_base / EGL_EXT_device_query functions\n");
        return 1;
    }
    EGLDeviceEXT devices[8];
    EGLint n = 0;
    E("eglQueryDevicesEXT(max 0, devices)", query_devices(0, devices, &n));
    E("eglQueryDevicesEXT(num NULL)", query_devices(8, devices, NULL));
    E("eglQueryDevicesEXT", query_devices(8, devices, &n));
    EGLDeviceEXT device = n > 0 ? devices[0] : NULL;
    for (EGLint i = 0; i < n; i++) {
        const char *ext = query_device_string(devices[i], EGL_EXTENSIONS);
        if (ext && strstr(ext, "EGL_MESA_device_software"))
            device = devices[i];
    }
    E("eglQueryDeviceStringEXT(bogus device)", query_device_string(BOGUS, EGL_EXTENSIONS));
    E("eglQueryDeviceStringEXT(bad name)", query_device_string(device, 0x1234));
    E("eglGetPlatformDisplayEXT(bad platform)", get_platform_display(0x1234, NULL, NULL));
    E("eglGetPlatformDisplayEXT(EGL_NONE)", get_platform_display(EGL_NONE, NULL, NULL));
    E("eglGetPlatformDisplayEXT(device platform, bogus device)",
      get_platform_display(EGL_PLATFORM_DEVICE_EXT, BOGUS, NULL));

    if (strcmp(platform, "device") == 0)
        dpy = get_platform_display(EGL_PLATFORM_DEVICE_EXT, device, NULL);
    else
        dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, NULL);
    printf("display %s\n", dpy != EGL_NO_DISPLAY ? "ok" : "missing");
    if (dpy == EGL_NO_DISPLAY)
        return 1;

    /* Before eglInitialize. */
    EGLint num = 0;
    EGLConfig configs[64];
    E("eglQueryString(not initialized)", eglQueryString(dpy, EGL_VENDOR));
    E("eglGetConfigs(not initialized)", eglGetConfigs(dpy, configs, 64, &num));
    E("eglCreateContext(not initialized)", eglCreateContext(dpy, BOGUS, EGL_NO_CONTEXT, NULL));
    E("eglInitialize(EGL_NO_DISPLAY)", eglInitialize(EGL_NO_DISPLAY, NULL, NULL));
    E("eglInitialize(bogus display)", eglInitialize(BOGUS, NULL, NULL));
    E("eglInitialize", eglInitialize(dpy, NULL, NULL));
    E("eglQueryString(EGL_NO_DISPLAY, EGL_VENDOR)", eglQueryString(EGL_NO_DISPLAY, EGL_VENDOR));
    E("eglQueryString(bad name)", eglQueryString(dpy, 0x1234));
    E("eglBindAPI(EGL_OPENVG_API)", eglBindAPI(EGL_OPENVG_API));
    E("eglBindAPI(bad API)", eglBindAPI(0x1234));
    E("eglBindAPI(EGL_OPENGL_API)", eglBindAPI(EGL_OPENGL_API));

    /* Configs. */
    static const EGLint want[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_BIT, EGL_DEPTH_SIZE, 24, EGL_NONE};
    static const EGLint bad_attrib[] = {0x1234, 0, EGL_NONE};
    static const EGLint level_dont_care[] = {EGL_LEVEL, EGL_DONT_CARE, EGL_NONE};
    E("eglGetConfigs(num NULL)", eglGetConfigs(dpy, configs, 64, NULL));
    E("eglChooseConfig(num NULL)", eglChooseConfig(dpy, want, configs, 64, NULL));
    E("eglChooseConfig(bad attribute)", eglChooseConfig(dpy, bad_attrib, configs, 64, &num));
    E("eglChooseConfig(EGL_LEVEL EGL_DONT_CARE)",
      eglChooseConfig(dpy, level_dont_care, configs, 64, &num));
    E("eglChooseConfig", eglChooseConfig(dpy, want, configs, 64, &num));
    EGLConfig config = configs[0];
    EGLint value;
    E("eglGetConfigAttrib(bogus config)", eglGetConfigAttrib(dpy, BOGUS, EGL_RED_SIZE, &value));
    E("eglGetConfigAttrib(bad attribute)", eglGetConfigAttrib(dpy, config, 0x1234, &value));

    /* Surfaces. */
    static const EGLint negative[] = {EGL_WIDTH, -1, EGL_HEIGHT, 8, EGL_NONE};
    static const EGLint size[] = {EGL_WIDTH, 16, EGL_HEIGHT, 8, EGL_NONE};
    E("eglCreatePbufferSurface(bogus config)", eglCreatePbufferSurface(dpy, BOGUS, size));
    E("eglCreatePbufferSurface(negative width)", eglCreatePbufferSurface(dpy, config, negative));
    E("eglCreatePbufferSurface(bad attribute)", eglCreatePbufferSurface(dpy, config, bad_attrib));
    /* EGL_BAD_MATCH (no EGL_WINDOW_BIT) and EGL_BAD_NATIVE_WINDOW (window 0) both apply;
     * Mesa checks the window first. A window on a headless display: EGL_BAD_NATIVE_WINDOW
     * (EGL_MESA_platform_surfaceless). */
    E("eglCreateWindowSurface(pbuffer-only config)",
      eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)0, NULL));
    E("eglCreateWindowSurface(headless display)",
      eglCreateWindowSurface(dpy, config, (EGLNativeWindowType)1, NULL));
    /* EGL_MESA_platform_surfaceless: EGL_BAD_NATIVE_PIXMAP on that platform (Mesa says
     * the same on the device platform). */
    E("eglCreatePixmapSurface(headless display)",
      eglCreatePixmapSurface(dpy, config, (EGLNativePixmapType)1, NULL));
    E("eglCreatePlatformPixmapSurface(headless display)",
      eglCreatePlatformPixmapSurface(dpy, config, NULL, NULL));
    /* The spec: EGL_BAD_PARAMETER; Mesa 22.3: EGL_BAD_ALLOC. */
    D("eglCreatePbufferFromClientBuffer(bad type)",
      eglCreatePbufferFromClientBuffer(dpy, 0x1234, NULL, config, NULL));
    EGLSurface pbuffer = eglCreatePbufferSurface(dpy, config, size);
    printf("%-64s 0x%04x\n", "eglCreatePbufferSurface", (unsigned)eglGetError());
    E("eglQuerySurface(bogus surface)", eglQuerySurface(dpy, BOGUS, EGL_WIDTH, &value));
    E("eglQuerySurface(bad attribute)", eglQuerySurface(dpy, pbuffer, 0x1234, &value));
    E("eglSurfaceAttrib(EGL_SWAP_BEHAVIOR preserved, no bit)",
      eglSurfaceAttrib(dpy, pbuffer, EGL_SWAP_BEHAVIOR, EGL_BUFFER_PRESERVED));
    E("eglSurfaceAttrib(bad attribute)", eglSurfaceAttrib(dpy, pbuffer, 0x1234, 0));
    E("eglBindTexImage(pbuffer without texture format)",
      eglBindTexImage(dpy, pbuffer, EGL_BACK_BUFFER));
    E("eglBindTexImage(bogus surface)", eglBindTexImage(dpy, BOGUS, EGL_BACK_BUFFER));
    E("eglCopyBuffers(bogus surface)", eglCopyBuffers(dpy, BOGUS, (EGLNativePixmapType)0));
    E("eglSwapBuffers(surface not current)", eglSwapBuffers(dpy, pbuffer));
    E("eglSwapBuffers(bogus surface)", eglSwapBuffers(dpy, BOGUS));
    E("eglSwapInterval(no current context)", eglSwapInterval(dpy, 1));
    E("eglDestroySurface(bogus surface)", eglDestroySurface(dpy, BOGUS));

    /* Contexts. */
    static const EGLint version_9[] = {EGL_CONTEXT_MAJOR_VERSION, 9, EGL_NONE};
    static const EGLint version_1_9[] = {EGL_CONTEXT_MAJOR_VERSION, 1,
                                         EGL_CONTEXT_MINOR_VERSION, 9, EGL_NONE};
    static const EGLint version_1_5[] = {EGL_CONTEXT_MAJOR_VERSION, 1,
                                         EGL_CONTEXT_MINOR_VERSION, 5, EGL_NONE};
    static const EGLint bad_reset[] = {EGL_CONTEXT_OPENGL_RESET_NOTIFICATION_STRATEGY, 0x1234,
                                       EGL_NONE};
    static const EGLint core_3_2[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 2,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    E("eglCreateContext(bogus config)", eglCreateContext(dpy, BOGUS, EGL_NO_CONTEXT, NULL));
    E("eglCreateContext(bogus share context)", eglCreateContext(dpy, config, BOGUS, NULL));
    E("eglCreateContext(bad attribute)", eglCreateContext(dpy, config, EGL_NO_CONTEXT, bad_attrib));
    E("eglCreateContext(version 9.0)", eglCreateContext(dpy, config, EGL_NO_CONTEXT, version_9));
    E("eglCreateContext(version 1.9)", eglCreateContext(dpy, config, EGL_NO_CONTEXT, version_1_9));
    E("eglCreateContext(bad reset notification)",
      eglCreateContext(dpy, config, EGL_NO_CONTEXT, bad_reset));
    EGLContext ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, version_1_5);
    printf("%-64s 0x%04x\n", "eglCreateContext(version 1.5)", (unsigned)eglGetError());
    /* Mesa has GL 3.2 core profiles; softgl has GL 1.x only (EGL_BAD_MATCH). */
    EGLContext core = eglCreateContext(dpy, config, EGL_NO_CONTEXT, core_3_2);
    fprintf(stderr, "eglCreateContext(3.2 core): %s, 0x%04x\n", core ? "created" : "refused",
            (unsigned)eglGetError());
    if (core)
        eglDestroyContext(dpy, core);
    E("eglQueryContext(bogus context)", eglQueryContext(dpy, BOGUS, EGL_CONFIG_ID, &value));
    E("eglQueryContext(bad attribute)", eglQueryContext(dpy, ctx, 0x1234, &value));
    E("eglMakeCurrent(bogus context)", eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, BOGUS));
    E("eglMakeCurrent(surface, no context)", eglMakeCurrent(dpy, pbuffer, pbuffer, EGL_NO_CONTEXT));
    E("eglMakeCurrent(draw surface without read)",
      eglMakeCurrent(dpy, pbuffer, EGL_NO_SURFACE, ctx));
    E("eglMakeCurrent(bogus surfaces)", eglMakeCurrent(dpy, BOGUS, BOGUS, ctx));
    E("eglMakeCurrent(bogus display)", eglMakeCurrent(BOGUS, pbuffer, pbuffer, ctx));
    /* Fence syncs (EGL 1.5). */
    E("eglCreateSync(fence, no current context)", eglCreateSync(dpy, EGL_SYNC_FENCE, NULL));
    E("eglMakeCurrent", eglMakeCurrent(dpy, pbuffer, pbuffer, ctx));
    static const EGLAttrib bad_sync_attrib[] = {0x1234, 0, EGL_NONE};
    E("eglCreateSync(bad type)", eglCreateSync(dpy, 0x1234, NULL));
    E("eglCreateSync(bad attribute)", eglCreateSync(dpy, EGL_SYNC_FENCE, bad_sync_attrib));
    EGLSync sync = eglCreateSync(dpy, EGL_SYNC_FENCE, NULL);
    printf("%-64s 0x%04x\n", "eglCreateSync(fence)", (unsigned)eglGetError());
    EGLint waited = eglClientWaitSync(dpy, sync, EGL_SYNC_FLUSH_COMMANDS_BIT, EGL_FOREVER);
    printf("%-64s 0x%04x 0x%04x\n", "eglClientWaitSync", (unsigned)waited, (unsigned)eglGetError());
    EGLAttrib attrib = 0;
    E("eglGetSyncAttrib(EGL_SYNC_STATUS)", eglGetSyncAttrib(dpy, sync, EGL_SYNC_STATUS, &attrib));
    printf("%-64s 0x%04x\n", "sync status after the wait", (unsigned)attrib);
    E("eglGetSyncAttrib(EGL_SYNC_TYPE)", eglGetSyncAttrib(dpy, sync, EGL_SYNC_TYPE, &attrib));
    printf("%-64s 0x%04x\n", "sync type", (unsigned)attrib);
    E("eglGetSyncAttrib(EGL_SYNC_CONDITION)",
      eglGetSyncAttrib(dpy, sync, EGL_SYNC_CONDITION, &attrib));
    printf("%-64s 0x%04x\n", "sync condition", (unsigned)attrib);
    E("eglGetSyncAttrib(bad attribute)", eglGetSyncAttrib(dpy, sync, 0x1234, &attrib));
    E("eglGetSyncAttrib(bogus sync)", eglGetSyncAttrib(dpy, BOGUS, EGL_SYNC_TYPE, &attrib));
    E("eglWaitSync(flags)", eglWaitSync(dpy, sync, 1));
    E("eglWaitSync", eglWaitSync(dpy, sync, 0));
    E("eglClientWaitSync(bogus sync)", eglClientWaitSync(dpy, BOGUS, 0, 0));
    E("eglDestroySync", eglDestroySync(dpy, sync));
    E("eglDestroySync(twice)", eglDestroySync(dpy, sync));
    E("eglSwapBuffers(current pbuffer)", eglSwapBuffers(dpy, pbuffer));
    E("eglSwapInterval(current pbuffer)", eglSwapInterval(dpy, 1));
    E("eglWaitNative(bad engine)", eglWaitNative(0x1234));
    E("eglWaitNative(EGL_CORE_NATIVE_ENGINE)", eglWaitNative(EGL_CORE_NATIVE_ENGINE));
    E("eglGetError after a success", eglWaitClient());

    /* A context current on another thread. */
    thread_ctx = eglCreateContext(dpy, config, EGL_NO_CONTEXT, NULL);
    pthread_t thread;
    pthread_create(&thread, NULL, holder, NULL);
    wait_stage(1);
    printf("%-64s %s\n", "other thread made its context current", stage == 1 ? "yes" : "no");
    E("eglMakeCurrent(context current on another thread)",
      eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, thread_ctx));
    set_stage(2);
    pthread_join(thread, NULL);
    E("eglMakeCurrent(released by the other thread)",
      eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, thread_ctx));
    E("eglMakeCurrent(release)", eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));

    E("eglDestroyContext(bogus context)", eglDestroyContext(dpy, BOGUS));
    E("eglDestroyContext", eglDestroyContext(dpy, ctx));
    E("eglDestroyContext(twice)", eglDestroyContext(dpy, ctx));
    E("eglDestroySurface", eglDestroySurface(dpy, pbuffer));
    E("eglDestroySurface(twice)", eglDestroySurface(dpy, pbuffer));
    E("eglTerminate", eglTerminate(dpy));
    E("eglCreatePbufferSurface(terminated)", eglCreatePbufferSurface(dpy, config, size));
    E("eglMakeCurrent(release, terminated)",
      eglMakeCurrent(dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT));
    E("eglReleaseThread", eglReleaseThread());
    return 0;
}
