/* A GLFW 3.3 program (cc glfw_scene.c -lglfw -lOpenGL -lX11): a 160x120 window with a
 * depth buffer, its context made by GLX (GLFW's default on X11) or by EGL
 * (GLFW_CONTEXT_CREATION_API = GLFW_EGL_CONTEXT_API), the scene of x11_scene.h drawn
 * twice and shown with glfwSwapBuffers, then the window's pixels read back with
 * XGetImage through GLFW's native access (glfwGetX11Display, glfwGetX11Window).
 *
 * Usage: glfw_scene glx|egl OUT.pam
 * stdout: values both implementations must agree on; stderr: the renderer and GLFW's
 * errors. Exit status 0 when every step worked. */
#include <GLFW/glfw3.h>
#include <stdio.h>
#include <string.h>

#define W 160
#define H 120

#include "x11_scene.h"

/* GLFW's native access (glfw3native.h's, which with GLFW_EXPOSE_NATIVE_X11 also needs
 * the XRandR headers: declared here instead). */
Display *glfwGetX11Display(void);
Window glfwGetX11Window(GLFWwindow *window);

static void report(int code, const char *text)
{
    fprintf(stderr, "GLFW error 0x%x: %s\n", (unsigned)code, text);
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: glfw_scene glx|egl OUT.pam\n");
        return 2;
    }
    int egl = strcmp(argv[1], "egl") == 0;
    setvbuf(stdout, NULL, _IONBF, 0);
    glfwSetErrorCallback(report);
    if (!glfwInit())
        return 2;
    glfwWindowHint(GLFW_CONTEXT_CREATION_API,
                   egl ? GLFW_EGL_CONTEXT_API : GLFW_NATIVE_CONTEXT_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    glfwWindowHint(GLFW_DEPTH_BITS, 24);
    GLFWwindow *window = glfwCreateWindow(W, H, "softgl glfw", NULL, NULL);
    if (!window) {
        printf("FAILED: glfwCreateWindow\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    fprintf(stderr, "GL_RENDERER: %s\n", (const char *)glGetString(GL_RENDERER));
    int api = glfwGetWindowAttrib(window, GLFW_CONTEXT_CREATION_API);
    printf("context creation API: %s\n", api == GLFW_EGL_CONTEXT_API ? "EGL" : "native");
    int width = 0, height = 0;
    glfwGetFramebufferSize(window, &width, &height);
    GLint depth_bits = 0;
    glGetIntegerv(GL_DEPTH_BITS, &depth_bits);
    printf("framebuffer %dx%d, depth bits %d\n", width, height, depth_bits);
    glfwSwapInterval(0);

    draw_scene(width, height, 20.0f);
    glfwSwapBuffers(window);
    draw_scene(width, height, -30.0f);
    GLubyte centre[4] = {0};
    glReadPixels(width / 2, height / 2, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, centre);
    printf("glReadPixels centre: %d %d %d\n", centre[0], centre[1], centre[2]);
    glfwSwapBuffers(window);
    glFinish();
    Display *x = glfwGetX11Display();
    XSync(x, False);
    int written = write_drawable(x, glfwGetX11Window(window), width, height, argv[2]);
    if (!written)
        printf("FAILED: XGetImage of the window\n");
    printf("GL error: 0x%04x\n", (unsigned)glGetError());
    glfwDestroyWindow(window);
    glfwTerminate();
    return written ? 0 : 1;
}
