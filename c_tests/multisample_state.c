/* multisample_state: GL 1.3's multisample state on a single-sample framebuffer:
 * GL_SAMPLE_BUFFERS and GL_SAMPLES are 0, glSampleCoverage is kept (clamped),
 * compiled into lists and pushed with GL_MULTISAMPLE_BIT, and GL_MULTISAMPLE,
 * GL_SAMPLE_ALPHA_TO_COVERAGE, GL_SAMPLE_ALPHA_TO_ONE and GL_SAMPLE_COVERAGE
 * change nothing drawn (GL 1.5 §3.2.1). Also glGetBooleanv of a texture
 * unit's enables reads the active unit's. */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

static void print_state(const char *what)
{
    GLint buffers, samples;
    GLfloat value;
    GLboolean invert;
    glGetIntegerv(GL_SAMPLE_BUFFERS, &buffers);
    glGetIntegerv(GL_SAMPLES, &samples);
    glGetFloatv(GL_SAMPLE_COVERAGE_VALUE, &value);
    glGetBooleanv(GL_SAMPLE_COVERAGE_INVERT, &invert);
    printf("%s: buffers %d samples %d coverage %g invert %d multisample %d\n", what, buffers,
           samples, value, invert, glIsEnabled(GL_MULTISAMPLE));
}

static void triangles(float x)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.5f, 0.2f, 0.3f);
    glVertex2f(x - 0.4f, -0.8f);
    glColor4f(0.2f, 1.0f, 0.5f, 0.7f);
    glVertex2f(x + 0.4f, -0.8f);
    glColor4f(0.4f, 0.3f, 1.0f, 0.0f);
    glVertex2f(x, 0.8f);
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(80, 40);
    GLuint list;
    GLboolean on;

    glClearColor(0.1f, 0.1f, 0.1f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT);
    print_state("defaults");
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    triangles(-0.5f);
    glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    glEnable(GL_SAMPLE_ALPHA_TO_ONE);
    glEnable(GL_SAMPLE_COVERAGE);
    glSampleCoverage(0.3f, GL_TRUE);
    triangles(0.5f);
    print_state("set");

    glSampleCoverage(1.5f, GL_FALSE);
    print_state("1.5 clamped");
    glSampleCoverage(-0.5f, GL_TRUE);
    print_state("-0.5 clamped");
    glPushAttrib(GL_MULTISAMPLE_BIT);
    glSampleCoverage(0.75f, GL_FALSE);
    glDisable(GL_MULTISAMPLE);
    print_state("pushed and changed");
    glPopAttrib();
    print_state("popped");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glSampleCoverage(0.25f, GL_FALSE);
    glEndList();
    print_state("compiled");
    glCallList(list);
    print_state("called");
    glBegin(GL_POINTS);
    glSampleCoverage(0.5f, GL_FALSE);
    glEnd();
    ct_check("glSampleCoverage inside glBegin");

    glActiveTexture(GL_TEXTURE1);
    glEnable(GL_TEXTURE_2D);
    glGetBooleanv(GL_TEXTURE_2D, &on);
    printf("unit 1 GL_TEXTURE_2D %d", on);
    glActiveTexture(GL_TEXTURE0);
    glGetBooleanv(GL_TEXTURE_2D, &on);
    printf(", unit 0 %d\n", on);
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
