/* tex_texgen: texture coordinate generation on lit spheres: GL_SPHERE_MAP
 * (left), GL_OBJECT_LINEAR (middle), GL_EYE_LINEAR with the plane given under
 * a rotated modelview (right), and a texture matrix on the bottom row. */
#include "tex_common.h"

#define TG_PI 3.14159265f

static void sphere(float r, int slices, int stacks)
{
    int i, j;
    for (j = 0; j < stacks; j++) {
        float a0 = TG_PI * j / stacks - TG_PI / 2;
        float a1 = TG_PI * (j + 1) / stacks - TG_PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            float b = 2.0f * TG_PI * i / slices;
            float x0 = cosf(a0) * cosf(b), y0 = sinf(a0), z0 = cosf(a0) * sinf(b);
            float x1 = cosf(a1) * cosf(b), y1 = sinf(a1), z1 = cosf(a1) * sinf(b);
            glNormal3f(x1, y1, z1);
            glVertex3f(r * x1, r * y1, r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(r * x0, r * y0, r * z0);
        }
        glEnd();
    }
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(240, 160);
    GLfloat light_pos[4] = {1, 1, 2, 0};
    GLfloat splane[4] = {1.5f, 0.0f, 0.5f, 0.5f};
    GLfloat tplane[4] = {0.0f, 1.5f, 0.3f, 0.5f};
    GLuint tex;
    int k;

    glClearColor(0.0f, 0.0f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    tex_upload_checker(32, 32, 8);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-3, 3, -2, 2, -5, 5);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    for (k = 0; k < 6; k++) {
        glLoadIdentity();
        if (k == 2 || k == 5) {
            glRotatef(30.0f, 0, 0, 1);
            glTexGenfv(GL_S, GL_EYE_PLANE, splane);
            glTexGenfv(GL_T, GL_EYE_PLANE, tplane);
            glLoadIdentity();
        }
        if (k >= 3) {
            glMatrixMode(GL_TEXTURE);
            glLoadIdentity();
            glTranslatef(0.3f, 0.1f, 0);
            glScalef(2.0f, 1.5f, 1);
            glMatrixMode(GL_MODELVIEW);
        }
        glTranslatef(-2.0f + (k % 3) * 2.0f, k < 3 ? 0.95f : -0.95f, 0);
        glRotatef(20.0f + k * 10, 1, 0.5f, 0);
        switch (k % 3) {
        case 0:
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
            break;
        case 1:
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_OBJECT_LINEAR);
            glTexGenfv(GL_S, GL_OBJECT_PLANE, splane);
            glTexGenfv(GL_T, GL_OBJECT_PLANE, tplane);
            break;
        default:
            glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
            glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
            break;
        }
        sphere(0.9f, 24, 16);
    }
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
