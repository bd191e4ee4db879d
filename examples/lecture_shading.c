/* lecture_shading: the lecture's three shading methods side by side on the same
 * coarse sphere lit by one close light: flat (GL_FLAT), Gouraud (GL_SMOOTH) and
 * Phong (GL_PHONG_WIN, softgl's GL_WIN_phong_shading: the normal is interpolated
 * and the lighting equation evaluated at every pixel). On a GL without the
 * extension the third panel falls back to Gouraud.
 *
 *   cc -Iinclude examples/lecture_shading.c -Ltarget/softgl/lib -lOSMesa -lm
 *   LD_LIBRARY_PATH=target/softgl/lib ./a.out shading.pam
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifndef GL_PHONG_WIN
#define GL_PHONG_WIN 0x80EA
#endif

#define PANEL 256
#define W (3 * PANEL)
#define H PANEL

/* A sphere of radius 1 from `n` latitude bands and 2n longitude segments. */
static void sphere(int n)
{
    const double pi = 3.14159265358979323846;
    int i, j;
    for (i = 0; i < n; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= 2 * n; j++) {
            int k;
            for (k = 1; k >= 0; k--) {
                double theta = pi * (i + k) / n, phi = pi * j / n;
                float x = (float)(sin(theta) * cos(phi));
                float y = (float)cos(theta);
                float z = (float)(sin(theta) * sin(phi));
                glNormal3f(x, y, z);
                glVertex3f(x, y, z);
            }
        }
        glEnd();
    }
}

static int has_extension(const char *name)
{
    const char *all = (const char *)glGetString(GL_EXTENSIONS);
    return all && strstr(all, name) != NULL;
}

int main(int argc, char **argv)
{
    GLfloat light_pos[4] = {1.5f, 1.5f, 2.0f, 1.0f};
    GLfloat white[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat m_d[4] = {0.2f, 0.4f, 0.9f, 1.0f};
    GLenum models[3] = {GL_FLAT, GL_SMOOTH, GL_PHONG_WIN};
    unsigned char *buf = (unsigned char *)calloc(W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    FILE *out;
    int panel, y;

    if (argc < 2 || !buf || !ctx || !OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "usage: %s OUTPUT.pam (and a working OSMesa)\n", argv[0]);
        return 1;
    }
    if (!has_extension("GL_WIN_phong_shading"))
        models[2] = GL_SMOOTH;

    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, m_d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMateriali(GL_FRONT, GL_SHININESS, 40);

    for (panel = 0; panel < 3; panel++) {
        glViewport(panel * PANEL, 0, PANEL, PANEL);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glFrustum(-0.5, 0.5, -0.5, 0.5, 1.5, 10.0);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glLightfv(GL_LIGHT0, GL_POSITION, light_pos); /* fixed to the eye */
        glTranslatef(0.0f, 0.0f, -4.0f);
        glShadeModel(models[panel]);
        sphere(8);
    }
    glFinish();

    out = fopen(argv[1], "wb");
    if (!out)
        return 1;
    fprintf(out, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n", W, H);
    for (y = H - 1; y >= 0; y--)
        fwrite(buf + (size_t)y * W * 4, 4, W, out);
    fclose(out);
    OSMesaDestroyContext(ctx);
    free(buf);
    return 0;
}
