/* occlusion_query: GL 1.5 occlusion queries (ARB_occlusion_query). The samples
 * (fragments: no multisampling) that pass the fragment tests, counted for
 * triangles (small batches queued together, and one batch big enough to be
 * drawn on several threads), quads, polygons, lines (wide, stippled), points
 * (wide), unfilled polygons, glBitmap, glDrawPixels (colour, depth, stencil),
 * glCopyPixels, under the depth, stencil, alpha and scissor tests and the
 * colour and depth masks; clears count nothing. Queries waited on with
 * GL_QUERY_RESULT_AVAILABLE, two queries ended before either is read, a
 * query deleted while active or before its result is read, glBeginQuery /
 * glEndQuery compiled into a display list, and every error in order. The
 * image: what the counted draws drew. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

#define W 256
#define H 256

static GLuint query;

static void begin(void)
{
    glBeginQuery(GL_SAMPLES_PASSED, query);
}

/* Ends the query and prints its result. */
static void end(const char *what)
{
    GLuint result = 12345;
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &result);
    printf("%s: %u\n", what, result);
}

static void rect(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

/* A disc of `n` thin triangles (each its own glBegin/glEnd: queued together). */
static void disc(float cx, float cy, float r, int n, float z)
{
    int i;
    for (i = 0; i < n; i++) {
        float a0 = 6.2831853f * i / n, a1 = 6.2831853f * (i + 1) / n;
        glBegin(GL_TRIANGLES);
        glColor3f(0.5f + 0.5f * cosf(a0), 0.5f + 0.5f * sinf(a0), 0.6f);
        glVertex3f(cx, cy, z);
        glVertex3f(cx + r * cosf(a0), cy + r * sinf(a0), z);
        glVertex3f(cx + r * cosf(a1), cy + r * sinf(a1), z);
        glEnd();
    }
}

static void error_cases(void)
{
    GLuint names[3] = {0, 0, 0}, zero_and_unused[2] = {0, 4000}, u = 77;
    GLint v = -7;

    glGenQueries(-1, names);
    ct_errors("glGenQueries(-1)");
    glGenQueries(3, names);
    printf("names %u %u %u\n", names[0], names[1], names[2]);
    printf("glIsQuery: generated %d, 0 %d, unused %d\n", glIsQuery(names[0]),
           glIsQuery(0), glIsQuery(999));
    glGetQueryObjectuiv(names[0], GL_QUERY_RESULT, &u);
    ct_errors("result of a query never begun");
    glGetQueryObjectuiv(0, GL_QUERY_RESULT, &u);
    ct_errors("result of name 0");
    glGetQueryObjectuiv(999, GL_QUERY_RESULT_AVAILABLE, &u);
    ct_errors("availability of an unused name");
    printf("u %u\n", u);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    printf("counter bits %d\n", v);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("current %d\n", v);
    v = -7;
    glGetQueryiv(GL_TEXTURE_2D, GL_CURRENT_QUERY, &v);
    ct_errors("glGetQueryiv(GL_TEXTURE_2D)");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_RESULT, &v);
    ct_errors("glGetQueryiv(GL_QUERY_RESULT)");
    printf("v %d\n", v);
    glBeginQuery(GL_TEXTURE_2D, names[0]);
    ct_errors("glBeginQuery(GL_TEXTURE_2D)");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    ct_errors("glBeginQuery(0)");
    glEndQuery(GL_SAMPLES_PASSED);
    ct_errors("glEndQuery with none active");
    glBeginQuery(GL_SAMPLES_PASSED, 50);
    ct_errors("glBeginQuery of a name not generated");
    printf("glIsQuery(50) %d\n", glIsQuery(50));
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("current %d\n", v);
    glBeginQuery(GL_SAMPLES_PASSED, names[0]);
    ct_errors("glBeginQuery while one is active");
    glBeginQuery(GL_SAMPLES_PASSED, 50);
    ct_errors("glBeginQuery of the active query");
    glBeginQuery(GL_SAMPLES_PASSED, 0);
    ct_errors("glBeginQuery(0) while one is active");
    glGetQueryObjectuiv(50, GL_QUERY_RESULT, &u);
    ct_errors("result of the active query");
    glGetQueryObjectuiv(50, GL_QUERY_RESULT_AVAILABLE, &u);
    ct_errors("availability of the active query");
    glEndQuery(GL_TEXTURE_2D);
    ct_errors("glEndQuery(GL_TEXTURE_2D)");
    rect(0, 0, 4, 4, 0);
    glBegin(GL_TRIANGLES);
    glEndQuery(GL_SAMPLES_PASSED);
    glEnd();
    ct_errors("glEndQuery inside glBegin");
    glEndQuery(GL_SAMPLES_PASSED);
    ct_errors("glEndQuery");
    glEndQuery(GL_SAMPLES_PASSED);
    ct_errors("glEndQuery again");
    glGetQueryObjectuiv(50, GL_QUERY_RESULT, &u);
    printf("query 50: %u\n", u);
    glGetQueryObjectiv(50, GL_QUERY_RESULT_AVAILABLE, &v);
    printf("query 50 available %d\n", v);
    glGetQueryObjectiv(50, GL_CURRENT_QUERY, &v);
    ct_errors("glGetQueryObjectiv(GL_CURRENT_QUERY)");
    glGetQueryObjectiv(0, GL_CURRENT_QUERY, &v);
    ct_errors("glGetQueryObjectiv(0, GL_CURRENT_QUERY)");

    glBegin(GL_TRIANGLES);
    glBeginQuery(GL_SAMPLES_PASSED, names[1]);
    glEnd();
    ct_errors("glBeginQuery inside glBegin");
    glBegin(GL_TRIANGLES);
    glGenQueries(1, &u);
    glEnd();
    ct_errors("glGenQueries inside glBegin");
    glBegin(GL_TRIANGLES);
    v = glIsQuery(50);
    glEnd();
    ct_errors("glIsQuery inside glBegin");
    printf("glIsQuery inside glBegin %d\n", v);
    glBegin(GL_TRIANGLES);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &v);
    glEnd();
    ct_errors("glGetQueryiv inside glBegin");
    glBegin(GL_TRIANGLES);
    glGetQueryObjectuiv(50, GL_QUERY_RESULT, &u);
    glEnd();
    ct_errors("glGetQueryObjectuiv inside glBegin");
    glBegin(GL_TRIANGLES);
    glDeleteQueries(1, &names[2]);
    glEnd();
    ct_errors("glDeleteQueries inside glBegin");
    glDeleteQueries(-1, names);
    ct_errors("glDeleteQueries(-1)");

    /* Deleting the active query ends it, without an error. */
    glBeginQuery(GL_SAMPLES_PASSED, names[1]);
    rect(0, 0, 4, 4, 0);
    glDeleteQueries(1, &names[1]);
    ct_errors("glDeleteQueries of the active query");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("current after deleting it %d\n", v);
    glEndQuery(GL_SAMPLES_PASSED);
    ct_errors("glEndQuery after deleting it");
    printf("glIsQuery of the deleted query %d\n", glIsQuery(names[1]));
    glDeleteQueries(2, zero_and_unused);
    ct_errors("glDeleteQueries of 0 and an unused name");
    /* A deleted query's result, not read before. */
    glBeginQuery(GL_SAMPLES_PASSED, names[2]);
    rect(0, 0, 4, 4, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    glDeleteQueries(1, &names[2]);
    glGetQueryObjectuiv(names[2], GL_QUERY_RESULT, &u);
    ct_errors("result of a query deleted after glEndQuery");
    glGenQueries(2, names);
    printf("next names %u %u\n", names[0], names[1]);
}

