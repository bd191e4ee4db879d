/* mesh_coverage: watertight meshes drawn with a random flat colour per
 * triangle while the stencil buffer counts hits (GL_INCR): a jittered grid,
 * a fan whose centre is a pixel centre, and a grid with vertices on pixel
 * centres (edges through centres). The GL spec requires every pixel inside a
 * mesh to be hit exactly once; the hit histogram of each region is printed. */
#include "common.h"

#define N 14
#define M 10

static unsigned seed = 2024u;

static void random_colour(void)
{
    glColor3f(0.2f + 0.8f * ct_randf(&seed), 0.2f + 0.8f * ct_randf(&seed),
              0.2f + 0.8f * ct_randf(&seed));
}

/* A grid of N x M cells over [x0, x0 + N*10) x [y0, y0 + M*10); interior
 * vertices moved by up to +-jitter (small enough that no triangle folds). */
static void grid(float x0, float y0, float jitter)
{
    static float px[N + 1][M + 1], py[N + 1][M + 1];
    int i, j;
    for (i = 0; i <= N; i++) {
        for (j = 0; j <= M; j++) {
            int inner = i > 0 && i < N && j > 0 && j < M;
            px[i][j] = x0 + i * 10.0f + (inner ? ct_rand_range(&seed, -jitter, jitter) : 0.0f);
            py[i][j] = y0 + j * 10.0f + (inner ? ct_rand_range(&seed, -jitter, jitter) : 0.0f);
        }
    }
    glBegin(GL_TRIANGLES);
    for (i = 0; i < N; i++) {
        for (j = 0; j < M; j++) {
            /* Corners a b c d counter-clockwise; split along a-c or b-d. */
            int ci[4] = { i, i + 1, i + 1, i }, cj[4] = { j, j, j + 1, j + 1 };
            static const int split[2][6] = { { 0, 1, 2, 0, 2, 3 }, { 0, 1, 3, 1, 2, 3 } };
            const int *t = split[ct_rand(&seed) & 1];
            int k;
            for (k = 0; k < 6; k++) {
                if (k % 3 == 0)
                    random_colour();
                glVertex2f(px[ci[t[k]]][cj[t[k]]], py[ci[t[k]]][cj[t[k]]]);
            }
        }
    }
    glEnd();
}

/* Fan around (cx, cy) whose rim runs along the square [x0,x1] x [y0,y1]. */
static void pinwheel(float cx, float cy, float x0, float y0, float x1, float y1)
{
    int k;
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (k = 0; k <= 64; k++) {
        int side = (k % 64) / 16;
        float t = (k % 16) / 16.0f;
        float x = side == 0 ? x0 + t * (x1 - x0) : side == 1 ? x1 : side == 2 ? x1 - t * (x1 - x0) : x0;
        float y = side == 0 ? y0 : side == 1 ? y0 + t * (y1 - y0) : side == 2 ? y1 : y1 - t * (y1 - y0);
        random_colour();
        glVertex2f(x, y);
    }
    glEnd();
}

static void histogram(const char *label, int x, int y, int w, int h)
{
    unsigned char *s = (unsigned char *)malloc((size_t)w * (size_t)h);
    int counts[4] = { 0, 0, 0, 0 };
    int i;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, w, h, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, s);
    for (i = 0; i < w * h; i++)
        counts[s[i] > 3 ? 3 : s[i]]++;
    printf("%s (%dx%d at %d,%d): hit 0x %d, 1x %d, 2x %d, 3+x %d\n", label, w, h, x, y,
           counts[0], counts[1], counts[2], counts[3]);
    free(s);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);
    glShadeModel(GL_FLAT);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);

    grid(10.0f, 10.0f, 2.0f);
    grid(10.0f, 125.5f, 0.0f);
    grid(170.5f, 125.5f, 2.0f);
    pinwheel(240.5f, 60.5f, 170.0f, 10.0f, 310.0f, 110.0f);

    histogram("jittered grid", 10, 10, N * 10, M * 10);
    histogram("grid on pixel centres", 10, 125, N * 10, M * 10);
    histogram("jittered grid on centres", 170, 125, N * 10, M * 10);
    histogram("pinwheel", 170, 10, 140, 100);
    histogram("whole window", 0, 0, 320, 240);
    glDisable(GL_STENCIL_TEST);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
