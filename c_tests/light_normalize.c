/* light_normalize: GL_NORMALIZE and GL_RESCALE_NORMAL. Columns: neither,
 * GL_RESCALE_NORMAL, GL_NORMALIZE, both. Rows (top first): a unit sphere
 * drawn with glScalef(0.5) (uniform: the transformed normals have length 2,
 * too bright without help; rescale and normalize both fix it); the sphere
 * with glScalef(0.7, 0.3, 0.5) (non-uniform: rescale uses the inverse's third
 * row, only normalize gives unit normals); a strip with normals of length
 * 2.5 under the identity modelview (rescale changes nothing, normalize fixes
 * it). Directional light from the upper left plus specular. */
#include "common.h"

#include "light_common.h"

static void long_normals(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 16; i++) {
        float t = -1.2f + 2.4f * i / 16;
        float nx = sinf(t), nz = cosf(t);
        glNormal3f(2.5f * nx, 0.0f, 2.5f * nz);
        glVertex3f(0.6f * t, 0.5f, 0.3f * nz);
        glVertex3f(0.6f * t, -0.5f, 0.3f * nz);
    }
    glEnd();
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    int row, col;

    start();
    glEnable(GL_LIGHT0);
    light4(GL_LIGHT0, GL_POSITION, -1.0f, 1.0f, 1.0f, 0.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.6f, 0.6f, 0.6f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.6f, 0.6f, 0.6f, 1.0f);
    model_ambient(0.1f, 0.1f, 0.1f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.5f, 0.7f, 0.9f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.5f, 0.5f, 0.5f, 1.0f);
    glMaterialf(GL_FRONT, GL_SHININESS, 20.0f);

    for (row = 0; row < 3; row++) {
        for (col = 0; col < 4; col++) {
            panel(col * 80, 160 - row * 80, 80, 80);
            if (col & 1)
                glEnable(GL_RESCALE_NORMAL);
            else
                glDisable(GL_RESCALE_NORMAL);
            if (col & 2)
                glEnable(GL_NORMALIZE);
            else
                glDisable(GL_NORMALIZE);
            glTranslatef(0.0f, 0.0f, -1.6f);
            if (row == 0) {
                glScalef(0.5f, 0.5f, 0.5f);
                sphere(1.0f, 32, 24);
            } else if (row == 1) {
                glScalef(0.7f, 0.3f, 0.5f);
                sphere(1.0f, 32, 24);
            } else {
                long_normals();
            }
        }
    }

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
