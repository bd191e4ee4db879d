/* Vertex arrays (freeglut + GLU): a lit wavy height-field mesh from glVertexPointer /
 * glNormalPointer / glColorPointer (GL_COLOR_MATERIAL) drawn with glDrawElements
 * (GL_TRIANGLES, GL_UNSIGNED_INT indices), then the same arrays again, moved and tilted,
 * without colours as GL_TRIANGLE_STRIP rows with GL_UNSIGNED_SHORT indices, scaled
 * uniformly under GL_RESCALE_NORMAL.
 *
 * usage: glut_arrays OUT.pam
 */
#include <GL/freeglut.h>
#include <GL/glu.h>
#include <math.h>
#include "common.h"

#define N 24 /* vertices per side */

static GLfloat positions[N * N][3], normals[N * N][3];
static GLubyte colours[N * N][4];
static GLuint triangles[(N - 1) * (N - 1) * 6];
static GLushort strip[2 * N];

static float height(float x, float z)
{
    return 0.25f * sinf(2.5f * x) * cosf(2.0f * z);
}

static void build_mesh(void)
{
    int i, j, k = 0;
    for (j = 0; j < N; j++)
        for (i = 0; i < N; i++) {
            float x = -1.5f + 3.0f * i / (N - 1), z = -1.5f + 3.0f * j / (N - 1);
            float dx = 0.625f * cosf(2.5f * x) * cosf(2.0f * z);
            float dz = -0.5f * sinf(2.5f * x) * sinf(2.0f * z);
            float len = sqrtf(dx * dx + 1.0f + dz * dz);
            GLfloat *p = positions[j * N + i], *n = normals[j * N + i];
            GLubyte *c = colours[j * N + i];
            p[0] = x; p[1] = height(x, z); p[2] = z;
            n[0] = -dx / len; n[1] = 1.0f / len; n[2] = -dz / len;
            c[0] = (GLubyte)(60 + 190 * i / (N - 1));
            c[1] = (GLubyte)(200 - 120 * j / (N - 1));
            c[2] = (GLubyte)(90 + 4 * ((i + j) % 10));
            c[3] = 255;
        }
    for (j = 0; j < N - 1; j++)
        for (i = 0; i < N - 1; i++) {
            GLuint a = (GLuint)(j * N + i), b = a + 1, c = a + N, d = c + 1;
            triangles[k++] = a; triangles[k++] = c; triangles[k++] = b;
            triangles[k++] = b; triangles[k++] = c; triangles[k++] = d;
        }
}

static void display(void)
{
    static const GLfloat light_pos[] = {1.0f, 3.0f, 2.0f, 0.0f};
    static const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    static const GLfloat grey_diffuse[] = {0.7f, 0.7f, 0.75f, 1.0f};
    int w = glutGet(GLUT_WINDOW_WIDTH), h = glutGet(GLUT_WINDOW_HEIGHT);
    int i, j;

    build_mesh();
    glViewport(0, 0, w, h);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / h, 0.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 3.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, white);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);

    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, positions);
    glNormalPointer(GL_FLOAT, 0, normals);

    glPushMatrix();
    glTranslatef(-0.9f, 0.0f, 0.0f);
    glRotatef(15.0f, 0.0f, 1.0f, 0.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colours);
    glDrawElements(GL_TRIANGLES, (GLsizei)(sizeof triangles / sizeof triangles[0]),
                   GL_UNSIGNED_INT, triangles);
    glDisableClientState(GL_COLOR_ARRAY);
    glDisable(GL_COLOR_MATERIAL);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.4f, 0.6f, -1.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.3f);
    glScalef(0.6f, 0.6f, 0.6f);
    glEnable(GL_RESCALE_NORMAL); /* the uniform scale would lengthen the normals */
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, grey_diffuse);
    for (j = 0; j < N - 1; j++) {
        for (i = 0; i < N; i++) {
            strip[2 * i] = (GLushort)((j + 1) * N + i);
            strip[2 * i + 1] = (GLushort)(j * N + i);
        }
        glDrawElements(GL_TRIANGLE_STRIP, 2 * N, GL_UNSIGNED_SHORT, strip);
    }
    glDisable(GL_RESCALE_NORMAL);
    glPopMatrix();
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    glutSwapBuffers();
    write_current_window(out_path);
    exit(0);
}

int main(int argc, char **argv)
{
    return glut_main(argc, argv, "softgl glut arrays", GLUT_RGB | GLUT_DOUBLE | GLUT_DEPTH, 260, 200, display);
}
