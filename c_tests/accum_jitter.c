/* accum_jitter: antialiasing by jittering the projection (the classic accpersp/accanti
 * technique): a lit-free scene of overlapping triangles and lines drawn 8 times at sub-pixel
 * offsets and accumulated with weight 1/8, depth-tested each pass; then a contexts without
 * an accumulation buffer: glAccum is GL_INVALID_OPERATION and the bits are 0. */
#include "common.h"

#define W 128
#define H 96

static void scene(void)
{
    glBegin(GL_TRIANGLES);
    glColor3f(0.9f, 0.2f, 0.1f);
    glVertex3f(10, 10, 0.2f); glVertex3f(110, 30, 0.2f); glVertex3f(40, 85, 0.2f);
    glColor3f(0.1f, 0.8f, 0.3f);
    glVertex3f(60, 5, -0.5f); glVertex3f(120, 80, 0.5f); glVertex3f(20, 60, 0.0f);
    glEnd();
    glBegin(GL_LINES);
    glColor3f(1, 1, 1);
    glVertex2f(5, 90); glVertex2f(123, 50);
    glEnd();
}

int main(int argc, char **argv)
{
    static const float jitter[8][2] = {
        {-0.334818f, 0.435331f}, {0.286438f, -0.393495f}, {0.459462f, 0.141540f},
        {-0.414498f, -0.192829f}, {-0.183790f, 0.082102f}, {-0.079263f, -0.317383f},
        {0.102254f, 0.299133f}, {0.164216f, -0.054399f}};
    GLint bits;
    int i;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    ct_window win = ct_bind(ctx, OSMESA_RGBA, W, H);

    glEnable(GL_DEPTH_TEST);
    glClearColor(0.05f, 0.05f, 0.2f, 1);
    glClearAccum(0, 0, 0, 0);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < 8; i++) {
        glViewport(0, 0, W, H);
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        glOrtho(-jitter[i][0], W - jitter[i][0], -jitter[i][1], H - jitter[i][1], -1, 1);
        glMatrixMode(GL_MODELVIEW);
        glLoadIdentity();
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        glAccum(GL_ACCUM, 1.0f / 8.0f);
    }
    glAccum(GL_RETURN, 1.0f);
    ct_check("jitter");
    ct_finish(&win, ct_path(argc, argv));

    /* No accumulation buffer. */
    win = ct_bind(OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL), OSMESA_RGBA, 8, 8);
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits);
    printf("no-accum bits: %d\n", bits);
    glAccum(GL_ACCUM, 1.0f);
    ct_check("glAccum without buffer");
    glClear(GL_ACCUM_BUFFER_BIT);
    ct_check("glClear(GL_ACCUM_BUFFER_BIT) without buffer");
    ct_close(&win);
    return 0;
}
