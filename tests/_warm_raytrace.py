"""Compile the ray tracer's kernels into softgl's kernel cache (run by conftest.py in a
second process at the start of a test session; see there)."""
import numpy as np

import softgl.raytrace as rt
from softgl.raytrace.accel import hits_for_rays
from softgl.raytrace.geometry import hits_batch

SCENE = """
camera { location <0, 1, -4> look_at <0, 0, 0> }
light_source { <2, 4, -3> color rgb 1 }
sphere { <0, 0, 0>, 1 pigment { color rgb <1, 0.5, 0.2> } finish { phong 0.5 reflection 0.2 } }
plane { y, -1 pigment { checker color rgb 1 color rgb 0 } }
"""

if __name__ == "__main__":
    scene = rt.loads(SCENE)
    scene.render(8, 6)
    O = np.zeros((1, 3))
    D = np.array([[0.0, 0.0, 1.0]])
    hits_for_rays(scene.flat.kernel_tuple("bvh"), O, D, 1e-4, 1e300)
    S = scene.flat.kernel_tuple("bvh")
    hits_batch(S[0], S[1], 0, O, D)
