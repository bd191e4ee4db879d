#!/usr/bin/env python3
"""Renders one scene of scenes.py with MuJoCo on OSMesa and writes its images.

    MUJOCO_GL=osmesa python3 render.py SCENE OUTDIR

Which libOSMesa renders is the loader's choice: PyOpenGL's osmesa platform loads
`libOSMesa.so` (then `libOSMesa.so.8`, ...) by name with RTLD_GLOBAL, so
LD_LIBRARY_PATH=<softgl>/target/softgl/lib picks softgl and, without it, Debian's Mesa
(/usr/lib/x86_64-linux-gnu/libOSMesa.so.8; GALLIUM_DRIVER picks llvmpipe or softpipe).
MuJoCo does not link any GL library: mjr_makeContext fills its function pointers
(glad, src/render/glad/glad.c) through the first of eglGetProcAddress,
OSMesaGetProcAddress and glXGetProcAddressARB that dlsym finds in the process's global
scope (dlopen(NULL)), else through the platform library dl_iterate_phdr finds loaded.
Under osmesa that is OSMesaGetProcAddress of the libOSMesa PyOpenGL loaded, so every
gl* call of MuJoCo's lands there. This script repeats that search and prints where the
function came from ("getprocaddress:"), the GL libraries mapped into the process
("gl_library:"), and GL_VENDOR / GL_RENDERER / GL_VERSION / GL_MAX_SAMPLES read
through that very function, as MuJoCo reads them, so the caller can check the run used the library it
meant.

Writes into OUTDIR, for the scene's passes:
  color.png         mujoco.Renderer's RGB image (8-bit RGB PNG, top row first)
  depth.pfm         its depth pass: metres per pixel, float32 (PFM: grey "Pf",
                    little-endian, bottom row first, as the format says)
  segmentation.png  its segmentation pass: R,G = object id + 1 (low, high byte),
                    B = object type + 1 (0, 0, 0 is the background)
  overlay.png       the low-level API's image (mjr_render, mjr_overlay, mjr_text,
                    mjr_rectangle, mjr_readPixels), top row first
  overlay_depth.pfm its raw depth buffer (0..1) from mjr_readPixels
PNGs are written with numpy and zlib (no PIL). Prints "gl_error: <pass> 0x...." when
glGetError is not GL_NO_ERROR after a pass, and "wrote: <file>" per image.
"""

import ctypes
import os
import struct
import sys
import zlib

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import scenes  # noqa: E402

GL_NO_ERROR = 0
GL_VENDOR, GL_RENDERER, GL_VERSION = 0x1F00, 0x1F01, 0x1F02
GL_MAX_SAMPLES = 0x8D57


