/* egl_common.h - what egl_tests' programs share. */
#ifndef EGL_COMMON_H
#define EGL_COMMON_H

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <string.h>

/* The first pbuffer / desktop GL config eglChooseConfig gives with exactly RGBA 8888,
 * `depth` depth bits, `stencil` stencil bits and no samples (Mesa also offers 10-bit
 * and multisampled configs, which sort before or beside these); NULL when none. */
static inline EGLConfig egl_rgba8_config(EGLDisplay dpy, EGLint depth, EGLint stencil)
{
    static const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                     EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig configs[128];
    EGLint n = 0;
    if (!eglChooseConfig(dpy, attribs, configs, 128, &n))
        return NULL;
    for (EGLint i = 0; i < n; i++) {
        const EGLint names[7] = {EGL_RED_SIZE,   EGL_GREEN_SIZE,   EGL_BLUE_SIZE, EGL_ALPHA_SIZE,
                                 EGL_DEPTH_SIZE, EGL_STENCIL_SIZE, EGL_SAMPLES};
        const EGLint want[7] = {8, 8, 8, 8, depth, stencil, 0};
        int match = 1;
        for (int k = 0; k < 7 && match; k++) {
            EGLint v = -1;
            eglGetConfigAttrib(dpy, configs[i], names[k], &v);
            match = v == want[k];
        }
        if (match)
            return configs[i];
    }
    return NULL;
}

/* The device platform's device (EGL_EXT_device_enumeration): the first eglQueryDevicesEXT
 * lists, or the software one (EGL_MESA_device_software) where Mesa lists hardware devices
 * too; NULL when none is listed, the functions are missing or a device's EGL_EXTENSIONS
 * string cannot be had. *count: how many were listed (0 when eglQueryDevicesEXT failed). */
static inline EGLDeviceEXT egl_software_device(EGLint *count)
{
    PFNEGLQUERYDEVICESEXTPROC query_devices =
        (PFNEGLQUERYDEVICESEXTPROC)eglGetProcAddress("eglQueryDevicesEXT");
    PFNEGLQUERYDEVICESTRINGEXTPROC query_device_string =
        (PFNEGLQUERYDEVICESTRINGEXTPROC)eglGetProcAddress("eglQueryDeviceStringEXT");
    EGLDeviceEXT devices[8];
    *count = 0;
    if (!query_devices || !query_device_string || !query_devices(8, devices, count))
        return NULL;
    EGLDeviceEXT chosen = *count > 0 ? devices[0] : NULL;
    for (EGLint i = 0; i < *count; i++) {
        const char *ext = query_device_string(devices[i], EGL_EXTENSIONS);
        if (!ext)
            return NULL;
        if (strstr(ext, "EGL_MESA_device_software"))
            chosen = devices[i];
    }
    return chosen;
}

#endif
