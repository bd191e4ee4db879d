/* x11_scene.h - what the EGL programs on X drawables share: a depth-tested,
 * smooth-shaded scene of triangles, a quad strip and a line loop, and a drawable's
 * pixels written as a PAM. */
#ifndef X11_SCENE_H
#define X11_SCENE_H

#include <GL/gl.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <stdio.h>

static void draw_scene(int width, int height, float angle)
{
    glViewport(0, 0, width, height);
    glClearColor(0.1f, 0.15f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -0.75, 0.75, 1.5, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 1.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(-1.5f, -1.0f, -0.8f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f(1.5f, -1.0f, 0.8f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f(0.0f, 1.3f, 0.0f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(-1.5f, 0.8f, 0.9f);
    glColor3f(0.0f, 1.0f, 1.0f); glVertex3f(1.4f, 0.9f, -0.9f);
    glColor3f(1.0f, 0.0f, 1.0f); glVertex3f(0.2f, -1.4f, 0.1f);
    glEnd();
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= 8; i++) {
        float x = -2.0f + 0.5f * (float)i;
        glColor3f(0.2f + 0.1f * (float)i, 0.5f, 0.9f - 0.1f * (float)i);
        glVertex3f(x, -1.2f, -2.0f);
        glColor3f(0.9f, 0.3f + 0.07f * (float)i, 0.2f);
        glVertex3f(x, -1.2f, 2.0f);
    }
    glEnd();
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_LINE_LOOP);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(-1.0f, -1.0f, 1.0f);
    glColor3f(0.5f, 0.5f, 0.5f); glVertex3f(1.0f, -1.0f, 1.0f);
    glColor3f(1.0f, 0.5f, 0.0f); glVertex3f(1.0f, 1.0f, 1.0f);
    glEnd();
}

/* A drawable's pixels (XGetImage) as an RGBA PAM, top row first. */
static int write_drawable(Display *dpy, Drawable d, int width, int height, const char *path)
{
    XImage *image = XGetImage(dpy, d, 0, 0, (unsigned)width, (unsigned)height, AllPlanes,
                              ZPixmap);
    if (!image)
        return 0;
    FILE *f = fopen(path, "wb");
    if (!f) {
        XDestroyImage(image);
        return 0;
    }
    fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
            width, height);
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            unsigned long p = XGetPixel(image, x, y);
            unsigned char px[4] = {(unsigned char)((p & image->red_mask) >> 16),
                                   (unsigned char)((p & image->green_mask) >> 8),
                                   (unsigned char)(p & image->blue_mask), 255};
            fwrite(px, 1, 4, f);
        }
    fclose(f);
    XDestroyImage(image);
    return 1;
}

#endif
