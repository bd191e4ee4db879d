/* vertex_forms: every glVertex{2,3,4}{s,i,f,d}[v], glRect{s,i,f,d}[v] and
 * glColor{3,4}{b,s,i,f,d,ub,us,ui}[v] entry point. The current colour after
 * each glColor call is printed (normalisation of integer forms) and used to
 * fill a rectangle whose centre pixel is read back. */
#include "common.h"
#include <limits.h>

static int slot;

/* Fills the next 20x20 cell of the colour grid with the current colour and
 * prints the current colour and the pixel drawn. */
static void show(const char *name)
{
    GLfloat c[4];
    unsigned char px[4];
    char label[64];
    int x = 160 + (slot % 8) * 20, y = 240 - 20 - (slot / 8) * 20;
    glGetFloatv(GL_CURRENT_COLOR, c);
    sprintf(label, "%-12s current", name);
    ct_print_floats(label, c, 4);
    glRecti(x + 1, y + 1, x + 19, y + 19);
    glReadPixels(x + 10, y + 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    sprintf(label, "%-12s pixel", name);
    ct_print_bytes(label, px, 4);
    slot++;
}

int main(int argc, char **argv)
{
    const char *out = ct_path(argc, argv);
    ct_window win = ct_open(320, 240);
    int i;

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ct_pixel_projection(0, 0, 320, 240);

    /* glColor forms. */
    {
        GLbyte b[4] = { 127, 64, -128, 0 };
        GLshort s[4] = { 32767, 16384, -32768, 100 };
        GLint iv[4] = { INT_MAX, INT_MAX / 2, INT_MIN, 1 << 24 };
        GLfloat f[4] = { 0.25f, 0.5f, 0.75f, 0.125f };
        GLdouble d[4] = { 0.1, 0.9, 1.0, 0.3 };
        GLubyte ub[4] = { 255, 128, 1, 200 };
        GLushort us[4] = { 65535, 32768, 256, 1000 };
        GLuint ui[4] = { 0xFFFFFFFFu, 0x80000000u, 0x01000000u, 0x40000000u };
        glColor3b(b[0], b[1], b[2]); show("glColor3b");
        glColor3bv(b + 1); show("glColor3bv");
        glColor4b(b[0], b[1], b[2], b[1]); show("glColor4b");
        glColor4bv(b); show("glColor4bv");
        glColor3s(s[0], s[1], s[2]); show("glColor3s");
        glColor3sv(s + 1); show("glColor3sv");
        glColor4s(s[0], s[1], s[2], s[1]); show("glColor4s");
        glColor4sv(s); show("glColor4sv");
        glColor3i(iv[0], iv[1], iv[2]); show("glColor3i");
        glColor3iv(iv + 1); show("glColor3iv");
        glColor4i(iv[0], iv[1], iv[2], iv[1]); show("glColor4i");
        glColor4iv(iv); show("glColor4iv");
        glColor3f(f[0], f[1], f[2]); show("glColor3f");
        glColor3fv(f + 1); show("glColor3fv");
        glColor4f(f[0], f[1], f[2], f[1]); show("glColor4f");
        glColor4fv(f); show("glColor4fv");
        glColor3d(d[0], d[1], d[2]); show("glColor3d");
        glColor3dv(d + 1); show("glColor3dv");
        glColor4d(d[0], d[1], d[2], d[1]); show("glColor4d");
        glColor4dv(d); show("glColor4dv");
        glColor3ub(ub[0], ub[1], ub[2]); show("glColor3ub");
        glColor3ubv(ub + 1); show("glColor3ubv");
        glColor4ub(ub[0], ub[1], ub[2], ub[1]); show("glColor4ub");
        glColor4ubv(ub); show("glColor4ubv");
        glColor3us(us[0], us[1], us[2]); show("glColor3us");
        glColor3usv(us + 1); show("glColor3usv");
        glColor4us(us[0], us[1], us[2], us[1]); show("glColor4us");
        glColor4usv(us); show("glColor4usv");
        glColor3ui(ui[0], ui[1], ui[2]); show("glColor3ui");
        glColor3uiv(ui + 1); show("glColor3uiv");
        glColor4ui(ui[0], ui[1], ui[2], ui[1]); show("glColor4ui");
        glColor4uiv(ui); show("glColor4uiv");
        /* glColor3 leaves alpha at 1. */
        glColor4f(0.2f, 0.2f, 0.2f, 0.2f);
        glColor3f(0.6f, 0.6f, 0.6f);
        show("3 after 4");
    }

    /* glVertex forms: one small triangle per form in the left half. */
    glColor3f(1.0f, 1.0f, 1.0f);
    for (i = 0; i < 24; i++) {
        int x = 4 + (i % 6) * 25, y = 10 + (i / 6) * 25;
        GLshort sv[3][4];
        GLint iv[3][4];
        GLfloat fv[3][4];
        GLdouble dv[3][4];
        int k;
        for (k = 0; k < 3; k++) {
            int vx = x + (k == 1 ? 20 : 0) + (k == 2 ? 10 : 0);
            int vy = y + (k == 2 ? 20 : 0);
            /* For the 4-component forms use w = 2 (coordinates doubled). */
            int w = (i % 12) >= 8 ? 2 : 1;
            sv[k][0] = (GLshort)(vx * w); sv[k][1] = (GLshort)(vy * w); sv[k][2] = 0; sv[k][3] = (GLshort)w;
            iv[k][0] = vx * w; iv[k][1] = vy * w; iv[k][2] = 0; iv[k][3] = w;
            fv[k][0] = (GLfloat)(vx * w); fv[k][1] = (GLfloat)(vy * w); fv[k][2] = 0; fv[k][3] = (GLfloat)w;
            dv[k][0] = vx * w; dv[k][1] = vy * w; dv[k][2] = 0; dv[k][3] = w;
        }
        glColor3f((i % 4) == 0 ? 1.0f : 0.3f, (i % 4) == 1 ? 1.0f : 0.3f,
                  (i % 4) == 2 ? 1.0f : 0.3f);
        glBegin(GL_TRIANGLES);
        for (k = 0; k < 3; k++) {
            /* i / 12: scalar vs vector; (i % 12) / 4: size 2, 3, 4;
             * i % 4: type s, i, f, d. */
            int size = 2 + (i % 12) / 4, vec = i / 12, type = i % 4;
            switch (size * 100 + vec * 10 + type) {
            case 200: glVertex2s(sv[k][0], sv[k][1]); break;
            case 201: glVertex2i(iv[k][0], iv[k][1]); break;
            case 202: glVertex2f(fv[k][0], fv[k][1]); break;
            case 203: glVertex2d(dv[k][0], dv[k][1]); break;
            case 210: glVertex2sv(sv[k]); break;
            case 211: glVertex2iv(iv[k]); break;
            case 212: glVertex2fv(fv[k]); break;
            case 213: glVertex2dv(dv[k]); break;
            case 300: glVertex3s(sv[k][0], sv[k][1], sv[k][2]); break;
            case 301: glVertex3i(iv[k][0], iv[k][1], iv[k][2]); break;
            case 302: glVertex3f(fv[k][0], fv[k][1], fv[k][2]); break;
            case 303: glVertex3d(dv[k][0], dv[k][1], dv[k][2]); break;
            case 310: glVertex3sv(sv[k]); break;
            case 311: glVertex3iv(iv[k]); break;
            case 312: glVertex3fv(fv[k]); break;
            case 313: glVertex3dv(dv[k]); break;
            case 400: glVertex4s(sv[k][0], sv[k][1], sv[k][2], sv[k][3]); break;
            case 401: glVertex4i(iv[k][0], iv[k][1], iv[k][2], iv[k][3]); break;
            case 402: glVertex4f(fv[k][0], fv[k][1], fv[k][2], fv[k][3]); break;
            case 403: glVertex4d(dv[k][0], dv[k][1], dv[k][2], dv[k][3]); break;
            case 410: glVertex4sv(sv[k]); break;
            case 411: glVertex4iv(iv[k]); break;
            case 412: glVertex4fv(fv[k]); break;
            case 413: glVertex4dv(dv[k]); break;
            }
        }
        glEnd();
    }

    /* glRect forms in the bottom-left strip. */
    {
        GLshort s1[2] = { 10, 120 }, s2[2] = { 30, 140 };
        GLint i1[2] = { 40, 120 }, i2[2] = { 60, 140 };
        GLfloat f1[2] = { 70.5f, 120.5f }, f2[2] = { 90.25f, 140.75f };
        GLdouble d1[2] = { 100.0, 120.0 }, d2[2] = { 120.0, 140.0 };
        glColor3f(1.0f, 0.5f, 0.0f);
        glRects(10, 150, 30, 170);
        glRecti(40, 150, 60, 170);
        glRectf(70.5f, 150.5f, 90.25f, 170.75f);
        glRectd(100.0, 150.0, 120.0, 170.0);
        glColor3f(0.0f, 0.5f, 1.0f);
        glRectsv(s1, s2);
        glRectiv(i1, i2);
        glRectfv(f1, f2);
        glRectdv(d1, d2);
        /* Reversed corners give a clockwise rectangle: culled as back face. */
        glEnable(GL_CULL_FACE);
        glColor3f(1.0f, 0.0f, 0.0f);
        glRecti(150, 200, 130, 180);
        glColor3f(0.0f, 1.0f, 0.0f);
        glRecti(130, 150, 150, 170);
        glDisable(GL_CULL_FACE);
    }
    ct_check("end");
    ct_finish(&win, out);
    return 0;
}
