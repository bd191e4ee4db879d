/* light_specular: ambient + diffuse + specular (Blinn half vector, infinite
 * viewer) with shininess 0, 5, 20 and 128 side by side. Top row: a
 * directional light from the upper right; bottom row: a positional light
 * (no attenuation) in front of each sphere. Shininess 0 makes the specular
 * term a constant m_s * l_s wherever n.L > 0. */
#include "common.h"

#include "light_common.h"

static const float shininess[4] = { 0.0f, 5.0f, 20.0f, 128.0f };

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);
    int row, i;

    start();
    glEnable(GL_LIGHT0);
    model_ambient(0.15f, 0.15f, 0.15f);
    light4(GL_LIGHT0, GL_AMBIENT, 0.1f, 0.1f, 0.1f, 1.0f);
    light4(GL_LIGHT0, GL_DIFFUSE, 0.8f, 0.8f, 0.8f, 1.0f);
    light4(GL_LIGHT0, GL_SPECULAR, 0.9f, 0.9f, 0.7f, 1.0f);
    mat4(GL_FRONT, GL_AMBIENT, 0.5f, 0.2f, 0.2f, 1.0f);
    mat4(GL_FRONT, GL_DIFFUSE, 0.6f, 0.15f, 0.1f, 1.0f);
    mat4(GL_FRONT, GL_SPECULAR, 0.8f, 0.8f, 0.8f, 1.0f);

    for (row = 0; row < 2; row++) {
        for (i = 0; i < 4; i++) {
            panel(i * 80, 120 - row * 120, 80, 120);
            if (row == 0)
                light4(GL_LIGHT0, GL_POSITION, 1.0f, 1.0f, 1.5f, 0.0f);
            else
                light4(GL_LIGHT0, GL_POSITION, -0.8f, 0.8f, -1.0f, 1.0f);
            glMaterialf(GL_FRONT, GL_SHININESS, shininess[i]);
            glTranslatef(0.0f, 0.0f, -3.0f);
            sphere(0.85f, 48, 36);
        }
    }

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