def write_png(path, image):
    """8-bit RGB or RGBA, rows top first, no filtering."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    height, width, channels = image.shape
    colour_type = {3: 2, 4: 6}[channels]
    raw = b"".join(b"\x00" + image[y].tobytes() for y in range(height))

    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    header = struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header)
                + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def write_pfm(path, depth_top_first):
    """Greyscale float32 PFM, little-endian (negative scale), bottom row first."""
    depth = np.ascontiguousarray(np.flipud(depth_top_first), dtype="<f4")
    height, width = depth.shape
    with open(path, "wb") as f:
        f.write(f"Pf\n{width} {height}\n-1.0\n".encode() + depth.tobytes())


class DlInfo(ctypes.Structure):
    _fields_ = [("dli_fname", ctypes.c_char_p), ("dli_fbase", ctypes.c_void_p),
                ("dli_sname", ctypes.c_char_p), ("dli_saddr", ctypes.c_void_p)]


def mujoco_getprocaddress():
    """The GetProcAddress MuJoCo's glad loader picks (its first, global-scope search),
    and the file it comes from."""
    process = ctypes.CDLL(None)
    libc = ctypes.CDLL("libc.so.6")
    libc.dladdr.argtypes = [ctypes.c_void_p, ctypes.POINTER(DlInfo)]
    for name in ("eglGetProcAddress", "OSMesaGetProcAddress", "glXGetProcAddressARB"):
        try:
            func = getattr(process, name)
        except AttributeError:
            continue
        info = DlInfo()
        libc.dladdr(ctypes.cast(func, ctypes.c_void_p), ctypes.byref(info))
        path = os.path.realpath(info.dli_fname.decode()) if info.dli_fname else "?"
        func.restype = ctypes.c_void_p
        func.argtypes = [ctypes.c_char_p]
        return name, path, func
    raise SystemExit("error: no eglGetProcAddress, OSMesaGetProcAddress or "
                     "glXGetProcAddressARB in the process (MuJoCo would search loaded "
                     "libraries next)")


class Gl:
    """glGetString and glGetError through the GetProcAddress MuJoCo uses."""

    def __init__(self, getprocaddress):
        def load(name, restype, *argtypes):
            address = getprocaddress(name.encode())
            if not address:
                raise SystemExit(f"error: GetProcAddress({name}) is NULL")
            return ctypes.CFUNCTYPE(restype, *argtypes)(address)

        self.get_string = load("glGetString", ctypes.c_char_p, ctypes.c_uint)
        self.get_error = load("glGetError", ctypes.c_uint)
        self.get_integer = load("glGetIntegerv", None, ctypes.c_uint,
                                ctypes.POINTER(ctypes.c_int))

    def report(self):
        for key, enum in (("GL_VENDOR", GL_VENDOR), ("GL_RENDERER", GL_RENDERER),
                          ("GL_VERSION", GL_VERSION)):
            value = self.get_string(enum)
            print(f"{key}: {value.decode() if value else '(null)'}", flush=True)
        # MuJoCo clamps offsamples to it (0 where multisampling is missing).
        samples = ctypes.c_int(-1)
        self.get_integer(GL_MAX_SAMPLES, ctypes.byref(samples))
        self.get_error()  # GL_INVALID_ENUM where the name is unknown
        print(f"GL_MAX_SAMPLES: {samples.value}", flush=True)

    def check(self, what):
        errors = []
        while len(errors) < 8:
            error = self.get_error()
            if error == GL_NO_ERROR:
                break
            errors.append(f"0x{error:04x}")
        if errors:
            print(f"gl_error: {what} {' '.join(errors)}", flush=True)


def gl_libraries():
    """The GL implementation libraries mapped into this process."""
    names = ("libOSMesa", "libGL.", "libGLX", "libEGL", "libOpenGL", "libglapi",
             "libgallium", "swrast_dri", "libGLdispatch")
    found = []
    with open("/proc/self/maps") as maps:
        for line in maps:
            path = line.split()[-1] if "/" in line else ""
            if any(n in os.path.basename(path) for n in names) and path not in found:
                found.append(path)
    return found


def free_camera(spec):
    import mujoco
    camera = mujoco.MjvCamera()
    camera.type = mujoco.mjtCamera.mjCAMERA_FREE
    camera.lookat[:] = spec["lookat"]
    camera.distance = spec["distance"]
    camera.azimuth = spec["azimuth"]
    camera.elevation = spec["elevation"]
    return camera


def segmentation_png(seg):
    ids = seg[:, :, 0].astype(np.int64) + 1
    types = seg[:, :, 1].astype(np.int64) + 1
    out = np.zeros(seg.shape[:2] + (3,), np.uint8)
    out[:, :, 0] = ids & 0xFF
    out[:, :, 1] = (ids >> 8) & 0xFF
    out[:, :, 2] = types & 0xFF
    return out


def render_with_renderer(model, data, scene, outdir, gl):
    import mujoco
    camera = free_camera(scene["camera"])
    renderer = mujoco.Renderer(model, height=scenes.HEIGHT, width=scenes.WIDTH)
    gl.check("mjr_makeContext")
    for what in scene["passes"]:
        renderer.disable_depth_rendering()
        renderer.disable_segmentation_rendering()
        if what == "depth":
            renderer.enable_depth_rendering()
        elif what == "segmentation":
            renderer.enable_segmentation_rendering()
        renderer.update_scene(data, camera=camera)
        image = renderer.render()
        gl.check(what)
        write_pass(outdir, what, image)
    renderer.close()


def render_gymnasium(scene, outdir, gl):
    """The environment's render() in each pass's render mode (one environment each)."""
    import gymnasium

    for what in scene["passes"]:
        mode = {"color": "rgb_array", "depth": "depth_array"}[what]
        env = gymnasium.make(scene["gym"], render_mode=mode, width=scenes.WIDTH,
                             height=scenes.HEIGHT)
        env.reset(seed=3)
        for _ in range(5):
            env.step(np.zeros(env.action_space.shape))
        image = env.render()
        gl.check(what)
        write_pass(outdir, what, image)
        env.close()


def write_pass(outdir, what, image):
    """Writes a colour, depth or segmentation pass's image as its file."""
    if what == "color":
        path = os.path.join(outdir, "color.png")
        write_png(path, image)
    elif what == "depth":
        path = os.path.join(outdir, "depth.pfm")
        write_pfm(path, image)
    else:
        path = os.path.join(outdir, "segmentation.png")
        write_png(path, segmentation_png(image))
    print(f"wrote: {path}", flush=True)


