/* quad_strips_read: the quad-strip spheres (quad_strips.h), each frame read back with
 * glReadPixels. */
#include "quad_strips.h"

static void setup(int width, int height)
{
    quad_setup(width, height, 0);
}

int main(int argc, char **argv)
{
    return bench_main_ending(argc, argv, setup, quad_draw, BENCH_READ_BACK);
}
