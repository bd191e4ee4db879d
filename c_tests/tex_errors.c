/* tex_errors: the GL errors of the texture commands, printed one per case
 * (compared with Mesa's). */
#include "tex_common.h"

#define E(what, call)                                                   \
    do {                                                                \
        call;                                                           \
        printf("%-44s %s\n", what, ct_error_name(glGetError()));        \
    } while (0)

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(16, 16);
    unsigned char px[64 * 64 * 4];
    GLuint tex[2];
    GLint iv[4];
    GLfloat fv[4] = {0, 0, 0, 0};
    GLboolean res[2];

    memset(px, 128, sizeof px);
    glGenTextures(2, tex);
    E("gen negative", glGenTextures(-1, tex));
    E("delete negative", glDeleteTextures(-1, tex));
    E("delete unknown", glDeleteTextures(1, (GLuint[]){999}));
    E("bind bad target", glBindTexture(GL_TEXTURE_3D + 100, tex[0]));
    E("bind proxy", glBindTexture(GL_PROXY_TEXTURE_2D, tex[0]));
    E("bind 2d", glBindTexture(GL_TEXTURE_2D, tex[0]));
    E("bind same name 1d", glBindTexture(GL_TEXTURE_1D, tex[0]));
    E("bind unknown name", glBindTexture(GL_TEXTURE_1D, 777));
    E("image bad target", glTexImage2D(GL_TEXTURE_1D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image1d bad target", glTexImage1D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image negative level", glTexImage2D(GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image level 20", glTexImage2D(GL_TEXTURE_2D, 20, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image bad internal", glTexImage2D(GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image internal 0", glTexImage2D(GL_TEXTURE_2D, 0, 0, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image negative width", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image huge", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("image border 2", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image border, width 1", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 1, 4, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image bad format", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, px));
    E("image bad type", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, 0x1234, px));
    E("image packed type mismatch", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGB, GL_UNSIGNED_SHORT_4_4_4_4, px));
    E("image color index", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    E("image depth format", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("image bitmap type", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_BITMAP, px));
    E("image npot", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 3, 5, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image null pixels", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("image ok", glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("image in begin/end", { glBegin(GL_POINTS); glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, px); glEnd(); });
    E("proxy huge (no error)", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("proxy bad internal", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, 77, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("proxy bad format", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, 0x1234, GL_UNSIGNED_BYTE, NULL));
    E("sub ok", glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("sub outside", glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 2, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("sub negative offset", glTexSubImage2D(GL_TEXTURE_2D, 0, -1, 0, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("sub negative size", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, -2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("sub missing level", glTexSubImage2D(GL_TEXTURE_2D, 3, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("sub bad target", glTexSubImage2D(GL_PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("sub bad format", glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, 1, 1, 0x1234, GL_UNSIGNED_BYTE, px));
    E("sub1d no image", glTexSubImage1D(GL_TEXTURE_1D, 0, 0, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("copy ok", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 8, 8, 0));
    E("copy bad internal", glCopyTexImage2D(GL_TEXTURE_2D, 0, 99, 0, 0, 8, 8, 0));
    E("copy proxy target", glCopyTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGB, 0, 0, 8, 8, 0));
    E("copy negative size", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, -8, 8, 0));
    E("copy border 3", glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 0, 0, 8, 8, 3));
    E("copysub ok", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 0, 0, 4, 4));
    E("copysub outside", glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 6, 6, 0, 0, 4, 4));
    E("copysub missing level", glCopyTexSubImage2D(GL_TEXTURE_2D, 2, 0, 0, 0, 0, 1, 1));
    E("copy1d ok", glCopyTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA, 0, 0, 8, 0));
    E("copysub1d outside", glCopyTexSubImage1D(GL_TEXTURE_1D, 0, 7, 0, 0, 4));
    E("param bad target", glTexParameteri(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    E("param bad pname", glTexParameteri(GL_TEXTURE_2D, 0x1234, GL_LINEAR));
    E("param bad min filter", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT));
    E("param mipmap mag filter", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR_MIPMAP_LINEAR));
    E("param bad wrap", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_LINEAR));
    E("param clamp to edge", glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE));
    E("param border scalar", glTexParameterf(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, 1.0f));
    E("param proxy target", glTexParameteri(GL_PROXY_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
    E("getparam bad pname", glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_WIDTH, iv));
    E("getparam bad target", glGetTexParameterfv(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, fv));
    E("getlevel bad level", glGetTexLevelParameteriv(GL_TEXTURE_2D, -1, GL_TEXTURE_WIDTH, iv));
    E("getlevel level 15", glGetTexLevelParameteriv(GL_TEXTURE_2D, 15, GL_TEXTURE_WIDTH, iv));
    E("getlevel bad target", glGetTexLevelParameteriv(GL_TEXTURE_ENV, 0, GL_TEXTURE_WIDTH, iv));
    E("getlevel bad pname", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_MIN_FILTER, iv));
    E("getimage bad target", glGetTexImage(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("getimage bad level", glGetTexImage(GL_TEXTURE_2D, -1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("getimage bad format", glGetTexImage(GL_TEXTURE_2D, 0, 0x1234, GL_UNSIGNED_BYTE, px));
    E("getimage bad type", glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, 0x1234, px));
    E("getimage depth", glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("getimage color index", glGetTexImage(GL_TEXTURE_2D, 0, GL_COLOR_INDEX, GL_UNSIGNED_BYTE, px));
    E("getimage missing level", glGetTexImage(GL_TEXTURE_2D, 5, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("env bad target", glTexEnvi(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, GL_MODULATE));
    E("env bad pname", glTexEnvi(GL_TEXTURE_ENV, 0x1234, GL_MODULATE));
    E("env bad mode", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_LINEAR));
    E("env add", glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_ADD));
    E("env color scalar", glTexEnvf(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, 1.0f));
    E("getenv bad pname", glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_MIN_FILTER, iv));
    E("getenv bad target", glGetTexEnvfv(GL_TEXTURE_2D, GL_TEXTURE_ENV_MODE, fv));
    E("gen bad coord", glTexGeni(GL_TEXTURE_2D, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR));
    E("gen bad pname", glTexGeni(GL_S, 0x1234, GL_EYE_LINEAR));
    E("gen bad mode", glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_LINEAR));
    E("gen sphere on r", glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    E("gen sphere on q", glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP));
    E("gen plane scalar", glTexGenf(GL_S, GL_OBJECT_PLANE, 1.0f));
    E("getgen bad coord", glGetTexGeniv(0x1234, GL_TEXTURE_GEN_MODE, iv));
    E("getgen bad pname", glGetTexGendv(GL_S, 0x1234, (GLdouble *)px));
    E("resident negative", glAreTexturesResident(-1, tex, res));
    E("resident zero name", glAreTexturesResident(1, (GLuint[]){0}, res));
    E("prioritize negative", glPrioritizeTextures(-1, tex, fv));
    E("is texture in begin/end", { glBegin(GL_POINTS); glIsTexture(tex[0]); glEnd(); });
    E("bind in begin/end", { glBegin(GL_POINTS); glBindTexture(GL_TEXTURE_2D, 0); glEnd(); });
    E("env in begin/end", { glBegin(GL_POINTS); glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_DECAL); glEnd(); });
    E("get max size", glGetIntegerv(GL_MAX_TEXTURE_SIZE, iv));
    /* GL 1.1: glCopyTexImage takes no component count as its internal format. */
    E("copy internal 3", glCopyTexImage2D(GL_TEXTURE_2D, 0, 3, 0, 0, 8, 8, 0));
    E("copy1d internal 1", glCopyTexImage1D(GL_TEXTURE_1D, 0, 1, 0, 0, 8, 0));
    E("copy internal 4 level 1", glCopyTexImage2D(GL_TEXTURE_2D, 1, 4, 0, 0, 4, 4, 0));
    /* A proxy with a bad border or a negative side is an error, not an empty proxy;
     * the earlier good proxy stays. */
    E("proxy ok", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_FLOAT, NULL));
    E("proxy negative width", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, -8, 8, 0, GL_RGBA, GL_FLOAT, NULL));
    E("proxy border 2", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 8, 8, 2, GL_RGBA, GL_FLOAT, NULL));
    E("proxy1d negative width", glTexImage1D(GL_PROXY_TEXTURE_1D, 0, GL_RGBA, -1, 0, GL_RGBA, GL_FLOAT, NULL));
    E("proxy3d negative depth", glTexImage3D(GL_PROXY_TEXTURE_3D, 0, GL_RGBA, 4, 4, -4, 0, GL_RGBA, GL_FLOAT, NULL));
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    printf("proxy width after the errors: %d\n", iv[0]);
    E("proxy too large", glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_RGBA, 1 << 20, 8, 0, GL_RGBA, GL_FLOAT, NULL));
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, iv);
    printf("proxy width after too large: %d\n", iv[0]);
    iv[0] = -1;
    E("getlevel stencil size", glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_STENCIL_SIZE, iv));
    printf("stencil size: %d\n", iv[0]);
    /* ARB_texture_rectangle's errors (tex_rectangle has the parameters'). */
    E("rect bind", glBindTexture(GL_TEXTURE_RECTANGLE_ARB, tex[1]));
    E("rect image negative level", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect image negative height", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 4, -4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect image too wide", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 16385, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL));
    E("rect image border 2", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect image bad internal", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect image1d", glTexImage1D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect image3d", glTexImage3D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 4, 4, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect sub image without image", glTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect image", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 5, 3, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect sub image outside", glTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 4, 2, 2, 2, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect copy sub outside", glCopyTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 0, 0, 0, 0, 6, 1));
    E("rect copy1d", glCopyTexImage1D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 0, 0, 4, 0));
    E("rect copy border 1", glCopyTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, 0, 0, 4, 4, 1));
    E("rect depth image from colour", glTexImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, GL_DEPTH_COMPONENT, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect get image bad format", glGetTexImage(GL_TEXTURE_RECTANGLE_ARB, 0, GL_DEPTH_COMPONENT, GL_FLOAT, px));
    E("rect proxy get image", glGetTexImage(GL_PROXY_TEXTURE_RECTANGLE_ARB, 0, GL_RGBA, GL_UNSIGNED_BYTE, px));
    E("rect bind proxy", glBindTexture(GL_PROXY_TEXTURE_RECTANGLE_ARB, tex[1]));
    E("rect proxy level 1 query", glGetTexLevelParameteriv(GL_PROXY_TEXTURE_RECTANGLE_ARB, 1, GL_TEXTURE_WIDTH, iv));
    E("rect enable in begin/end", { glBegin(GL_POINTS); glEnable(GL_TEXTURE_RECTANGLE_ARB); glEnd(); });
    E("rect is enabled", printf("rect enabled: %d\n", glIsEnabled(GL_TEXTURE_RECTANGLE_ARB)));
    E("rect bad parameter", glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_MAG_FILTER, GL_NEAREST_MIPMAP_NEAREST));
    E("rect lod bias", glTexParameterf(GL_TEXTURE_RECTANGLE_ARB, GL_TEXTURE_LOD_BIAS, 1.0f));
    E("rect generate mipmap", glTexParameteri(GL_TEXTURE_RECTANGLE_ARB, GL_GENERATE_MIPMAP, GL_TRUE));
    E("rect sub image after", glTexSubImage2D(GL_TEXTURE_RECTANGLE_ARB, 0, 0, 0, 5, 3, GL_RGBA, GL_UNSIGNED_BYTE, px));
    iv[0] = -1;
    E("rect level 1 after generate", glGetTexLevelParameteriv(GL_TEXTURE_RECTANGLE_ARB, 0, GL_TEXTURE_WIDTH, iv));
    printf("rect width: %d\n", iv[0]);
    ct_finish(&win, out);
    return 0;
}
