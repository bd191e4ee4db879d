/* tex_queries: texture state read back: glGetTexImage in several formats and
 * types (and with pack state), glGetTexLevelParameter for each base and sized
 * format and for proxies, glGetTexParameter, glGetTexEnv, glGetTexGen, glGet of
 * the bindings, enables, texture matrix and stack depth, glIsTexture,
 * glAreTexturesResident, glPrioritizeTextures, and push/pop of the texture
 * group. Draws one textured quad so the image is not empty. */
#include "tex_common.h"

static void level_params(const char *label, GLenum target, GLint level)
{
    GLenum pnames[10] = {GL_TEXTURE_WIDTH, GL_TEXTURE_HEIGHT, GL_TEXTURE_BORDER,
                         GL_TEXTURE_INTERNAL_FORMAT, GL_TEXTURE_RED_SIZE,
                         GL_TEXTURE_GREEN_SIZE, GL_TEXTURE_BLUE_SIZE,
                         GL_TEXTURE_ALPHA_SIZE, GL_TEXTURE_LUMINANCE_SIZE,
                         GL_TEXTURE_INTENSITY_SIZE};
    GLint v[10];
    GLfloat f;
    int i;
    for (i = 0; i < 10; i++)
        glGetTexLevelParameteriv(target, level, pnames[i], &v[i]);
    ct_print_ints(label, v, 10);
    glGetTexLevelParameterfv(target, level, GL_TEXTURE_WIDTH, &f);
    ct_print_floats("  width as float", &f, 1);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(64, 64);
    GLenum formats[8] = {GL_ALPHA, GL_LUMINANCE, GL_LUMINANCE_ALPHA, GL_INTENSITY,
                         GL_RGB, GL_RGBA, GL_RGB5_A1, GL_LUMINANCE4_ALPHA4};
    unsigned char px[4 * 4 * 4], back[256];
    GLfloat fv[16], border[4] = {0.25f, 0.5f, 0.75f, 1.0f};
    GLint iv[16];
    GLdouble dv[4];
    GLuint tex[3], names[3];
    GLboolean res[3] = {9, 9, 9};
    GLclampf prio[2] = {0.25f, 7.0f};
    int i;
    char label[64];

    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    tex_checker(px, 4, 4, 2);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(3, tex);
    printf("names %s\n", tex[0] && tex[1] && tex[2] && tex[0] != tex[1] ? "distinct" : "bad");
    printf("is before bind %d\n", glIsTexture(tex[0]));
    glBindTexture(GL_TEXTURE_2D, tex[0]);
    printf("is after bind %d, is 0 %d\n", glIsTexture(tex[0]), glIsTexture(0));
    for (i = 0; i < 8; i++) {
        glTexImage2D(GL_TEXTURE_2D, 0, formats[i], 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
        sprintf(label, "level format 0x%04x", formats[i]);
        level_params(label, GL_TEXTURE_2D, 0);
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        ct_print_bytes("  image rgba", back, 16);
        if (i < 6) {
            glGetTexImage(GL_TEXTURE_2D, 0, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, back);
            ct_print_bytes("  image la", back, 8);
        }
    }
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGB, GL_FLOAT, fv);
    ct_print_floats("image float", fv, 6);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_BGRA, GL_UNSIGNED_SHORT_4_4_4_4_REV, back);
    ct_print_bytes("image 4444rev", back, 8);
    glPixelStorei(GL_PACK_ALIGNMENT, 8);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 1);
    memset(back, 0xEE, sizeof back);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RED, GL_UNSIGNED_BYTE, back);
    ct_print_bytes("image red packed", back, 20);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glPixelStorei(GL_PACK_SKIP_PIXELS, 0);
    level_params("missing level 2", GL_TEXTURE_2D, 2);
    glTexImage2D(GL_TEXTURE_2D, 1, GL_RGB, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    level_params("level 1", GL_TEXTURE_2D, 1);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 64, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    level_params("proxy 2d ok", GL_PROXY_TEXTURE_2D, 0);
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    level_params("proxy 2d too big", GL_PROXY_TEXTURE_2D, 0);
    glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_LUMINANCE, 130, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    level_params("proxy 1d border", GL_PROXY_TEXTURE_1D, 0);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 6, 6, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    level_params("bordered", GL_TEXTURE_2D, 0);
    printf("error after images: 0x%04x\n", glGetError());

    /* Parameters. */
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (GLfloat)GL_CLAMP);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, 1.5f);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, iv);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, iv + 1);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, iv + 2);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, iv + 3);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_RESIDENT, iv + 4);
    ct_print_ints("params", iv, 5);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fv);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_PRIORITY, fv + 4);
    ct_print_floats("border, priority", fv, 5);
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iv);
    ct_print_ints("border as int", iv, 4);
    iv[0] = 0x40000000; iv[1] = 0; iv[2] = -5; iv[3] = 0x7fffffff;
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, iv);
    glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, fv);
    ct_print_floats("border from ints", fv, 4);
    glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, iv);
    glGetTexParameteriv(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, iv + 1);
    ct_print_ints("default 1d filters", iv, 2);

    /* Environment. */
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL);
    fv[0] = 0.1f; fv[1] = -0.5f; fv[2] = 1.5f; fv[3] = 0.75f;
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv);
    ct_print_ints("env mode", iv, 1);
    glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, fv);
    ct_print_floats("env color", fv, 4);
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, iv);
    ct_print_ints("env color int", iv, 4);

    /* Generation. */
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv);
    glGetTexGeniv(GL_Q, GL_TEXTURE_GEN_MODE, iv + 1);
    ct_print_ints("gen modes", iv, 2);
    glGetTexGendv(GL_S, GL_OBJECT_PLANE, dv);
    ct_print_doubles("S object plane", dv, 4);
    glGetTexGenfv(GL_T, GL_EYE_PLANE, fv);
    ct_print_floats("T eye plane", fv, 4);
    glMatrixMode(GL_MODELVIEW);
    glTranslatef(1, 2, 3);
    glRotatef(90, 0, 0, 1);
    fv[0] = 1; fv[1] = 2; fv[2] = 3; fv[3] = 4;
    glTexGenfv(GL_R, GL_EYE_PLANE, fv);
    glLoadIdentity();
    glGetTexGenfv(GL_R, GL_EYE_PLANE, fv);
    ct_print_floats("R eye plane transformed", fv, 4);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glGetTexGeniv(GL_T, GL_TEXTURE_GEN_MODE, iv);
    ct_print_ints("T mode", iv, 1);

    /* glGet. */
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_GEN_Q);
    glBindTexture(GL_TEXTURE_1D, tex[1]);
    glGetIntegerv(GL_TEXTURE_BINDING_1D, iv);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, iv + 1);
    iv[0] = iv[0] == (GLint)tex[1];
    iv[1] = iv[1] == (GLint)tex[0];
    ct_print_ints("bindings match", iv, 2);
    printf("enabled 1d %d 2d %d genq %d gens %d\n", glIsEnabled(GL_TEXTURE_1D),
           glIsEnabled(GL_TEXTURE_2D), glIsEnabled(GL_TEXTURE_GEN_Q),
           glIsEnabled(GL_TEXTURE_GEN_S));
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, iv);
    ct_print_ints("max size", iv, 1);
    glMatrixMode(GL_TEXTURE);
    glPushMatrix();
    glScalef(2, 3, 4);
    glGetFloatv(GL_TEXTURE_MATRIX, fv);
    ct_print_floats("texture matrix", fv, 16);
    glGetIntegerv(GL_TEXTURE_STACK_DEPTH, iv);
    ct_print_ints("texture stack", iv, 1);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);

    /* Residency and priorities. */
    names[0] = tex[0]; names[1] = tex[1]; names[2] = 12345;
    printf("resident %d", glAreTexturesResident(2, names, res));
    printf(" error 0x%04x\n", glGetError());
    printf("resident bad %d", glAreTexturesResident(3, names, res));
    printf(" error 0x%04x\n", glGetError());
    glPrioritizeTextures(2, names, prio);
    glGetTexParameterfv(GL_TEXTURE_1D, GL_TEXTURE_PRIORITY, fv);
    ct_print_floats("priority 1d", fv, 1);

    /* Push / pop. */
    glPushAttrib(GL_TEXTURE_BIT);
    glBindTexture(GL_TEXTURE_2D, tex[2]);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD);
    glDisable(GL_TEXTURE_1D);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
    glPopAttrib();
    glGetIntegerv(GL_TEXTURE_BINDING_2D, iv);
    iv[0] = iv[0] == (GLint)tex[0];
    glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, iv + 1);
    glGetTexGeniv(GL_S, GL_TEXTURE_GEN_MODE, iv + 2);
    iv[3] = glIsEnabled(GL_TEXTURE_1D);
    ct_print_ints("after pop", iv, 4);
    glPushAttrib(GL_ENABLE_BIT);
    glDisable(GL_TEXTURE_GEN_Q);
    glPopAttrib();
    printf("genq after enable pop %d\n", glIsEnabled(GL_TEXTURE_GEN_Q));

    /* Delete: bindings revert to 0. */
    glDeleteTextures(3, tex);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, iv);
    ct_print_ints("binding after delete", iv, 1);
    printf("is deleted %d\n", glIsTexture(tex[0]));
    ct_check("end");

    glDisable(GL_TEXTURE_1D);
    glDisable(GL_TEXTURE_GEN_Q);
    glEnable(GL_TEXTURE_2D);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    tex_quad(-0.9f, -0.9f, 0.9f, 0.9f, 0, 0, 0, 1, 1);
    ct_finish(&win, out);
    return 0;
}
