/* startup: what one short-lived program pays (an auto-grader runs
 * thousands). Creates the context, draws one lit sphere (64 x 32, the
 * spheres scene's lights) and reads the frame back; `cargo xtask bench`
 * runs it with FRAMES = 1 and times the whole process. */
#include "bench.h"

static bench_sphere sphere;

static void setup(int width, int height)
{
    bench_perspective(width, height);
    bench_lights();
    sphere = bench_sphere_make(64, 32);
}

static void draw(void)
{
    bench_material(0, 1);
    glPushMatrix();
    glTranslatef(0.0f, 0.0f, -12.0f);
    glScalef(4.0f, 4.0f, 4.0f);
    bench_sphere_draw(&sphere, NULL);
    glPopMatrix();
}

int main(int argc, char **argv)
{
    return bench_main(argc, argv, setup, draw);
}
