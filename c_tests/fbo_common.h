/* fbo_common.h: what the framebuffer-object scenes (fbo_*.c) share. */
#ifndef CT_FBO_COMMON_H
#define CT_FBO_COMMON_H
#define GL_GLEXT_PROTOTYPES
#include "common.h"
#include <GL/glext.h>

/* A new renderbuffer, bound, with storage of `format` and w x h. */
static inline GLuint ct_renderbuffer(GLenum format, int w, int h)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    return rb;
}

#endif
