/* osmesa_attribs: OSMesaCreateContextAttribs and OSMesaCreateContextExt with every
 * attribute Mesa's takes, and the depth, stencil and accumulation bits each request
 * gets (Mesa's choice of formats: Z24S8 when depth and stencil are both asked for, S8
 * for stencil alone, Z24X8 from 24 bits of depth, Z16 from 16, none below; 16-bit
 * accumulation channels for any accumulation bits). Prints, per request, whether a
 * context came back and, made current on a small buffer, GL_DEPTH_BITS,
 * GL_STENCIL_BITS and GL_ACCUM_RED_BITS, then a clear and a depth-tested triangle read
 * back. Lists Mesa refuses (a negative size, an unknown attribute or format, an
 * unknown profile, version 0) must give NULL here too. Versions and profiles softgl
 * does not provide (above 1.5, core) are not printed: Mesa makes those contexts,
 * softgl answers NULL so the caller can fall back (the `winsys::osmesa` unit tests;
 * SOFTGL_DEBUG=1 prints why). The image is each context's buffer side by side. */
#include "common.h"

#define W 16
#define H 12
#define SLOTS 16

static unsigned char canvas[SLOTS * (W + 2) * H * 4];
static int slot;

static void try_attribs(const char *name, const int *attribs)
{
    static unsigned char buf[W * H * 4];
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
    GLint bits[3] = { -1, -1, -1 };
    unsigned char px[4];

    printf("%s: %s", name, ctx ? "context" : "NULL");
    if (!ctx) {
        printf("\n");
        return;
    }
    memset(buf, 0x5A, sizeof(buf));
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, W, H)) {
        printf(", make current failed\n");
        OSMesaDestroyContext(ctx);
        return;
    }
    glGetIntegerv(GL_DEPTH_BITS, &bits[0]);
    glGetIntegerv(GL_STENCIL_BITS, &bits[1]);
    glGetIntegerv(GL_ACCUM_RED_BITS, &bits[2]);
    printf(", depth %d stencil %d accum %d", bits[0], bits[1], bits[2]);
    glClearColor(0.25f, 0.5f, 0.75f, 1.0f);
    glClearDepth(0.5);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    ct_pixel_projection(0, 0, W, H);
    /* Behind the cleared depth where there is a depth buffer. */
    glColor3f(1.0f, 0.0f, 0.0f);
    glBegin(GL_TRIANGLES);
    glVertex3f(1, 1, -0.2f);
    glVertex3f(15, 1, -0.2f);
    glVertex3f(8, 11, -0.2f);
    glEnd();
    glFinish();
    glReadPixels(8, 4, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    printf(", pixel %d %d %d\n", px[0], px[1], px[2]);
    ct_check(name);
    if (slot < SLOTS)
        ct_blit(canvas, SLOTS * (W + 2), slot++ * (W + 2), 0, buf, W, H, W, OSMESA_RGBA, 1);
    OSMesaDestroyContext(ctx);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    static const struct {
        const char *name;
        int attribs[12];
    } lists[] = {
        { "empty list", { 0 } },
        { "depth 16", { OSMESA_DEPTH_BITS, 16, 0 } },
        { "depth 24", { OSMESA_DEPTH_BITS, 24, 0 } },
        { "depth 32", { OSMESA_DEPTH_BITS, 32, 0 } },
        { "depth 15", { OSMESA_DEPTH_BITS, 15, 0 } },
        { "depth 1", { OSMESA_DEPTH_BITS, 1, 0 } },
        { "stencil 8", { OSMESA_STENCIL_BITS, 8, 0 } },
        { "stencil 1", { OSMESA_STENCIL_BITS, 1, 0 } },
        { "depth 16 stencil 8", { OSMESA_DEPTH_BITS, 16, OSMESA_STENCIL_BITS, 8, 0 } },
        { "depth 32 stencil 4", { OSMESA_DEPTH_BITS, 32, OSMESA_STENCIL_BITS, 4, 0 } },
        { "accum 8", { OSMESA_ACCUM_BITS, 8, 0 } },
        { "accum 64 depth 24", { OSMESA_ACCUM_BITS, 64, OSMESA_DEPTH_BITS, 24, 0 } },
        { "BGRA depth 16", { OSMESA_FORMAT, OSMESA_BGRA, OSMESA_DEPTH_BITS, 16, 0 } },
        { "compat 1.3", { OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                          OSMESA_CONTEXT_MAJOR_VERSION, 1,
                          OSMESA_CONTEXT_MINOR_VERSION, 3, OSMESA_DEPTH_BITS, 16, 0 } },
        { "negative depth", { OSMESA_DEPTH_BITS, -1, 0 } },
        { "negative stencil", { OSMESA_STENCIL_BITS, -8, 0 } },
        { "negative accum", { OSMESA_ACCUM_BITS, -16, 0 } },
        { "unknown attribute", { 0x99, 1, 0 } },
        { "unknown format", { OSMESA_FORMAT, 0x1234, 0 } },
        { "unknown profile", { OSMESA_PROFILE, 0x99, 0 } },
        { "major version 0", { OSMESA_CONTEXT_MAJOR_VERSION, 0, 0 } },
        { "negative minor version", { OSMESA_CONTEXT_MINOR_VERSION, -1, 0 } },
    };
    static const int ext[][3] = { { 16, 0, 0 }, { 24, 0, 16 }, { 0, 8, 0 }, { 8, 8, 0 }, { 31, 0, 0 } };
    unsigned i;

    for (i = 0; i < sizeof(lists) / sizeof(lists[0]); i++)
        try_attribs(lists[i].name, lists[i].attribs);
    for (i = 0; i < sizeof(ext) / sizeof(ext[0]); i++) {
        OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, ext[i][0], ext[i][1], ext[i][2], NULL);
        static unsigned char buf[4 * 4 * 4];
        GLint bits[3] = { -1, -1, -1 };
        if (ctx && OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 4, 4)) {
            glGetIntegerv(GL_DEPTH_BITS, &bits[0]);
            glGetIntegerv(GL_STENCIL_BITS, &bits[1]);
            glGetIntegerv(GL_ACCUM_RED_BITS, &bits[2]);
        }
        printf("Ext(%d, %d, %d): depth %d stencil %d accum %d\n", ext[i][0], ext[i][1],
               ext[i][2], bits[0], bits[1], bits[2]);
        if (ctx)
            OSMesaDestroyContext(ctx);
    }
    ct_write_pam(out, SLOTS * (W + 2), H, canvas, 0);
    return 0;
}
