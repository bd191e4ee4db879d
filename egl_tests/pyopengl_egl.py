"""PyOpenGL 4 on EGL (PYOPENGL_PLATFORM=egl): a surfaceless-display pbuffer, a smooth
triangle read back with glReadPixels and written as a PAM (bottom row first), then
GL_KHR_debug as PyOpenGL uses it and as programs do.

usage: python3 pyopengl_egl.py OUT.pam

PyOpenGL 4 checks GL errors through GL_KHR_debug where a context offers it: it enables
GL_DEBUG_OUTPUT and GL_DEBUG_OUTPUT_SYNCHRONOUS, installs its own callback and raises
GLError from it. The script prints which checking PyOpenGL chose, the state it set and
the errors it raised; then it hands debug output back (use_debug_output(False)) and
installs a callback of its own, printing each message's fields (and, for errors, the
text up to its "(": "GL_INVALID_ENUM in glEnable").

Prints "GL_RENDERER: ..." on stderr; stdout is compared with Mesa's.
"""
import ctypes
import sys

from OpenGL import EGL
from OpenGL import GL
from OpenGL import dispatch
from OpenGL.GL import *  # noqa: F401,F403 (the GL API, as programs use it)
from OpenGL.error import GLError

WIDTH, HEIGHT = 64, 48
out = sys.argv[1]


def egl_setup():
    display = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(display, ctypes.pointer(major), ctypes.pointer(minor)):
        raise SystemExit("eglInitialize failed")
    attribs = [
        EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT,
        EGL.EGL_RED_SIZE, 8, EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8,
        EGL.EGL_ALPHA_SIZE, 8, EGL.EGL_DEPTH_SIZE, 24,
        EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT,
        EGL.EGL_NONE,
    ]
    config = EGL.EGLConfig()
    count = EGL.EGLint()
    array = (EGL.EGLint * len(attribs))(*attribs)
    if not EGL.eglChooseConfig(display, array, ctypes.pointer(config), 1, ctypes.pointer(count)) or count.value < 1:
        raise SystemExit("no config")
    surface_attribs = (EGL.EGLint * 5)(EGL.EGL_WIDTH, WIDTH, EGL.EGL_HEIGHT, HEIGHT, EGL.EGL_NONE)
    surface = EGL.eglCreatePbufferSurface(display, config, surface_attribs)
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    context = EGL.eglCreateContext(display, config, EGL.EGL_NO_CONTEXT, None)
    if not context or not EGL.eglMakeCurrent(display, surface, surface, context):
        raise SystemExit("no context")
    return display


def draw():
    glViewport(0, 0, WIDTH, HEIGHT)
    glClearColor(0.1, 0.2, 0.3, 1.0)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glShadeModel(GL_SMOOTH)
    glBegin(GL_TRIANGLES)
    glColor3f(1.0, 0.0, 0.0)
    glVertex2f(-0.8, -0.8)
    glColor3f(0.0, 1.0, 0.0)
    glVertex2f(0.8, -0.6)
    glColor3f(0.0, 0.0, 1.0)
    glVertex2f(0.0, 0.8)
    glEnd()
    glFinish()
    pixels = glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE)
    with open(out, "wb") as f:
        f.write(
            b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n"
            % (WIDTH, HEIGHT)
        )
        rows = bytes(pixels)
        stride = WIDTH * 4
        for y in reversed(range(HEIGHT)):
            f.write(rows[y * stride:(y + 1) * stride])


def expect_error(what, call):
    try:
        call()
    except GLError as e:
        print(f"{what}: GLError {e.err}")
        return
    print(f"{what}: no GLError")


NAMES = {
    GL_DEBUG_SOURCE_API: "API",
    GL_DEBUG_SOURCE_APPLICATION: "APPLICATION",
    GL_DEBUG_SOURCE_THIRD_PARTY: "THIRD_PARTY",
    GL_DEBUG_TYPE_ERROR: "ERROR",
    GL_DEBUG_TYPE_MARKER: "MARKER",
    GL_DEBUG_TYPE_OTHER: "OTHER",
    GL_DEBUG_TYPE_PUSH_GROUP: "PUSH_GROUP",
    GL_DEBUG_TYPE_POP_GROUP: "POP_GROUP",
    GL_DEBUG_SEVERITY_HIGH: "HIGH",
    GL_DEBUG_SEVERITY_MEDIUM: "MEDIUM",
    GL_DEBUG_SEVERITY_LOW: "LOW",
    GL_DEBUG_SEVERITY_NOTIFICATION: "NOTIFICATION",
}
messages = []


