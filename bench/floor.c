/* floor: fill-bound and textured, as MuJoCo's floor and most textured scenes
 * draw. 8 overlapping screen-filling quads in perspective (a floor seen from
 * above at a slant), each textured with a 512 x 512 mipmapped RGBA checker
 * repeated 4 x 4, GL_LINEAR_MIPMAP_LINEAR, GL_MODULATE with a smooth vertex
 * colour at alpha 0.8, blended (GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) and depth
 * tested (GL_LEQUAL), drawn back to front so every fragment is written. */
#include "bench.h"

#define LAYERS 8
#define SIZE 512

static void setup(int width, int height)
{
    GLubyte *texels = bench_alloc(SIZE * SIZE * 4);
    GLuint texture;
    int level, size, s, t;

    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.45, 0.45, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);

    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    for (level = 0, size = SIZE; size >= 1; level++, size /= 2) {
        for (t = 0; t < size; t++) {
            for (s = 0; s < size; s++) {
                GLubyte *p = texels + 4 * (t * size + s);
                int check = ((s * 8 / size) ^ (t * 8 / size)) & 1;
                p[0] = (GLubyte)(check ? 51 : 26 + (s * 100) / size);
                p[1] = (GLubyte)(check ? 77 : 38);
                p[2] = (GLubyte)(check ? 102 : 51 + (t * 100) / size);
                p[3] = 255;
            }
        }
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA, size, size, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, texels);
    }
    free(texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);
}

static void draw(void)
{
    int k;
    glBegin(GL_QUADS);
    for (k = 0; k < LAYERS; k++) {
        float y = -1.35f + 0.05f * (float)k;
        float t = (float)k / (float)(LAYERS - 1);
        glColor4f(1.0f, 1.0f - 0.5f * t, 0.5f + 0.5f * t, 0.8f);
        glTexCoord2f(0.0f, 0.0f);
        glVertex3f(-6.0f, y, -1.2f);
        glColor4f(0.8f, 1.0f, 1.0f, 0.8f);
        glTexCoord2f(4.0f, 0.0f);
        glVertex3f(6.0f, y, -1.2f);
        glColor4f(1.0f, 0.9f, 0.7f, 0.8f);
        glTexCoord2f(4.0f, 4.0f);
        glVertex3f(6.0f, y, -14.0f);
        glColor4f(0.7f, 0.8f, 1.0f, 0.8f);
        glTexCoord2f(0.0f, 4.0f);
        glVertex3f(-6.0f, y, -14.0f);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
