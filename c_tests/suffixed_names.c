/* suffixed_names: a program linked against extensions' suffixed entry points
 * (compiled with GL_GLEXT_PROTOTYPES, as older code is), which Mesa's libraries
 * export: multitexture, blend colour and equation, buffer objects, framebuffer
 * objects, window pos, point parameters, secondary colour, fog coordinate,
 * compressed textures, EXT_vertex_array's glDrawArraysEXT. It must load and draw
 * on softgl as on Mesa (the harness's drop-in run checks the loading). */
#define GL_GLEXT_PROTOTYPES 1
#include "common.h"

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(96, 64);
    static const GLfloat quad[] = {4, 4, 44, 4, 44, 44, 4, 44};
    static const GLubyte texels[] = {255, 0, 0, 255, 0, 255, 0, 255,
                                     0, 0, 255, 255, 255, 255, 0, 255};
    GLuint buffer, fbo, rb, tex;
    GLint size = 0;
    GLfloat window_pos[4];

    ct_pixel_ortho(96, 64);
    glClearColor(0.2f, 0.2f, 0.2f, 1);
    glClear(GL_COLOR_BUFFER_BIT);

    /* A two-unit textured quad from a buffer object, through glDrawArraysEXT. */
    glGenTextures(1, &tex);
    glActiveTextureARB(GL_TEXTURE1_ARB);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glEnable(GL_TEXTURE_2D);
    glMultiTexCoord2fARB(GL_TEXTURE1_ARB, 0.75f, 0.25f);
    glGenBuffersARB(1, &buffer);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, buffer);
    glBufferDataARB(GL_ARRAY_BUFFER_ARB, sizeof quad, quad, GL_STATIC_DRAW_ARB);
    glGetBufferParameterivARB(GL_ARRAY_BUFFER_ARB, GL_BUFFER_SIZE_ARB, &size);
    printf("buffer size: %d\n", size);
    glVertexPointer(2, GL_FLOAT, 0, (const GLvoid *)0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glDrawArraysEXT(GL_QUADS, 0, 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glBindBufferARB(GL_ARRAY_BUFFER_ARB, 0);
    glDeleteBuffersARB(1, &buffer);
    glDisable(GL_TEXTURE_2D);
    glActiveTextureARB(GL_TEXTURE0_ARB);
    ct_errors("textured quad");

    /* Blended with a constant colour and a reverse subtract, with a secondary
     * colour and fog from coordinates. */
    glEnable(GL_BLEND);
    glBlendColorEXT(0.5f, 0.5f, 0.5f, 0.5f);
    glBlendFunc(GL_CONSTANT_COLOR_EXT, GL_ONE);
    glBlendEquationEXT(GL_FUNC_REVERSE_SUBTRACT_EXT);
    glEnable(GL_COLOR_SUM_EXT);
    glEnable(GL_FOG);
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogf(GL_FOG_START, 0);
    glFogf(GL_FOG_END, 1);
    glFogi(GL_FOG_COORDINATE_SOURCE_EXT, GL_FOG_COORDINATE_EXT);
    glBegin(GL_TRIANGLES);
    glColor3f(0.2f, 0.1f, 0.0f);
    glSecondaryColor3fEXT(0.0f, 0.2f, 0.3f);
    glFogCoordfEXT(0.0f);
    glVertex2f(24, 10);
    glFogCoordfEXT(0.5f);
    glVertex2f(90, 10);
    glFogCoordfEXT(1.0f);
    glVertex2f(60, 60);
    glEnd();
    glDisable(GL_FOG);
    glDisable(GL_COLOR_SUM_EXT);
    glBlendEquationEXT(GL_FUNC_ADD_EXT);
    glDisable(GL_BLEND);
    ct_errors("blended triangle");

    /* Points sized by distance, placed by glWindowPos. */
    glPointParameterfARB(GL_POINT_SIZE_MIN_ARB, 2.0f);
    glPointSize(6);
    glBegin(GL_POINTS);
    glColor3f(1, 1, 1);
    glVertex2f(80, 50);
    glEnd();
    glWindowPos2iARB(70, 40);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, window_pos);
    ct_print_floats("raster position", window_pos, 4);
    ct_errors("points and window pos");

    /* A framebuffer object by the EXT names. */
    glGenFramebuffersEXT(1, &fbo);
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, fbo);
    glGenRenderbuffersEXT(1, &rb);
    glBindRenderbufferEXT(GL_RENDERBUFFER_EXT, rb);
    glRenderbufferStorageEXT(GL_RENDERBUFFER_EXT, GL_RGBA8, 16, 16);
    glFramebufferRenderbufferEXT(GL_FRAMEBUFFER_EXT, GL_COLOR_ATTACHMENT0_EXT,
                                 GL_RENDERBUFFER_EXT, rb);
    printf("framebuffer status: 0x%04x\n", glCheckFramebufferStatusEXT(GL_FRAMEBUFFER_EXT));
    glBindFramebufferEXT(GL_FRAMEBUFFER_EXT, 0);
    glDeleteFramebuffersEXT(1, &fbo);
    glDeleteRenderbuffersEXT(1, &rb);
    ct_errors("framebuffer object");

    ct_finish(&win, out);
    return 0;
}
