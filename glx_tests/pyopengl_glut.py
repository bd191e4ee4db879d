"""PyOpenGL with freeglut and GLU: one lit gluSphere in a 160x120 single-buffered window,
read back with glReadPixels and written as a PPM (bottom row first, as GL reads).

usage: python3 pyopengl_glut.py OUT.ppm

Prints "GL_RENDERER: ..." on success; on a Python exception in the display callback
(which freeglut's main loop would otherwise swallow, looping forever) prints it and
exits with status 1.
"""
import os
import sys
import traceback

from OpenGL.GL import *  # noqa: F401,F403 (the GL API, as programs use it)
from OpenGL.GLU import *  # noqa: F401,F403
from OpenGL.GLUT import *  # noqa: F401,F403

WIDTH, HEIGHT = 160, 120
out = sys.argv[1]


def display():
    try:
        glClearColor(0.1, 0.2, 0.3, 1.0)
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
        glMatrixMode(GL_PROJECTION)
        glLoadIdentity()
        gluPerspective(40.0, WIDTH / HEIGHT, 1.0, 20.0)
        glMatrixMode(GL_MODELVIEW)
        glLoadIdentity()
        gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)
        glEnable(GL_DEPTH_TEST)
        glEnable(GL_LIGHTING)
        glEnable(GL_LIGHT0)
        quadric = gluNewQuadric()
        gluSphere(quadric, 1.2, 24, 16)
        gluDeleteQuadric(quadric)
        glFinish()
        renderer = glGetString(GL_RENDERER).decode()
        pixels = glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGB, GL_UNSIGNED_BYTE)
        with open(out, "wb") as f:
            f.write(b"P6\n%d %d\n255\n" % (WIDTH, HEIGHT))
            f.write(bytes(pixels))
        print("GL_RENDERER:", renderer)
        status = 0
    except Exception:
        traceback.print_exc()
        status = 1
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(status)


glutInit(sys.argv[:1])
glutInitDisplayMode(GLUT_RGB | GLUT_DEPTH | GLUT_SINGLE)
glutInitWindowSize(WIDTH, HEIGHT)
glutCreateWindow(b"pyopengl glut")
glutDisplayFunc(display)
glutMainLoop()
