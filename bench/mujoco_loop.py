"""The bench's MuJoCo scene: a robot-learning style loop, `mujoco.Renderer` at the
bench's size with MuJoCo's own defaults (4 samples, a 4096x4096 shadow map), one
physics step and one rendered, read-back colour frame per iteration, as a pixel-based
agent's environment does.

Run as the C scenes are: `python3 bench/mujoco_loop.py WIDTH HEIGHT FRAMES OUTPUT.pam`,
with MUJOCO_GL=osmesa (LD_LIBRARY_PATH chooses softgl's libOSMesa or, without it,
Mesa's; see tests/mujoco/render.py for how MuJoCo finds its GL functions). It prints
`renderer=`, `version=` and `ms_per_frame=` (the mean of the frames after the first,
which pays for compiling and uploading) like bench.h, and writes the last frame. (Not
named mujoco.py: `import mujoco` would find this file.)
"""

import ctypes
import os
import sys
import time

os.environ.setdefault("MUJOCO_GL", "osmesa")
os.environ.setdefault("PYOPENGL_PLATFORM", "osmesa")

import mujoco  # noqa: E402

SCENE = """
<mujoco model="bench">
  <visual>
    <global offwidth="{w}" offheight="{h}"/>
  </visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512"
             rgb1=".2 .3 .4" rgb2=".1 .15 .2"/>
    <material name="grid" texture="grid" texrepeat="4 4" reflectance=".2"/>
    <texture name="sky" type="skybox" builtin="gradient" rgb1=".4 .6 .8" rgb2="0 0 0"
             width="512" height="512"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" castshadow="true" diffuse=".8 .8 .8"/>
    <light pos="2 -2 3" dir="-1 1 -1" diffuse=".3 .3 .3"/>
    <geom name="floor" type="plane" size="3 3 .1" material="grid"/>
    {bodies}
  </worldbody>
</mujoco>
"""

BODY = """
    <body pos="{x} {y} {z}">
      <freejoint/>
      <geom type="{kind}" size="{size}" rgba="{r} {g} {b} 1"/>
    </body>"""


def model(width, height):
    kinds = [("box", ".12 .12 .12"), ("sphere", ".13"), ("capsule", ".08 .12"),
             ("cylinder", ".1 .12"), ("ellipsoid", ".14 .1 .08")]
    bodies = []
    for i in range(20):
        kind, size = kinds[i % len(kinds)]
        bodies.append(BODY.format(
            x=(i % 5) * 0.35 - 0.7, y=(i // 5) * 0.35 - 0.5, z=0.4 + 0.15 * (i % 3),
            kind=kind, size=size, r=0.3 + 0.035 * i, g=0.8 - 0.03 * i, b=0.5))
    xml = SCENE.format(w=width, h=height, bodies="".join(bodies))
    return mujoco.MjModel.from_xml_string(xml)


def gl_string(name):
    """glGetString through the GetProcAddress MuJoCo's loader takes (OSMesa's)."""
    lib = ctypes.CDLL("libOSMesa.so.8", mode=ctypes.RTLD_GLOBAL)
    lib.OSMesaGetProcAddress.restype = ctypes.c_void_p
    lib.OSMesaGetProcAddress.argtypes = [ctypes.c_char_p]
    proc = ctypes.CFUNCTYPE(ctypes.c_char_p, ctypes.c_uint)(
        lib.OSMesaGetProcAddress(b"glGetString"))
    return (proc(name) or b"?").decode()


def write_pam(path, image):
    height, width, _ = image.shape
    with open(path, "wb") as f:
        f.write(b"P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n"
                % (width, height))
        rgba = bytearray(width * height * 4)
        rgba[0::4] = image[:, :, 0].tobytes()
        rgba[1::4] = image[:, :, 1].tobytes()
        rgba[2::4] = image[:, :, 2].tobytes()
        rgba[3::4] = b"\xff" * (width * height)
        f.write(rgba)


def main():
    if len(sys.argv) != 5:
        sys.exit("usage: mujoco_loop.py WIDTH HEIGHT FRAMES OUTPUT.pam")
    width, height, frames = (int(a) for a in sys.argv[1:4])
    m = model(width, height)
    d = mujoco.MjData(m)
    camera = mujoco.MjvCamera()
    camera.lookat[:] = (0, 0, 0.2)
    camera.distance, camera.azimuth, camera.elevation = 3.0, 60.0, -30.0
    with mujoco.Renderer(m, height, width) as renderer:
        print("renderer=" + gl_string(0x1F01))
        print("version=" + gl_string(0x1F02))
        start = None
        image = None
        for frame in range(frames):
            if frame == 1:
                start = time.perf_counter()
            mujoco.mj_step(m, d)
            renderer.update_scene(d, camera)
            image = renderer.render()
        if frames >= 2:
            print("ms_per_frame=%.3f" % ((time.perf_counter() - start) * 1000 / (frames - 1)))
        write_pam(sys.argv[4], image)


if __name__ == "__main__":
    main()
