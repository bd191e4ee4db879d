/* lecture_light: the lecture's light and material snippets (Wykład 4,
 * "parametry źródła światła" and "parametry materiału"), compiled verbatim:
 * a positional light P with ambient E_a, diffuse E_d and specular E_s far
 * above 1.0, and the material m_a, m_d, m_s with shininess s = 20 set with
 * glMateriali. The light is set after the view transform (fixed to the
 * scene, as the lecture's "uwagi ogólne" say). Colours saturate per vertex;
 * only where n.L <= 0 (ambient only) or channels with small factors show
 * gradients. Scene: two spheres and a floor. */
#include "common.h"

#include "light_common.h"

static void lecture_light(void)
{
float P[4] = {1.0, 3.0, 5.0, 1.0}; //wektor położenia źródła światła
float E_a[4] = {1.0, 2.0, 3.0, 1.0}; //wektor ambient
float E_d[4] = {10.0, 70.0, 0.0, 1.0}; //wektor diffuse
float E_s[4] = {15.0, 30.0, 5.0, 1.0}; //wektor specular

glEnable(GL_LIGHT0); //włączenie źródła światła
glLightfv(GL_LIGHT0, GL_POSITION, P);
glLightfv(GL_LIGHT0, GL_AMBIENT, E_a);
glLightfv(GL_LIGHT0, GL_DIFFUSE, E_d);
glLightfv(GL_LIGHT0, GL_SPECULAR, E_s);
}

static void lecture_material(void)
{
float m_a[4] = {1.0, 1.0, 1.0, 1.0}; //ambient materiału
float m_d[4] = {0.5, 1.0, 1.0, 1.0}; //diffuse materiału
float m_s[4] = {0.7, 0.5, 0.2, 1.0}; //specular materiału
int s = 20; //wykładnik potęgowy dla odbicia zwierciadlanego

glMaterialfv(GL_FRONT, GL_AMBIENT, m_a);
glMaterialfv(GL_FRONT, GL_DIFFUSE, m_d);
glMaterialfv(GL_FRONT, GL_SPECULAR, m_s);
glMateriali(GL_FRONT, GL_SHININESS, s);
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(W, H);

    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);

    /* Left half: the lecture's light and material as they are. */
    panel(0, 0, 160, 240);
    glTranslatef(0.0f, -0.5f, -6.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    lecture_light();
    lecture_material();
    floor_plane(4.0f, 4.0f, 32, 32);
    glPushMatrix();
    glTranslatef(0.0f, 1.0f, 0.0f);
    sphere(1.0f, 40, 30);
    glPopMatrix();

    /* Right half: the same light scaled down by 1/70 so the terms show, with
     * the lecture's material; the light is fixed to the eye instead. */
    panel(160, 0, 160, 240);
    {
        float P[4] = { 1.0f, 3.0f, 5.0f, 1.0f };
        float E_a[4] = { 1.0f / 70, 2.0f / 70, 3.0f / 70, 1.0f };
        float E_d[4] = { 10.0f / 70, 70.0f / 70, 0.0f, 1.0f };
        float E_s[4] = { 15.0f / 70, 30.0f / 70, 5.0f / 70, 1.0f };
        glLightfv(GL_LIGHT0, GL_POSITION, P);
        glLightfv(GL_LIGHT0, GL_AMBIENT, E_a);
        glLightfv(GL_LIGHT0, GL_DIFFUSE, E_d);
        glLightfv(GL_LIGHT0, GL_SPECULAR, E_s);
    }
    glTranslatef(0.0f, -0.5f, -6.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    floor_plane(4.0f, 4.0f, 32, 32);
    glTranslatef(0.0f, 1.0f, 0.0f);
    sphere(1.0f, 40, 30);

    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
