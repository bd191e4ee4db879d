/*
 * A typical legacy OSMesa program, compiled (not run) by tests/header_compat.rs against
 * softgl's include/ only, as C89 / C99 / C11 with -Wall -Wextra -Werror (-pedantic) and
 * as C++: the headers must declare everything such code uses, with the usual types.
 * Written in C89 (declarations first, no // comments).
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

#define WIDTH 64
#define HEIGHT 48

static const GLfloat identity[16] = {
    1.0f, 0.0f, 0.0f, 0.0f,
    0.0f, 1.0f, 0.0f, 0.0f,
    0.0f, 0.0f, 1.0f, 0.0f,
    0.0f, 0.0f, 0.0f, 1.0f,
};

/* The lecture's lighting set-up: a spotlight, two-sided lighting, materials. */
static void set_up_lighting(void)
{
    static const GLfloat position[4] = { 0.0f, 2.0f, 2.0f, 1.0f };
    static const GLfloat direction[3] = { 0.0f, -1.0f, -1.0f };
    static const GLfloat white[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const GLint dim[4] = { 0, 0, 0, 1 };
    GLfloat diffuse[4] = { 0.8f, 0.2f, 0.2f, 1.0f };
    GLfloat read_back[4];
    GLint shininess;

    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 30.0f);
    glLighti(GL_LIGHT0, GL_SPOT_EXPONENT, 2);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 1.0f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.1f);
    glLightf(GL_LIGHT0, GL_QUADRATIC_ATTENUATION, 0.01f);
    glLightiv(GL_LIGHT0, GL_AMBIENT, dim);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, white);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    glLightModelf(GL_LIGHT_MODEL_LOCAL_VIEWER, 0.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT, GL_SHININESS, 64.0f);
    glMateriali(GL_BACK, GL_SHININESS, 8);
    glMaterialiv(GL_BACK, GL_EMISSION, dim);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glFrontFace(GL_CCW);
    glGetLightfv(GL_LIGHT0, GL_POSITION, read_back);
    glGetMaterialiv(GL_FRONT, GL_SHININESS, &shininess);
    printf("light at w=%g, shininess %d\n", (double) read_back[3], (int) shininess);
}

static void draw_scene(void)
{
    static const GLfloat red[4] = { 1.0f, 0.0f, 0.0f, 1.0f };
    static const GLdouble green[3] = { 0.0, 1.0, 0.0 };
    static const GLubyte blue[3] = { 0, 0, 255 };
    static const GLshort corner[2] = { -1, -1 };
    GLdouble m[16];
    int i;

    for (i = 0; i < 16; i++)
        m[i] = identity[i];

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(identity);
    glMultMatrixd(m);
    glTranslatef(0.0f, 0.0f, -3.0f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glScaled(1.0, 1.0, 1.0);

    glPushMatrix();
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor4fv(red);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex3f(-1.0f, -1.0f, 0.0f);
    glColor3dv(green);
    glNormal3b(0, 0, 127);
    glVertex3d(1.0, -1.0, 0.0);
    glColor3ubv(blue);
    glTexCoord2f(0.5f, 1.0f);
    glVertex2i(0, 1);
    glEnd();
    glPopMatrix();

    glShadeModel(GL_FLAT);
    glBegin(GL_QUAD_STRIP);
    glColor4ub(255, 255, 255, 255);
    glVertex2sv(corner);
    glVertex2s(1, -1);
    glVertex4f(-1.0f, 0.0f, 0.0f, 1.0f);
    glVertex4d(1.0, 0.0, 0.0, 1.0);
    glEnd();

    glRectf(-0.5f, -0.5f, 0.5f, 0.5f);
}

int main(void)
{
    OSMesaContext ctx;
    OSMESAproc proc;
    GLubyte *buffer;
    const GLubyte *version;
    GLint viewport[4], width = 0, height = 0, format = 0, bytes = 0;
    GLfloat clear[4];
    GLboolean depth_on;
    void *color_buffer = NULL, *depth_buffer = NULL;
    static GLubyte pixels[4 * WIDTH * HEIGHT];
    static const int attribs[] = {
        OSMESA_FORMAT, OSMESA_RGBA,
        OSMESA_DEPTH_BITS, 24,
        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
        0
    };

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (!ctx)
        ctx = OSMesaCreateContextAttribs(attribs, NULL);
    if (!ctx)
        return 1;
    buffer = (GLubyte *) malloc(4 * WIDTH * HEIGHT);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT))
        return 1;
    OSMesaPixelStore(OSMESA_Y_UP, 1);
    OSMesaGetIntegerv(OSMESA_WIDTH, &width);

    version = glGetString(GL_VERSION);
    printf("GL_VERSION %s, OSMesa %d.%d\n", (const char *) version,
           OSMESA_MAJOR_VERSION, OSMESA_MINOR_VERSION);

    glViewport(0, 0, WIDTH, HEIGHT);
    glScissor(0, 0, WIDTH / 2, HEIGHT);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearDepth(1.0);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glHint(GL_PERSPECTIVE_CORRECTION_HINT, GL_NICEST);
    glPointSize(2.0f);
    glLineWidth(1.0f);

    set_up_lighting();
    draw_scene();
    glDisable(GL_LIGHTING);
    glFinish();

    depth_on = glIsEnabled(GL_DEPTH_TEST);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glGetFloatv(GL_COLOR_CLEAR_VALUE, clear);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, pixels);

    if (OSMesaGetColorBuffer(ctx, &width, &height, &format, &color_buffer))
        printf("colour buffer %dx%d format 0x%x\n", (int) width, (int) height,
               (unsigned) format);
    if (OSMesaGetDepthBuffer(ctx, &width, &height, &bytes, &depth_buffer))
        printf("depth buffer %d bytes per value\n", (int) bytes);
    proc = OSMesaGetProcAddress("glBegin");
    printf("depth test %s, viewport %d, glBegin %s, error 0x%x\n",
           depth_on == GL_TRUE ? "on" : "off", (int) viewport[2],
           proc ? "found" : "missing", (unsigned) glGetError());

    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