static void display_lists(void)
{
    GLuint list = glGenLists(2), u = 0;
    GLint v = -1;

    glNewList(list, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    rect(200, 200, 210, 210, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    ct_errors("compiling glBeginQuery / glEndQuery");
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &v);
    printf("current after compiling %d\n", v);
    glCallList(list);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &u);
    printf("list's query: %u\n", u);

    glNewList(list + 1, GL_COMPILE);
    glBeginQuery(GL_TEXTURE_2D, query);
    glEndQuery(GL_TEXTURE_2D);
    glEndList();
    ct_errors("compiling glBeginQuery(GL_TEXTURE_2D)");
    glCallList(list + 1);
    ct_errors("calling it");

    /* A list that ends the query begun outside it. */
    glNewList(list + 1, GL_COMPILE);
    rect(212, 200, 222, 210, 0);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    begin();
    rect(224, 200, 230, 210, 0);
    glCallList(list + 1);
    ct_errors("glEndQuery from a list");
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &u);
    printf("query ended by a list: %u\n", u);
    glDeleteLists(list, 2);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    static GLubyte image[64 * 64 * 4], bits[32 * 4];
    static GLfloat depths[16 * 16];
    GLuint other, u;
    GLint available;
    int i;

    ct_pixel_projection(0, 0, W, H);
    glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    error_cases();
    glGenQueries(1, &query);
    glGenQueries(1, &other);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    begin();
    end("nothing drawn");
    begin();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    end("glClear");

    /* Triangles queued together, no depth test. */
    begin();
    disc(40, 40, 30, 64, 0.0f);
    end("disc of 64 triangles");
    /* The same again with the depth test: equal depth fails GL_LESS... */
    glEnable(GL_DEPTH_TEST);
    begin();
    disc(40, 40, 30, 64, 0.0f);
    end("the disc behind itself (GL_LESS)");
    /* ... and passes GL_LEQUAL. */
    glDepthFunc(GL_LEQUAL);
    begin();
    disc(40, 40, 30, 64, 0.0f);
    end("the disc on itself (GL_LEQUAL)");
    glDepthFunc(GL_LESS);
    /* A quad half in front of the disc, half behind. */
    glColor3f(0.9f, 0.3f, 0.2f);
    begin();
    rect(30, 10, 90, 70, 0.5f);
    rect(50, 20, 60, 60, -0.5f);
    end("quads behind and in front");
    /* Masks change nothing: the count is of fragments passing the tests. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    begin();
    rect(0, 0, 100, 100, -0.9f);
    end("colour and depth masked");
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glDisable(GL_DEPTH_TEST);

    /* A batch big enough to be drawn on every thread, with the depth test. */
    glEnable(GL_DEPTH_TEST);
    begin();
    {
        unsigned seed = 7u;
        glBegin(GL_TRIANGLES);
        for (i = 0; i < 3 * 12000; i++) {
            if (i % 3 == 0)
                glColor3f(ct_randf(&seed), ct_randf(&seed), ct_randf(&seed));
            glVertex3f(ct_rand_range(&seed, 100.0f, 250.0f),
                       ct_rand_range(&seed, 100.0f, 250.0f),
                       ct_rand_range(&seed, -0.9f, 0.9f));
        }
        glEnd();
    }
    end("12000 random triangles");
    glDisable(GL_DEPTH_TEST);

    /* Alpha test, scissor, stencil. */
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_GREATER, 0.5f);
    begin();
    glBegin(GL_QUADS);
    glColor4f(0.2f, 0.8f, 0.2f, 0.0f);
    glVertex2f(100, 10);
    glVertex2f(160, 10);
    glColor4f(0.2f, 0.8f, 0.2f, 1.0f);
    glVertex2f(160, 40);
    glVertex2f(100, 40);
    glEnd();
    end("alpha-tested gradient");
    glDisable(GL_ALPHA_TEST);
    glEnable(GL_SCISSOR_TEST);
    glScissor(165, 10, 13, 9);
    glColor3f(0.3f, 0.3f, 0.9f);
    begin();
    rect(160, 5, 200, 40, 0);
    end("scissored quad");
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    begin();
    glBegin(GL_TRIANGLES);
    glVertex2f(205, 5);
    glVertex2f(250, 5);
    glVertex2f(205, 45);
    glEnd();
    end("stencil written");
    glStencilFunc(GL_EQUAL, 1, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(0.9f, 0.9f, 0.2f);
    begin();
    rect(200, 0, 250, 50, 0);
    end("stencil tested");
    glDisable(GL_STENCIL_TEST);

    /* Polygons, lines, points. */
    glColor3f(0.8f, 0.5f, 0.9f);
    begin();
    glBegin(GL_POLYGON);
    for (i = 0; i < 7; i++)
        glVertex2f(40 + 25 * cosf(i * 0.8975979f), 110 + 25 * sinf(i * 0.8975979f));
    glEnd();
    end("heptagon");
    begin();
    glBegin(GL_LINES);
    glVertex2f(5.5f, 140.5f);
    glVertex2f(95.5f, 150.5f);
    glVertex2f(5.5f, 145.5f);
    glVertex2f(5.5f, 175.5f);
    glEnd();
    end("lines");
    glLineWidth(3.0f);
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(2, 0x33FF);
    begin();
    glBegin(GL_LINE_STRIP);
    glVertex2f(10, 160);
    glVertex2f(60, 185);
    glVertex2f(95, 160);
    glEnd();
    end("wide stippled line strip");
    glDisable(GL_LINE_STIPPLE);
    glLineWidth(1.0f);
    begin();
    glBegin(GL_POINTS);
    for (i = 0; i < 20; i++)
        glVertex2f(10.5f + 4 * i, 195.5f);
    glEnd();
    end("points");
    glPointSize(4.0f);
    begin();
    glBegin(GL_POINTS);
    for (i = 0; i < 10; i++)
        glVertex2f(10.0f + 8 * i, 205.0f);
    glEnd();
    end("wide points");
    glPointSize(1.0f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    begin();
    rect(10, 215, 50, 245, 0);
    end("quad as lines");
    glPolygonMode(GL_FRONT_AND_BACK, GL_POINT);
    begin();
    rect(60, 215, 90, 245, 0);
    end("quad as points");
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);

    /* Pixel rectangles. */
    for (i = 0; i < 64 * 64; i++) {
        image[4 * i + 0] = (GLubyte)(i * 3);
        image[4 * i + 1] = (GLubyte)(i / 16);
        image[4 * i + 2] = 200;
        image[4 * i + 3] = (GLubyte)(i & 0xFF);
    }
    glRasterPos2i(110, 50);
    begin();
    glDrawPixels(20, 20, GL_RGBA, GL_UNSIGNED_BYTE, image);
    end("glDrawPixels colour");
    glPixelZoom(1.5f, 2.0f);
    glRasterPos2i(135, 50);
    begin();
    glDrawPixels(10, 10, GL_RGBA, GL_UNSIGNED_BYTE, image);
    end("glDrawPixels zoomed");
    glPixelZoom(1.0f, 1.0f);
    glEnable(GL_ALPHA_TEST);
    glAlphaFunc(GL_LESS, 0.5f);
    glRasterPos2i(155, 50);
    begin();
    glDrawPixels(20, 20, GL_RGBA, GL_UNSIGNED_BYTE, image);
    end("glDrawPixels alpha-tested");
    glDisable(GL_ALPHA_TEST);
    for (i = 0; i < 16 * 16; i++)
        depths[i] = (i % 16) / 16.0f;
    glEnable(GL_DEPTH_TEST);
    glRasterPos3f(180, 50, 0.0f);
    glColor3f(0.2f, 0.9f, 0.9f);
    begin();
    glDrawPixels(16, 16, GL_DEPTH_COMPONENT, GL_FLOAT, depths);
    end("glDrawPixels depth");
    glDisable(GL_DEPTH_TEST);
    glRasterPos2i(200, 50);
    begin();
    glDrawPixels(12, 12, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, image);
    end("glDrawPixels stencil");
    memset(bits, 0xA5, sizeof bits);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(110, 75);
    begin();
    glBitmap(32, 32, 0, 0, 40, 0, bits);
    glBitmap(32, 32, 0, 0, 40, 0, bits);
    end("two glBitmaps");
    glRasterPos2i(190, 75);
    begin();
    glCopyPixels(110, 50, 30, 30, GL_COLOR);
    end("glCopyPixels colour");
    glEnable(GL_DEPTH_TEST);
    glRasterPos3f(222, 75, 0.3f);
    begin();
    glCopyPixels(110, 50, 30, 30, GL_COLOR);
    end("glCopyPixels colour, depth-tested");
    glDisable(GL_DEPTH_TEST);
    glRasterPos2i(230, 220);
    begin();
    glCopyPixels(0, 0, 20, 20, GL_STENCIL);
    end("glCopyPixels stencil");

    /* Waiting on availability, then the result. */
    glColor3f(0.4f, 0.7f, 0.3f);
    begin();
    disc(150, 150, 40, 40, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    do {
        glGetQueryObjectiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
    } while (!available);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &u);
    printf("waited on availability: %u\n", u);
    glGetQueryObjectiv(query, GL_QUERY_RESULT_AVAILABLE, &available);
    printf("available after the result %d\n", available);

    /* Two queries ended before either is read. */
    glColor3f(0.9f, 0.6f, 0.2f);
    glBeginQuery(GL_SAMPLES_PASSED, query);
    disc(150, 150, 20, 30, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_SAMPLES_PASSED, other);
    disc(150, 150, 10, 30, 0.0f);
    rect(120, 190, 180, 195, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(other, GL_QUERY_RESULT, &u);
    printf("second query: %u\n", u);
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &u);
    printf("first query: %u\n", u);
    /* A query begun again restarts from zero. */
    glBeginQuery(GL_SAMPLES_PASSED, other);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectuiv(other, GL_QUERY_RESULT, &u);
    printf("second query begun again: %u\n", u);
    /* glGetQueryObjectiv gives the same. */
    begin();
    rect(0, 250, 256, 256, 0.0f);
    glEndQuery(GL_SAMPLES_PASSED);
    glGetQueryObjectiv(query, GL_QUERY_RESULT, &available);
    printf("glGetQueryObjectiv: %d\n", available);

    display_lists();
    ct_errors("at the end");
    ct_finish(&win, out);
    return 0;
}
