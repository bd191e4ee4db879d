/* abuse: bad input from C that must never crash softgl (it would crash some GL
 * implementations, so it is not compared with Mesa): calls without a context, NULL
 * arrays, NaN/Inf/w=0 coordinates, overflowing sizes, a million-vertex strip, deep
 * stacks, a self-calling list, evaluator and feedback/selection abuse, pixel maps /
 * transfer / accumulation / line stipple / glCopyPixels with NULL tables, bad sizes and
 * NaN, texture abuse, stale and garbage context handles. */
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
  /* pixel maps and transfer, accumulation, line stipple, glCopyPixels */
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 4, NULL); glPixelMapuiv(GL_PIXEL_MAP_I_TO_I, 0, NULL);
  glPixelMapusv(GL_PIXEL_MAP_S_TO_S, -5, NULL); glPixelMapfv(GL_PIXEL_MAP_I_TO_R, 3, (GLfloat *)buf);
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 0x7fffffff, (GLfloat *)buf); glPixelMapfv(0xFFFF, 2, (GLfloat *)buf);
  glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 1, (GLfloat *)buf); glPixelMapuiv(GL_PIXEL_MAP_I_TO_G, 256, (GLuint *)buf);
  glGetPixelMapfv(GL_PIXEL_MAP_R_TO_R, NULL); glGetPixelMapuiv(0xFFFF, NULL); glGetPixelMapusv(GL_PIXEL_MAP_S_TO_S, NULL);
  glPixelTransferf(GL_INDEX_SHIFT, 1e30f); glPixelTransferf(GL_INDEX_OFFSET, NAN);
  glPixelTransferi(GL_MAP_STENCIL, 1); glPixelTransferi(GL_MAP_COLOR, 1);
  glPixelTransferf(GL_RED_SCALE, NAN); glPixelTransferf(GL_GREEN_BIAS, -INFINITY); glPixelTransferf(GL_DEPTH_SCALE, INFINITY);
  for (i = 0; i < 256; i++) ((GLfloat *)buf)[i] = (i & 1) ? NAN : 1e30f;
  glPixelMapfv(GL_PIXEL_MAP_R_TO_R, 256, (GLfloat *)buf); glPixelMapfv(GL_PIXEL_MAP_S_TO_S, 256, (GLfloat *)buf);
  glRasterPos2i(0, 0); glDrawPixels(8, 8, GL_RGBA, GL_FLOAT, buf); glDrawPixels(8, 8, GL_DEPTH_COMPONENT, GL_FLOAT, buf);
  glDrawPixels(8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, buf);
  glReadPixels(0, 0, 8, 8, GL_RGBA, GL_FLOAT, buf); glReadPixels(0, 0, 8, 8, GL_STENCIL_INDEX, GL_UNSIGNED_INT, buf);
  glReadPixels(0, 0, 8, 8, GL_DEPTH_COMPONENT, GL_FLOAT, buf); glReadPixels(-5, -5, 8, 8, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, buf);
  glPixelZoom(1e30f, -1e30f); glCopyPixels(0, 0, w, h, GL_COLOR); glPixelZoom(NAN, 0.5f);
  glCopyPixels(-100, -100, 1000, 1000, GL_DEPTH); glCopyPixels(0, 0, 20000, 20000, GL_STENCIL);
  glCopyPixels(0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff, GL_COLOR); glCopyPixels(0, 0, -1, -1, GL_COLOR);
  glPixelZoom(1, 1); glCopyPixels(-0x7fffffff, 5, 0x7fffffff, 3, GL_COLOR); glCopyPixels(0, 0, 4, 4, 0xFFFF);
  glPixelTransferi(GL_MAP_STENCIL, 0); glPixelTransferi(GL_MAP_COLOR, 0); glPixelTransferf(GL_RED_SCALE, 1);
  glPixelTransferf(GL_GREEN_BIAS, 0); glPixelTransferf(GL_DEPTH_SCALE, 1); glPixelTransferf(GL_INDEX_SHIFT, 0);
  glPixelTransferf(GL_INDEX_OFFSET, 0);
  glAccum(GL_ACCUM, 1.0f); glAccum(0xFFFF, NAN); glClear(GL_ACCUM_BUFFER_BIT); glClearAccum(NAN, INFINITY, -INFINITY, 0);
  glLineStipple(-5, 0); glLineStipple(0x7fffffff, 0xFFFF); glEnable(GL_LINE_STIPPLE); glLineWidth(7);
  glBegin(GL_LINE_STRIP); glVertex2f(-1e30f, 0); glVertex2f(1e30f, 0.5f); glVertex2f(NAN, 0); glVertex4f(1, 1, 0, 0); glVertex2f(0.3f, -0.2f); glEnd();
  glPolygonMode(GL_FRONT_AND_BACK, GL_LINE); glRectf(-2, -2, 2, 2); glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glDisable(GL_LINE_STIPPLE); glLineWidth(1);
  {
    OSMesaContext a = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 16, NULL);
    unsigned char small[16 * 16 * 4];
    OSMesaMakeCurrent(a, small, GL_UNSIGNED_BYTE, 16, 16);
    glClearAccum(NAN, 2, -2, INFINITY); glClear(GL_ACCUM_BUFFER_BIT);
    glAccum(GL_LOAD, 1e30f); glAccum(GL_ACCUM, -INFINITY); glAccum(GL_MULT, NAN); glAccum(GL_ADD, 1e30f);
    glAccum(GL_RETURN, INFINITY); glAccum(GL_RETURN, NAN);
    glEnable(GL_SCISSOR_TEST); glScissor(-5, -5, 0x7fffffff, 3); glAccum(GL_RETURN, 1); glDisable(GL_SCISSOR_TEST);
    printf("accum error %x\n", glGetError());
    OSMesaMakeCurrent(c, buf, GL_UNSIGNED_BYTE, w, h);
    OSMesaDestroyContext(a);
  }
  for (i = 0; i < 100; i++)
    glPushMatrix();
  for (i = 0; i < 100; i++)
    glPopMatrix();
  for (i = 0; i < 100; i++)
    glPushAttrib(GL_ALL_ATTRIB_BITS);
  for (i = 0; i < 100; i++)
    glPopAttrib();
  glNewList(1, GL_COMPILE); glCallList(1); glEndList(); glCallList(1);
  { /* evaluators: NULL points, huge orders, strides too small, NaN domains, maximum orders */
    static GLfloat pts[30*30*4]; GLfloat fb[8]; GLuint sb[4];
    for (i = 0; i < 30*30*4; i++) pts[i] = (GLfloat)(i % 7) - 3.0f;
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 3, 4, NULL); glMap2f(GL_MAP2_VERTEX_3, 0, 1, 3, 4, 0, 1, 12, 4, NULL);
    glMap1d(GL_MAP1_VERTEX_4, 0, 1, 4, 1000000, NULL); glMap2f(GL_MAP2_VERTEX_4, 0, 1, 4, -5, 0, 1, 4, 0x7fffffff, pts);
    glMap1f(GL_MAP1_VERTEX_3, 0, 1, 1, 4, pts); glMap2f(GL_MAP2_VERTEX_3, 0, 1, -3, 2, 0, 1, 1, 2, pts);
    glMap1f(GL_MAP1_VERTEX_3, NAN, INFINITY, 3, 4, pts); glMap1f(GL_MAP1_COLOR_4, 0, 0, 4, 2, pts);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 4, 30, 0, 1, 120, 30, pts); glMap2f(GL_MAP2_NORMAL, 0, 1, 3, 30, 0, 1, 90, 2, pts);
    glMap2f(GL_MAP2_TEXTURE_COORD_1, 0, 1, 1, 1, 0, 1, 1, 1, pts); glMap2f(GL_MAP2_COLOR_4, 0, 1, 4, 2, 0, 1, 8, 30, pts);
    glEnable(GL_MAP1_VERTEX_3); glEnable(GL_MAP2_VERTEX_4); glEnable(GL_MAP2_NORMAL); glEnable(GL_MAP2_COLOR_4);
    glEnable(GL_MAP2_TEXTURE_COORD_1); glEnable(GL_AUTO_NORMAL);
    glMapGrid1f(0x7fffffff, 0, 1); glEvalMesh1(GL_LINE, 0, 1000); glEvalMesh1(GL_POINT, 5, -5);
    glMapGrid2f(1, NAN, 1, 1, 0, INFINITY); glEvalMesh2(GL_FILL, -5, 5, 5, -5); glEvalMesh2(GL_LINE, 0, 3, 0, 3);
    glMapGrid2d(8, 0, 1, 8, 0, 1); glEvalMesh2(GL_FILL, 0, 8, 0, 8); glEvalMesh2(GL_POINT, -2, 2, -2, 2);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 4, 1, 0, 1, 4, 1, pts); glEvalCoord2f(0.5f, 0.5f);
    glMap2f(GL_MAP2_VERTEX_4, 0, 1, 4, 2, 0, 1, 8, 1, pts); glEvalCoord2f(0.5f, 0.5f);
    glEvalCoord1fv(NULL); glEvalCoord2dv(NULL); glEvalCoord2f(NAN, INFINITY); glEvalPoint2(0x7fffffff, -0x7fffffff);
    glGetMapfv(GL_MAP2_VERTEX_4, GL_COEFF, NULL); glGetMapiv(GL_MAP1_VERTEX_3, GL_DOMAIN, NULL); glGetMapdv(0, 0, NULL);
    /* feedback and selection: NULL buffers, negative sizes, tiny buffers, deep name stacks */
    glFeedbackBuffer(8, GL_4D_COLOR_TEXTURE, NULL); glFeedbackBuffer(-5, GL_2D, fb);
    glRenderMode(GL_FEEDBACK); glRenderMode(GL_RENDER);
    glFeedbackBuffer(8, GL_4D_COLOR_TEXTURE, fb); glRenderMode(GL_FEEDBACK);
    glEvalMesh2(GL_FILL, 0, 8, 0, 8); glPassThrough(NAN);
    glBegin(GL_TRIANGLES); glVertex3f(NAN,0,0); glVertex4f(1,1,0,0); glVertex3f(1e38f,-1e38f,0); glEnd();
    glBitmap(1, 1, 0, 0, 0, 0, NULL); glDrawPixels(1, 1, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    printf("feedback overflow %d\n", glRenderMode(GL_RENDER));
    glSelectBuffer(4, NULL); glRenderMode(GL_SELECT); glRenderMode(GL_RENDER); glSelectBuffer(-1, sb);
    glSelectBuffer(4, sb); glRenderMode(GL_SELECT);
    for (i = 0; i < 100; i++) { glPushName(i); glRectf(-1, -1, 1, 1); }
    for (i = 0; i < 100; i++) glPopName();
    glLoadName(1); glRasterPos4f(NAN, 0, 0, 1);
    glRenderMode(GL_RENDER); glRenderMode(GL_SELECT); glRenderMode(GL_FEEDBACK); glRenderMode(GL_RENDER);
    glGetError(); }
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
  /* rectangle textures: NULL pixels, huge and negative sizes, a depth rectangle that
   * compares, non-finite and huge unnormalized coordinates in every wrap mode */
  glTexImage2D(GL_TEXTURE_RECTANGLE_ARB,0,GL_RGBA,0x7fffffff,3,0,GL_RGBA,GL_UNSIGNED_BYTE,buf);
  glTexImage2D(GL_TEXTURE_RECTANGLE_ARB,0x7fffffff,GL_RGBA,-1,-1,0,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glTexImage2D(GL_PROXY_TEXTURE_RECTANGLE_ARB,0,GL_RGBA,16384,16384,0,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glTexParameteriv(GL_TEXTURE_RECTANGLE_ARB,GL_TEXTURE_WRAP_S,NULL);
  glTexImage2D(GL_TEXTURE_RECTANGLE_ARB,0,GL_RGBA,3,5,0,GL_RGBA,GL_UNSIGNED_BYTE,NULL);
  glEnable(GL_TEXTURE_RECTANGLE_ARB);
  for (i = 0; i < 6; i++) {
    GLenum wraps[3] = {GL_CLAMP, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
    if (i == 3) {
      glTexImage2D(GL_TEXTURE_RECTANGLE_ARB,0,GL_DEPTH_COMPONENT,3,5,0,GL_DEPTH_COMPONENT,GL_FLOAT,NULL);
      glTexParameteri(GL_TEXTURE_RECTANGLE_ARB,GL_TEXTURE_COMPARE_MODE,GL_COMPARE_R_TO_TEXTURE);
    }
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB,GL_TEXTURE_WRAP_S,(GLint)wraps[i%3]); glTexParameteri(GL_TEXTURE_RECTANGLE_ARB,GL_TEXTURE_WRAP_T,(GLint)wraps[(i+1)%3]);
    glTexParameteri(GL_TEXTURE_RECTANGLE_ARB,GL_TEXTURE_MIN_FILTER,i%2?GL_NEAREST:GL_LINEAR);
    glBegin(GL_TRIANGLES);
    glTexCoord3f(NAN,INFINITY,NAN); glVertex2f(-1,-1); glTexCoord2f(1e30f,-1e30f); glVertex2f(1,-1); glTexCoord4f(1,1,0,0); glVertex2f(0,1);
    glTexCoord2f(-INFINITY,3e9f); glVertex2f(-1,1); glTexCoord2f(2e9f,-2e9f); glVertex2f(1,1); glTexCoord4f(1,1,0,NAN); glVertex2f(0,-1);
    glEnd();
  }
  glDisable(GL_TEXTURE_RECTANGLE_ARB);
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