def render_overlay(model, data, scene, outdir, gl, context):
    import mujoco
    width, height = scenes.WIDTH, scenes.HEIGHT
    con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
    mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, con)
    gl.check("mjr_makeContext")
    scn = mujoco.MjvScene(model, maxgeom=1000)
    option, perturb = mujoco.MjvOption(), mujoco.MjvPerturb()
    camera = free_camera(scene["camera"])
    mujoco.mjv_updateScene(model, data, option, perturb, camera,
                           mujoco.mjtCatBit.mjCAT_ALL, scn)
    viewport = mujoco.MjrRect(0, 0, width, height)
    mujoco.mjr_render(viewport, scn, con)
    mujoco.mjr_rectangle(mujoco.MjrRect(20, 20, 90, 40), 0.2, 0.3, 0.9, 0.6)
    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_NORMAL, mujoco.mjtGridPos.mjGRID_TOPLEFT,
                       viewport, "softgl\nMuJoCo test", "overlay\n0.25", con)
    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_BIG, mujoco.mjtGridPos.mjGRID_BOTTOMRIGHT,
                       viewport, "Big", "text", con)
    mujoco.mjr_text(mujoco.mjtFont.mjFONT_SHADOW, "shadow font", con, 0.5, 0.55,
                    1.0, 0.9, 0.2)
    rgb = np.zeros((height, width, 3), np.uint8)
    depth = np.zeros((height, width), np.float32)
    mujoco.mjr_readPixels(rgb, depth, viewport, con)
    gl.check("overlay")
    # mjr_readPixels gives rows bottom first.
    path = os.path.join(outdir, "overlay.png")
    write_png(path, np.flipud(rgb))
    print(f"wrote: {path}", flush=True)
    path = os.path.join(outdir, "overlay_depth.pfm")
    write_pfm(path, np.flipud(depth))
    print(f"wrote: {path}", flush=True)
    con.free()


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in scenes.SCENES:
        raise SystemExit(f"usage: render.py {{{','.join(scenes.SCENES)}}} OUTDIR")
    name, outdir = sys.argv[1], sys.argv[2]
    os.makedirs(outdir, exist_ok=True)
    os.environ.setdefault("MUJOCO_GL", "osmesa")
    import mujoco
    print(f"mujoco: {mujoco.__version__}", flush=True)
    scene = scenes.SCENES[name]

    # A context of the same kind made current first, so the GL strings are printed
    # even when mjr_makeContext then refuses the implementation.
    context = mujoco.GLContext(scenes.WIDTH, scenes.HEIGHT)
    context.make_current()
    symbol, path, getprocaddress = mujoco_getprocaddress()
    print(f"getprocaddress: {symbol} {path}", flush=True)
    for library in gl_libraries():
        print(f"gl_library: {library}", flush=True)
    gl = Gl(getprocaddress)
    gl.report()

    if "gym" in scene:
        render_gymnasium(scene, outdir, gl)
        context.free()
        return
    model = mujoco.MjModel.from_xml_string(scene["xml"])
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    if scene["passes"] == ("overlay",):
        render_overlay(model, data, scene, outdir, gl, context)
    else:
        render_with_renderer(model, data, scene, outdir, gl)
    context.free()


if __name__ == "__main__":
    main()
