/* quad_strips_color: the quad-strip spheres (quad_strips.h), a glColor per vertex, GL_FLAT and
 * GL_COLOR_MATERIAL, frames back to back. */
#include "quad_strips.h"

static void setup(int width, int height)
{
    quad_setup(width, height, 1);
}

int main(int argc, char **argv)
{
    return bench_main_ending(argc, argv, setup, quad_draw, BENCH_BACK_TO_BACK);
}
