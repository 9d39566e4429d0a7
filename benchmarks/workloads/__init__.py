"""The benchmark workloads: small PyOpenGL programs (only `OpenGL.GL` / `OpenGL.GLU`),
so the same code runs on Mesa through PyOpenGL and on softgl through softgl.compat.

A workload object has `size` (W, H), `accum` (needs an accumulation buffer),
`setup(W, H)`, `frame()` and, after setup, `counts` (per-frame triangles, vertices,
fragments, lines, gl_calls for derived rates).  The registry below names them without
importing GL, so the parent process can list them on an interpreter without PyOpenGL.
"""
import importlib

# name: (module, class, keyword arguments, one-line description)
REGISTRY = {
    "mesh_lit": ("mesh", "LitTorus", {"tessellation": "TORUS_BIG"},
                 "torus, 1M lit smooth triangles / 500k vertices, glDrawElements, 1024x768"),
    "mesh_lit_small": ("mesh", "LitTorus", {"tessellation": "TORUS_SMALL"},
                       "the same torus with 50k triangles / 25k vertices"),
    "immediate": ("mesh", "ImmediateTorus", {},
                  "the 50k-triangle torus via glBegin/glNormal3f/glVertex3f from Python"),
    "fill_flat": ("fill", "FlatQuads", {},
                  "100 full-screen flat quads, depth LESS, each nearer, 1024x768"),
    "fill_flat_blend_fog": ("fill", "FlatQuadsBlendFog", {},
                            "fill_flat with SRC_ALPHA blending (alpha 0.75) and linear fog"),
    "fill_textured": ("fill", "TexturedQuads", {},
                      "20 full-screen trilinear-mipmapped, modulated, blended textured quads"),
    "lines": ("lines", "RandomLines", {"thin": True, "smooth": True},
              "100k random 1-px lines + 10k width-3 smooth blended lines, 1024x768"),
    "lines_thin": ("lines", "RandomLines", {"thin": True, "smooth": False},
                   "the 100k 1-px lines of `lines`"),
    "lines_smooth": ("lines", "RandomLines", {"thin": False, "smooth": True},
                     "the 10k width-3 GL_LINE_SMOOTH blended lines of `lines`"),
    "clear": ("fill", "ClearBuffers", {}, "glClear(COLOR | DEPTH) at 1920x1080"),
    "accum": ("mesh", "AccumulatedTorus", {},
              "8-pass jittered antialiasing of the 50k torus in the accumulation buffer, 512x512"),
}
ALL = list(REGISTRY)
NEEDS_ACCUM = {"accum"}


def create(name):
    """Import the workload's module (this imports OpenGL.GL) and build the workload."""
    module_name, class_name, kwargs, _ = REGISTRY[name]
    module = importlib.import_module(__name__ + "." + module_name)
    if "tessellation" in kwargs:
        from . import scene
        kwargs = dict(kwargs, tessellation=getattr(scene, kwargs["tessellation"]))
    return getattr(module, class_name)(**kwargs)


def describe(name):
    return REGISTRY[name][3]