def on_message(source, kind, ident, severity, length, message, user):
    text = ctypes.string_at(message, length).decode()
    # An error's text after its "(" is each implementation's own, and so its length.
    size = f"length {length} "
    if kind == GL_DEBUG_TYPE_ERROR:
        text = text.split("(")[0]
        size = ""
    messages.append(
        f"{NAMES.get(source, source)} {NAMES.get(kind, kind)} id {ident} "
        f"{NAMES.get(severity, severity)} {size}\"{text}\""
    )


def flush(what):
    for m in messages:
        print(f"  {what}: {m}")
    messages.clear()


def main():
    egl_setup()
    renderer = glGetString(GL_RENDERER).decode()
    extensions = glGetString(GL_EXTENSIONS).decode().split()
    print("GL_KHR_debug listed:", "GL_KHR_debug" in extensions)
    draw()
    print("PyOpenGL error checking:", dispatch.error_checking_mode())
    print(
        "debug output %d, synchronous %d"
        % (glIsEnabled(GL_DEBUG_OUTPUT), glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS))
    )
    print("a callback installed:", bool(glGetPointerv(GL_DEBUG_CALLBACK_FUNCTION)))
    expect_error("glEnable(0x1234)", lambda: glEnable(0x1234))
    expect_error("glViewport(0, 0, -1, -1)", lambda: glViewport(0, 0, -1, -1))
    expect_error("glPopDebugGroup()", glPopDebugGroup)
    expect_error("glGetObjectLabel(GL_TEXTURE, 999)", lambda: glGetObjectLabel(GL_TEXTURE, 999, 16, None, ctypes.create_string_buffer(16)))
    print("glGetError after them:", glGetError())

    # The program's own callback, once PyOpenGL has let go of debug output.
    print("use_debug_output(False):", dispatch.use_debug_output(False))
    print("debug output %d, synchronous %d" % (glIsEnabled(GL_DEBUG_OUTPUT), glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS)))
    callback = GL.GLDEBUGPROC(on_message)
    glDebugMessageCallback(callback, None)
    glEnable(GL_DEBUG_OUTPUT)
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_MARKER, 42, GL_DEBUG_SEVERITY_HIGH, -1, b"hello from python")
    flush("insert")
    # PyOpenGL turned notifications off (it wants only errors).
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, None, GL_TRUE)
    glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 7, -1, b"a group")
    glPopDebugGroup()
    flush("group")
    expect_error("glEnable(0x1234) with our callback", lambda: glEnable(0x1234))
    flush("error")
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_HIGH, 0, None, GL_FALSE)
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 1, GL_DEBUG_SEVERITY_HIGH, -1, b"filtered")
    glDebugMessageInsert(GL_DEBUG_SOURCE_THIRD_PARTY, GL_DEBUG_TYPE_OTHER, 2, GL_DEBUG_SEVERITY_MEDIUM, -1, b"medium")
    flush("HIGH off")

    # Labels.
    texture = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, texture)
    glObjectLabel(GL_TEXTURE, texture, -1, b"python texture")
    label = ctypes.create_string_buffer(64)
    length = GLsizei(-1)
    glGetObjectLabel(GL_TEXTURE, texture, 64, ctypes.byref(length), label)
    print("texture label:", length.value, label.value.decode())

    glDebugMessageCallback(GL.GLDEBUGPROC(), None)
    glDebugMessageInsert(GL_DEBUG_SOURCE_APPLICATION, GL_DEBUG_TYPE_OTHER, 3, GL_DEBUG_SEVERITY_MEDIUM, -1, b"logged")
    print("GL_DEBUG_LOGGED_MESSAGES", glGetIntegerv(GL_DEBUG_LOGGED_MESSAGES))
    print("GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH", glGetIntegerv(GL_DEBUG_NEXT_LOGGED_MESSAGE_LENGTH))
    print("GL_MAX_DEBUG_MESSAGE_LENGTH", glGetIntegerv(GL_MAX_DEBUG_MESSAGE_LENGTH))
    print("GL_MAX_LABEL_LENGTH", glGetIntegerv(GL_MAX_LABEL_LENGTH))
    print("GL_DEBUG_GROUP_STACK_DEPTH", glGetIntegerv(GL_DEBUG_GROUP_STACK_DEPTH))
    print("GL_CONTEXT_FLAGS", glGetIntegerv(GL_CONTEXT_FLAGS))
    sys.stdout.flush()
    print("GL_RENDERER:", renderer, file=sys.stderr)


main()
