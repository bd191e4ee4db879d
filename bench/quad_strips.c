/* quad_strips: the quad-strip spheres (quad_strips.h), frames drawn back to back. */
#include "quad_strips.h"

static void setup(int width, int height)
{
    quad_setup(width, height, 0);
}

int main(int argc, char **argv)
{
    return bench_main_ending(argc, argv, setup, quad_draw, BENCH_BACK_TO_BACK);
}
