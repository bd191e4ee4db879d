/* abuse: bad input from C that must never crash softgl (it would crash some GL
 * implementations, so it is not compared with Mesa): calls without a context, NULL
 * arrays, NaN/Inf/w=0 coordinates, overflowing sizes, a million-vertex strip, deep
 * stacks, a self-calling list, stale and garbage context handles, texture abuse. */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
int main(void){
  int w=64,h=48,i; unsigned char*buf=malloc(w*h*4);
  OSMesaContext c;
  /* calls without a context */
  glBegin(GL_TRIANGLES); glVertex3f(0,0,0); glEnd(); glClear(GL_COLOR_BUFFER_BIT);
  printf("no ctx error %x string %p\n", glGetError(), (void*)glGetString(GL_VERSION));
  c=OSMesaCreateContextExt(OSMESA_RGBA,24,8,0,NULL);
  OSMesaMakeCurrent(c,buf,GL_UNSIGNED_BYTE,w,h);
  glLightfv(GL_LIGHT0, GL_POSITION, NULL); glMaterialfv(GL_FRONT, GL_DIFFUSE, NULL);
  glLoadMatrixf(NULL); glMultMatrixd(NULL); glVertex3fv(NULL); glColor4ubv(NULL);
  glGetIntegerv(GL_VIEWPORT, NULL); glGetFloatv(0xFFFF, NULL); glReadPixels(0,0,10,10,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glCallLists(5, GL_UNSIGNED_BYTE, NULL); glDrawElements(GL_TRIANGLES, 3, GL_UNSIGNED_INT, NULL);
  glVertexPointer(3, GL_FLOAT, 0, NULL); glEnableClientState(GL_VERTEX_ARRAY); glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisableClientState(GL_VERTEX_ARRAY);
  glReadPixels(0,0,0x7fffffff,0x7fffffff,GL_RGBA,GL_FLOAT,buf);
  printf("huge read %x\n", glGetError());
  glViewport(0,0,0x7fffffff,0x7fffffff); glScissor(-0x7fffffff,-5,0x7fffffff,0x7fffffff); glEnable(GL_SCISSOR_TEST);
  glClear(GL_COLOR_BUFFER_BIT); glDisable(GL_SCISSOR_TEST); glViewport(0,0,w,h);
  glBegin(GL_TRIANGLES);
  glVertex3f(NAN,0,0); glVertex3f(INFINITY,1,0); glVertex3f(0,-INFINITY,0);
  glVertex4f(0,0,0,0); glVertex4f(1,1,0,0); glVertex4f(1,0,0,0);
  glVertex3f(1e38f,1e38f,0); glVertex3f(-1e38f,1e38f,0); glVertex3f(0,-1e38f,1e38f);
  glEnd();
  glBegin(GL_POINTS); glVertex3f(NAN,NAN,NAN); glEnd();
  glBegin(GL_LINES); glVertex3f(INFINITY,0,0); glVertex3f(0,NAN,0); glEnd();
  glPointSize(1e30f); glLineWidth(1e30f); glBegin(GL_POINTS); glVertex2f(0,0); glEnd(); glBegin(GL_LINES); glVertex2f(-1,0); glVertex2f(1,0); glEnd();
  glPointSize(1); glLineWidth(1);
  glBegin(GL_TRIANGLE_STRIP);
  for (i = 0; i < 1000000; i++)
    glVertex2f((i % 2) * 0.001f, i * 1e-6f);
  glEnd();
  glBitmap(100000, 100000, 0, 0, 0, 0, NULL); glDrawPixels(-1, 5, GL_RGBA, GL_UNSIGNED_BYTE, buf);
  glDrawPixels(0x7fffffff, 0x7fffffff, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
  for (i = 0; i < 100; i++)
    glPushMatrix();
  for (i = 0; i < 100; i++)
    glPopMatrix();
  for (i = 0; i < 100; i++)
    glPushAttrib(GL_ALL_ATTRIB_BITS);
  for (i = 0; i < 100; i++)
    glPopAttrib();
  glNewList(1, GL_COMPILE); glCallList(1); glEndList(); glCallList(1);
  /* textures: NULL pixels, huge and negative sizes, garbage names, wrong targets,
   * NULL parameter arrays, non-finite texture coordinates */
  glTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,64,64,0,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,0x7fffffff,0x7fffffff,1,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glTexImage2D(GL_TEXTURE_2D,0x7fffffff,GL_RGBA,-5,-5,0,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glTexImage1D(GL_PROXY_TEXTURE_1D,-3,GL_RGBA,-1,0,GL_RGBA,GL_FLOAT,NULL);
  glTexImage2D(GL_PROXY_TEXTURE_2D,0,GL_RGBA,0x7fffffff,2,0,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glTexSubImage2D(GL_TEXTURE_2D,0,-0x7fffffff,0x7fffffff,0x7fffffff,0x7fffffff,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glTexSubImage2D(GL_TEXTURE_2D,0,60,60,0x7fffffff,4,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glTexSubImage1D(GL_TEXTURE_1D,0,0,0x7fffffff,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glCopyTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,-0x7fffffff,-0x7fffffff,256,256,0);
  glCopyTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,0,0,0x7fffffff,0x7fffffff,0);
  glCopyTexSubImage2D(GL_TEXTURE_2D,0,0x7fffffff,0x7fffffff,0x7fffffff,0x7fffffff,4,4);
  glCopyTexSubImage1D(GL_TEXTURE_1D,0,-1,0,0,0x7fffffff);
  glBindTexture(GL_TEXTURE_2D,0xdeadbeef); glBindTexture(GL_TEXTURE_1D,0xdeadbeef); glBindTexture(0x1234,5);
  glDeleteTextures(3,NULL); glGenTextures(5,NULL); glDeleteTextures(0x7fffffff,NULL);
  glAreTexturesResident(5,NULL,NULL); glPrioritizeTextures(4,NULL,NULL); glIsTexture(0xffffffff);
  glTexParameterfv(GL_TEXTURE_2D,GL_TEXTURE_BORDER_COLOR,NULL); glTexParameteriv(GL_TEXTURE_2D,GL_TEXTURE_MIN_FILTER,NULL);
  glTexEnvfv(GL_TEXTURE_ENV,GL_TEXTURE_ENV_COLOR,NULL); glTexEnviv(GL_TEXTURE_ENV,GL_TEXTURE_ENV_MODE,NULL);
  glTexGendv(GL_S,GL_EYE_PLANE,NULL); glTexGeniv(GL_T,GL_TEXTURE_GEN_MODE,NULL);
  glGetTexParameteriv(GL_TEXTURE_2D,GL_TEXTURE_BORDER_COLOR,NULL); glGetTexLevelParameterfv(GL_TEXTURE_2D,99,GL_TEXTURE_WIDTH,NULL);
  glGetTexImage(GL_TEXTURE_2D,0,GL_RGBA,GL_UNSIGNED_BYTE,NULL); glGetTexGenfv(GL_S,GL_EYE_PLANE,NULL);
  glGetTexEnviv(GL_TEXTURE_ENV,GL_TEXTURE_ENV_COLOR,NULL); glGetTexLevelParameteriv(GL_TEXTURE_2D,0,GL_TEXTURE_WIDTH,NULL);
  glBindTexture(GL_TEXTURE_2D,0);
  glTexImage2D(GL_TEXTURE_2D,0,GL_RGBA,4,4,0,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glTexImage2D(GL_TEXTURE_2D,1,GL_RGBA,2,2,0,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glTexImage2D(GL_TEXTURE_2D,2,GL_RGBA,1,1,0,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glEnable(GL_TEXTURE_2D); glEnable(GL_TEXTURE_GEN_Q); glTexGeni(GL_Q,GL_TEXTURE_GEN_MODE,GL_EYE_LINEAR);
  for (i = 0; i < 8; i++) {
    GLenum wraps[4] = {GL_REPEAT, GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
    glTexParameteri(GL_TEXTURE_2D,GL_TEXTURE_WRAP_S,(GLint)wraps[i%4]); glTexParameteri(GL_TEXTURE_2D,GL_TEXTURE_WRAP_T,(GLint)wraps[(i+1)%4]);
    glTexParameteri(GL_TEXTURE_2D,GL_TEXTURE_MIN_FILTER,i<4?GL_LINEAR_MIPMAP_LINEAR:GL_NEAREST_MIPMAP_NEAREST);
    glBegin(GL_TRIANGLES);
    glTexCoord2f(NAN,INFINITY); glVertex2f(-1,-1); glTexCoord2f(1e30f,-1e30f); glVertex2f(1,-1); glTexCoord4f(1,1,0,0); glVertex2f(0,1);
    glTexCoord2f(-INFINITY,3e9f); glVertex2f(-1,1); glTexCoord2f(2e9f,-2e9f); glVertex2f(1,1); glTexCoord4f(1,1,0,NAN); glVertex2f(0,-1);
    glEnd();
    glBegin(GL_LINES); glTexCoord2f(NAN,1); glVertex2f(-1,0); glTexCoord2f(1e38f,1); glVertex2f(1,0.5f); glEnd();
    glBegin(GL_POINTS); glTexCoord4f(INFINITY,NAN,0,0); glVertex2f(0,0); glEnd();
    glDisable(GL_TEXTURE_GEN_Q);
  }
  glDisable(GL_TEXTURE_2D);
  glGetError();
  glFinish();
  printf("final error %x\n", glGetError());
  OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, w, h);
  OSMesaMakeCurrent((OSMesaContext)0x1234, buf, GL_UNSIGNED_BYTE, w, h);
  OSMesaDestroyContext((OSMesaContext)0x1234);
  OSMesaDestroyContext(c); OSMesaDestroyContext(c);
  glClear(GL_COLOR_BUFFER_BIT);
  printf("survived\n");
  return 0;}
