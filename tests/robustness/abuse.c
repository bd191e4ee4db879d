/* abuse: bad input from C that must never crash softgl (it would crash some GL
 * implementations, so it is not compared with Mesa): calls without a context, NULL
 * arrays, NaN/Inf/w=0 coordinates, overflowing sizes, a million-vertex strip, deep
 * stacks, a self-calling list, stale and garbage context handles. */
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
  glFinish();
  printf("final error %x\n", glGetError());
  OSMesaMakeCurrent(c, NULL, GL_UNSIGNED_BYTE, w, h);
  OSMesaMakeCurrent((OSMesaContext)0x1234, buf, GL_UNSIGNED_BYTE, w, h);
  OSMesaDestroyContext((OSMesaContext)0x1234);
  OSMesaDestroyContext(c); OSMesaDestroyContext(c);
  glClear(GL_COLOR_BUFFER_BIT);
  printf("survived\n");
  return 0;}
