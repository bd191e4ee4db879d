"""The MuJoCo scenes tests/mujoco.rs renders on softgl and on Mesa's OSMesa.

Each scene is an MJCF string written for this test (not taken from MuJoCo's suite), a
free camera, and the passes to render: "color", "depth" and "segmentation" through
mujoco.Renderer, or "overlay" through the low-level API (MjrContext, mjr_render,
mjr_overlay, mjr_text, mjr_rectangle, mjr_readPixels) on a mujoco.GLContext, which
writes a colour image and the raw depth buffer.

All but "msaa" set `<quality offsamples="0"/>`: softgl has no multisampling yet, and
MuJoCo renders into a multisample renderbuffer (resolved with glBlitFramebuffer)
when offsamples > 0 (its default is 4). "msaa" keeps the default.
"""

WIDTH, HEIGHT = 320, 240

# shadowsize: MuJoCo's default shadow map is 4096x4096, slow on softpipe for no
# benefit at 320x240.
_VISUAL = """
  <visual>
    <global offwidth="{w}" offheight="{h}"/>
    <quality offsamples="{samples}" shadowsize="1024"/>
  </visual>"""

# A few shapes on the floor, shared by the scenes.
_OBJECTS = """
    <geom name="box" type="box" pos="0 0 .2" size=".2 .2 .2" rgba=".8 .3 .3 1"/>
    <geom name="ball" type="sphere" pos=".55 .35 .25" size=".25" rgba=".3 .8 .3 1"/>
    <geom name="capsule" type="capsule" fromto="-.6 -.4 .12 -.15 -.75 .12" size=".12"
          rgba=".3 .4 .9 1"/>
    <body name="arm" pos="-.4 .5 .5" euler="20 30 0">
      <geom name="cylinder" type="cylinder" size=".1 .3" rgba=".9 .8 .2 1"/>
      <geom name="ellipsoid" type="ellipsoid" pos="0 0 .45" size=".15 .1 .2"
            rgba=".7 .3 .8 1"/>
    </body>"""


def _model(name, body, assets="", samples=0):
    visual = _VISUAL.format(w=WIDTH, h=HEIGHT, samples=samples)
    return f"""<mujoco model="{name}">{visual}
  <asset>{assets}
  </asset>
  <worldbody>{body}
  </worldbody>
</mujoco>"""


_CHECKER = """
    <texture name="grid" type="2d" builtin="checker" rgb1=".1 .2 .3" rgb2=".8 .8 .8"
             width="256" height="256" mark="edge" markrgb=".9 .1 .1"/>
    <material name="grid" texture="grid" texrepeat="4 4" texuniform="true"/>"""

# Default camera: looking down at the floor from the side.
_CAMERA = {"lookat": (0.0, 0.0, 0.2), "distance": 3.0, "azimuth": 60.0, "elevation": -25.0}

RENDERER_PASSES = ("color", "depth", "segmentation")

