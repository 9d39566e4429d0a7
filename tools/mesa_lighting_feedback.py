#!/usr/bin/env python3
"""Run the lighting cases of tests/lighting_cases.py on Mesa and store the lit colours.

    .mesa-venv/bin/python tools/mesa_lighting_feedback.py        # writes the reference
    .mesa-venv/bin/python tools/mesa_lighting_feedback.py --check  # compare softgl instead

Mesa (llvmpipe, through an EGL surfaceless pbuffer) draws every case in feedback mode
(GL_3D_COLOR), which returns each vertex's lit, clamped primary colour as a float; the
colours go to tests/references/lighting_feedback.json together with the cases' SHA-256,
so that tests/test_lighting_mesa.py can tell when the cases changed without the reference
being regenerated.  Maintainers only: users and tests need neither Mesa nor PyOpenGL.
"""
import argparse
import hashlib
import json
import os
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
REFERENCE = ROOT / "tests" / "references" / "lighting_feedback.json"


def cases_digest(cases):
    return hashlib.sha256(json.dumps(cases, sort_keys=True).encode()).hexdigest()


def mesa_gl():
    """OpenGL.GL with a current llvmpipe context (EGL, surfaceless)."""
    import ctypes
    os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
    os.environ.setdefault("EGL_PLATFORM", "surfaceless")
    os.environ.setdefault("GALLIUM_DRIVER", "llvmpipe")
    from OpenGL import EGL
    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        raise SystemExit("eglInitialize failed")
    attrs = [EGL.EGL_SURFACE_TYPE, EGL.EGL_PBUFFER_BIT, EGL.EGL_RED_SIZE, 8,
             EGL.EGL_GREEN_SIZE, 8, EGL.EGL_BLUE_SIZE, 8, EGL.EGL_ALPHA_SIZE, 8,
             EGL.EGL_DEPTH_SIZE, 24, EGL.EGL_RENDERABLE_TYPE, EGL.EGL_OPENGL_BIT, EGL.EGL_NONE]
    attrs = (EGL.EGLint * len(attrs))(*attrs)
    cfg, n = EGL.EGLConfig(), EGL.EGLint()
    if not EGL.eglChooseConfig(dpy, attrs, ctypes.pointer(cfg), 1, ctypes.pointer(n)) or n.value < 1:
        raise SystemExit("eglChooseConfig found no config")
    surf = EGL.eglCreatePbufferSurface(dpy, cfg, (EGL.EGLint * 5)(EGL.EGL_WIDTH, 64, EGL.EGL_HEIGHT,
                                                                   64, EGL.EGL_NONE))
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    ctx = EGL.eglCreateContext(dpy, cfg, EGL.EGL_NO_CONTEXT, None)
    if not EGL.eglMakeCurrent(dpy, surf, surf, ctx):
        raise SystemExit("eglMakeCurrent failed")
    from OpenGL import GL
    print("renderer:", GL.glGetString(GL.GL_RENDERER).decode(), GL.glGetString(GL.GL_VERSION).decode())
    return GL


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--check", action="store_true",
                    help="run the cases on softgl and compare with the stored reference")
    args = ap.parse_args()
    import lighting_cases
    cases = lighting_cases.make_cases()
    if args.check:
        import numpy as np
        sys.path.insert(0, str(ROOT))
        import softgl
        import softgl.GL as GL
        ref = json.loads(REFERENCE.read_text())
        worst = 0.0
        for case in cases:
            softgl.offscreen(64, 64)
            got = lighting_cases.run_case(GL, case)
            want = np.array(ref["colors"][case["name"]])
            d = float(np.abs(got - want).max()) if got.shape == want.shape else float("inf")
            worst = max(worst, d)
            if d > 1e-5:
                print("%-28s max difference %.3g" % (case["name"], d))
        print("worst difference %.3g over %d cases" % (worst, len(cases)))
        return
    import numpy as np
    GL = mesa_gl()
    colors = {}
    for case in cases:
        got = lighting_cases.run_case(GL, case)
        if got.shape[0] != lighting_cases.expected_count(case):
            raise SystemExit("%s: Mesa fed back %d vertices, expected %d"
                             % (case["name"], got.shape[0], lighting_cases.expected_count(case)))
        colors[case["name"]] = np.round(got, 7).tolist()
    out = {"renderer": GL.glGetString(GL.GL_RENDERER).decode(),
           "version": GL.glGetString(GL.GL_VERSION).decode(),
           "cases_sha256": cases_digest(cases), "colors": colors}
    REFERENCE.write_text(json.dumps(out, indent=0, sort_keys=True) + "\n")
    print("wrote %s (%d cases)" % (REFERENCE, len(colors)))


if __name__ == "__main__":
    main()
