/* point_sprite_scissor: point sprites (ARB_point_sprite) cut by scissor rectangles.
 * llvmpipe clips a sprite's edges to the scissor rectangle and then applies the
 * bottom-left rule to the clipped bottom edge, so the row just below the rectangle
 * is drawn too where its rasterizer looks (the tile of the last row, or the 16x16
 * block of a small sprite). Six rectangles whose bottom edges fall at different
 * places in llvmpipe's 64x64 tiles and 4x4 stamps, each with random sprites of
 * sizes 1 to 24 around its edges, untextured and textured (coordinates replaced).
 * Attenuated sprites in viewports smaller than the buffer, which clip them too. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 256
#define H 256

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    /* Bottom rows of the rectangles in llvmpipe's y-down window. */
    static const int bottoms[6] = {63, 64, 70, 77, 79, 126};
    static unsigned char texels[8 * 8 * 4];
    unsigned seed = 4242;
    GLuint tex;
    int k, i;

    for (i = 0; i < 8 * 8; i++) {
        texels[4 * i + 0] = (unsigned char)(60 + (i % 8) * 24);
        texels[4 * i + 1] = (unsigned char)(60 + (i / 8) * 24);
        texels[4 * i + 2] = (unsigned char)(((i % 8) ^ (i / 8)) & 1 ? 255 : 20);
        texels[4 * i + 3] = 255;
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_POINT_SPRITE_ARB, GL_COORD_REPLACE_ARB, GL_TRUE);

    glClearColor(0.1f, 0.1f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_ortho(W, H);
    glEnable(GL_POINT_SPRITE_ARB);
    glEnable(GL_SCISSOR_TEST);
    for (k = 0; k < 6; k++) {
        int gl_bottom = H - 1 - bottoms[k];
        int x0 = 4 + 42 * k;
        int pass;
        for (pass = 0; pass < 2; pass++) {
            /* Untextured sprites on the left half, textured on the right. */
            int left = x0 + pass * 19;
            glScissor(left, gl_bottom, 18, 30 + 7 * k);
            if (pass)
                glEnable(GL_TEXTURE_2D);
            for (i = 0; i < 30; i++) {
                float size = 1.0f + (float)(ct_rand(&seed) % 24) + (i % 3) * 0.5f;
                float x = (float)left + ct_rand_range(&seed, -4.0f, 22.0f);
                float y = (float)gl_bottom + ct_rand_range(&seed, -14.0f, 8.0f);
                if (i % 5 == 0) {
                    x = (float)((int)x) + 0.5f * (float)(i % 2);
                    y = (float)((int)y) + 0.5f * (float)(i % 4 == 0);
                }
                glPointSize(size);
                glBegin(GL_POINTS);
                glColor3f(ct_randf(&seed), 0.5f + ct_randf(&seed) / 2, ct_randf(&seed));
                glVertex2f(x, y);
                glEnd();
            }
            glDisable(GL_TEXTURE_2D);
        }
    }
    glDisable(GL_SCISSOR_TEST);

    /* With distance attenuation (sizes per vertex) llvmpipe also clips sprites to the
     * viewport, its bottom edge as the scissor rectangle's. */
    {
        GLfloat quadratic[3] = {0.2f, 0.0f, 0.05f};
        static const int vp[3][4] = {{10, 10, 70, 60}, {100, 21, 61, 50}, {180, 8, 64, 80}};
        glPointParameterfv(GL_POINT_DISTANCE_ATTENUATION, quadratic);
        glPointSize(30.0f);
        for (k = 0; k < 3; k++) {
            glViewport(vp[k][0], vp[k][1], vp[k][2], vp[k][3]);
            glMatrixMode(GL_PROJECTION);
            glLoadIdentity();
            glFrustum(-1, 1, -1, 1, 1, 10);
            glMatrixMode(GL_MODELVIEW);
            glLoadIdentity();
            if (k == 2) {
                glEnable(GL_SCISSOR_TEST);
                glScissor(170, 20, 60, 100);
            }
            if (k == 1)
                glEnable(GL_TEXTURE_2D);
            glBegin(GL_POINTS);
            for (i = 0; i < 24; i++) {
                float z = -1.2f - ct_randf(&seed) * 4.0f;
                float sx = ct_rand_range(&seed, -0.98f, 0.98f);
                float sy = ct_rand_range(&seed, -0.98f, 0.98f);
                glColor3f(ct_randf(&seed), 0.6f, 0.3f + ct_randf(&seed) * 0.7f);
                glVertex3f(sx * -z, sy * -z, z);
            }
            glEnd();
            glDisable(GL_TEXTURE_2D);
            glDisable(GL_SCISSOR_TEST);
        }
    }
    ct_finish(&win, out);
    return 0;
}