SCENES = {
    # A builtin checker texture (mipmapped by MuJoCo) on the ground plane; no shadows.
    "checker": {
        "xml": _model("checker", """
    <light pos="0 0 3" dir="0 0 -1" castshadow="false"/>
    <geom name="floor" type="plane" size="2 2 .1" material="grid"/>""" + _OBJECTS,
                      _CHECKER),
        "camera": _CAMERA,
        "passes": RENDERER_PASSES,
    },
    # A spot light with castshadow: MuJoCo renders a depth texture from the light and
    # compares against it (ARB_shadow) on the second pass.
    "shadow": {
        "xml": _model("shadow", """
    <light pos="1 -1 3" dir="-.3 .3 -1" castshadow="true" cutoff="60" exponent="2"
           diffuse=".8 .8 .8"/>
    <geom name="floor" type="plane" size="2 2 .1" rgba=".7 .7 .7 1"/>""" + _OBJECTS),
        "camera": _CAMERA,
        "passes": RENDERER_PASSES,
    },
    # A reflective floor: MuJoCo draws the mirrored scene through the stencil buffer
    # with a clip plane, then the floor blended over it.
    "reflect": {
        "xml": _model("reflect", """
    <light pos="0 0 3" dir="0 0 -1" castshadow="false"/>
    <geom name="floor" type="plane" size="2 2 .1" material="mirror"/>""" + _OBJECTS,
                      _CHECKER + """
    <material name="mirror" texture="grid" texrepeat="2 2" reflectance=".5"/>"""),
        "camera": _CAMERA,
        "passes": RENDERER_PASSES,
    },
    # Transparent geoms (rgba alpha < 1), sorted and blended by MuJoCo.
    "transparent": {
        "xml": _model("transparent", """
    <light pos="0 0 3" dir="0 0 -1" castshadow="false"/>
    <geom name="floor" type="plane" size="2 2 .1" material="grid"/>
    <geom name="glass" type="box" pos="0 0 .4" size=".4 .4 .4" rgba=".2 .6 .9 .35"/>
    <geom name="core" type="sphere" pos="0 0 .4" size=".2" rgba=".9 .2 .2 1"/>
    <geom name="veil" type="ellipsoid" pos=".6 .4 .3" size=".3 .2 .3" rgba=".9 .9 .2 .5"/>
    <geom name="smoke" type="cylinder" pos="-.5 .5 .3" size=".2 .3" rgba=".5 .5 .5 .2"/>""",
                      _CHECKER),
        "camera": _CAMERA,
        "passes": RENDERER_PASSES,
    },
    # A builtin gradient skybox (a cube map), the camera looking at the horizon.
    "skybox": {
        "xml": _model("skybox", """
    <light pos="0 0 3" dir="0 0 -1" castshadow="false"/>
    <geom name="floor" type="plane" size="2 2 .1" material="grid"/>""" + _OBJECTS,
                      _CHECKER + """
    <texture type="skybox" builtin="gradient" rgb1=".4 .6 .8" rgb2="0 0 0"
             width="256" height="1536"/>"""),
        "camera": {"lookat": (0.0, 0.0, 0.5), "distance": 3.5, "azimuth": 120.0,
                   "elevation": -8.0},
        "passes": RENDERER_PASSES,
    },
    # The text overlay through the low-level API, over a scene with shadows.
    "overlay": {
        "xml": _model("overlay", """
    <light pos="1 -1 3" dir="-.3 .3 -1" castshadow="true"/>
    <geom name="floor" type="plane" size="2 2 .1" material="grid"/>""" + _OBJECTS,
                      _CHECKER),
        "camera": _CAMERA,
        "passes": ("overlay",),
    },
    # MuJoCo's default offsamples (4): multisample renderbuffers resolved with
    # glBlitFramebuffer. Kept for when softgl has multisampling.
    "msaa": {
        "xml": _model("msaa", """
    <light pos="1 -1 3" dir="-.3 .3 -1" castshadow="true"/>
    <geom name="floor" type="plane" size="2 2 .1" material="grid"/>""" + _OBJECTS,
                      _CHECKER, samples=4),
        "camera": _CAMERA,
        "passes": ("color", "depth"),
        "offsamples": 4,
    },
}


def _gymnasium_available():
    try:
        import gymnasium  # noqa: F401
    except ImportError:
        return False
    return True


# A gymnasium environment's own render() (its MujocoRenderer: MuJoCo's default
# offsamples, 4, and shadows), as reinforcement-learning code calls it: HalfCheetah-v5
# reset with seed 3 and stepped 5 times with zero actions, once per render mode.
# Listed only where `pip install gymnasium[mujoco]` was possible.
if _gymnasium_available():
    SCENES["gym_half_cheetah"] = {
        "gym": "HalfCheetah-v5",
        "passes": ("color", "depth"),
        "offsamples": 4,
    }


if __name__ == "__main__":
    # One line per scene for tests/mujoco.rs: its name, offsamples, then its passes.
    for name, scene in SCENES.items():
        print(name, scene.get("offsamples", 0), *scene["passes"])
