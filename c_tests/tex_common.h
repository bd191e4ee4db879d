/*
 * tex_common.h - texture images shared by the tex_* scenes.
 */
#ifndef CT_TEX_COMMON_H
#define CT_TEX_COMMON_H

#include "common.h"

/* A w x h RGBA checkerboard of cells x cells squares: two colours, plus a
 * gradient so neighbouring texels differ (linear filtering shows). */
static inline void tex_checker(unsigned char *px, int w, int h, int cells)
{
    int i, j;
    for (j = 0; j < h; j++) {
        for (i = 0; i < w; i++) {
            unsigned char *p = px + 4 * (j * w + i);
            int on = ((i * cells / w) + (j * cells / h)) & 1;
            p[0] = on ? 230 : (unsigned char)(20 + i * 200 / w);
            p[1] = on ? (unsigned char)(40 + j * 180 / h) : 30;
            p[2] = on ? 60 : 210;
            p[3] = (unsigned char)(255 - (i + j) * 100 / (w + h));
        }
    }
}

/* Uploads a checkerboard as the bound GL_TEXTURE_2D's level 0. */
static inline void tex_upload_checker(int w, int h, int cells)
{
    unsigned char *px = (unsigned char *)malloc((size_t)w * h * 4);
    if (!px)
        ct_die("out of memory");
    tex_checker(px, w, h, cells);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 px);
    free(px);
}

/* Uploads a full mipmap chain whose levels have distinct tints, so the level
 * chosen for each pixel shows. */
static inline void tex_upload_mipmaps(int size)
{
    int level = 0, w = size;
    unsigned char *px = (unsigned char *)malloc((size_t)size * size * 4);
    if (!px)
        ct_die("out of memory");
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    while (w >= 1) {
        int i;
        tex_checker(px, w, w, w >= 8 ? 8 : w);
        for (i = 0; i < w * w; i++) {
            px[4 * i + (level % 3)] = (unsigned char)(px[4 * i + (level % 3)] / 2 + 100);
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, w, w, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, px);
        w /= 2;
        level++;
    }
    free(px);
}

/* A quad from (x0,y0) to (x1,y1) at depth z with texture coordinates s0..s1,
 * t0..t1. */
static inline void tex_quad(float x0, float y0, float x1, float y1, float z,
                            float s0, float t0, float s1, float t1)
{
    glBegin(GL_QUADS);
    glTexCoord2f(s0, t0);
    glVertex3f(x0, y0, z);
    glTexCoord2f(s1, t0);
    glVertex3f(x1, y0, z);
    glTexCoord2f(s1, t1);
    glVertex3f(x1, y1, z);
    glTexCoord2f(s0, t1);
    glVertex3f(x0, y1, z);
    glEnd();
}

#endif
