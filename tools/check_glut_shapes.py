"""Compare softgl.GLUT's shapes (and fonts) with freeglut's own, both drawn by Mesa.

Maintainer tool, not needed by users or tests.  It draws every GLUT shape twice in one
freeglut window on Mesa: once with freeglut's glutSolid*/glutWire* and once with
softgl.GLUT.shapes pointed at PyOpenGL's OpenGL.GL (so the geometry, not the rasterizer,
is what is compared), and reports per case

  * the number of differing pixels (lit, depth-tested, 3/4 view; the goal is 0), and
  * whether GL feedback (GL_3D_COLOR: every primitive's window coordinates and lit colour)
    is identical, which also compares the normals through lighting.

With --fonts it does the same for glutBitmapString and glutStrokeString (all characters
of every font).  With --write-reference it stores freeglut's geometry, captured through
feedback in object coordinates, in tests/data/glut_freeglut_reference.npz for the unit
tests (tests/test_glut_shapes.py, tests/test_glut_fonts.py).  With --write-images it
renders the scenes of tests/glut_render_scenes.py with freeglut on llvmpipe and softpipe
and stores llvmpipe's frames with the llvmpipe-vs-softpipe calibration in
tests/data/glut_render_mesa.npz (for tests/pending_test_glut_render.py).

    python tools/check_glut_shapes.py [--fonts] [--write-reference] [--write-images]
                                      [--driver softpipe]

Requirements: .mesa-venv with pyopengl numpy pillow; apt packages xvfb freeglut3-dev.
"""
import argparse
import ctypes
import os
import sys
import types
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
import mesa_common  # noqa: E402

SIZE = 96
REFERENCE = ROOT / "tests" / "data" / "glut_freeglut_reference.npz"
IMAGES = ROOT / "tests" / "data" / "glut_render_mesa.npz"


def import_softgl_glut(name):
    """Import softgl.GLUT.<name> without running the softgl / softgl.GLUT package code
    (which needs numba and the engine, absent from the Mesa venv)."""
    for pkg, path in (("softgl", ROOT / "softgl"), ("softgl.GLUT", ROOT / "softgl" / "GLUT")):
        if pkg not in sys.modules:
            mod = types.ModuleType(pkg)
            mod.__path__ = [str(path)]
            sys.modules[pkg] = mod
    __import__("softgl.GLUT." + name)
    return sys.modules["softgl.GLUT." + name]


def shape_cases(G, lib):
    """(label, freeglut call, softgl call name, args) for every shape."""
    def fg(name):
        if hasattr(G, name):
            return getattr(G, name)
        func = getattr(lib, name)
        func.argtypes = [ctypes.c_double]
        return func
    cases = []
    for kind in ("Solid", "Wire"):
        cases += [
            ("%sCube 1" % kind, "glut%sCube" % kind, (1.0,)),
            ("%sCube 1.3" % kind, "glut%sCube" % kind, (1.3,)),
            ("%sSphere 1 16 12" % kind, "glut%sSphere" % kind, (1.0, 16, 12)),
            ("%sSphere 0.8 7 3" % kind, "glut%sSphere" % kind, (0.8, 7, 3)),
            ("%sCone 0.8 1.6 12 5" % kind, "glut%sCone" % kind, (0.8, 1.6, 12, 5)),
            ("%sCylinder 0.7 1.4 10 4" % kind, "glut%sCylinder" % kind, (0.7, 1.4, 10, 4)),
            ("%sTorus 0.3 0.9 10 16" % kind, "glut%sTorus" % kind, (0.3, 0.9, 10, 16)),
            ("%sTetrahedron" % kind, "glut%sTetrahedron" % kind, ()),
            ("%sOctahedron" % kind, "glut%sOctahedron" % kind, ()),
            ("%sDodecahedron" % kind, "glut%sDodecahedron" % kind, ()),
            ("%sIcosahedron" % kind, "glut%sIcosahedron" % kind, ()),
            ("%sRhombicDodecahedron" % kind, "glut%sRhombicDodecahedron" % kind, ()),
            ("%sSierpinskiSponge 3" % kind, "glut%sSierpinskiSponge" % kind,
             (3, (0.1, -0.2, 0.05), 1.2)),
            ("%sTeapot 0.7" % kind, "glut%sTeapot" % kind, (0.7,)),
            ("%sTeapot 0.9" % kind, "glut%sTeapot" % kind, (0.9,)),
            ("%sTeacup 1.1" % kind, "glut%sTeacup" % kind, (1.1,)),
            ("%sTeaspoon 1.2" % kind, "glut%sTeaspoon" % kind, (1.2,)),
        ]
    return [(label, fg(name), name, args) for label, name, args in cases]


def setup_scene(GL, size):
    GL.glViewport(0, 0, size, size)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()                  # the light position is taken through the modelview
    GL.glClearColor(0.1, 0.1, 0.2, 1)
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glEnable(GL.GL_LIGHTING)
    GL.glEnable(GL.GL_LIGHT0)
    GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (1.0, 2.0, 3.0, 0.0))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_DIFFUSE, (0.8, 0.6, 0.3, 1))
    GL.glMaterialfv(GL.GL_FRONT_AND_BACK, GL.GL_SPECULAR, (0.5, 0.5, 0.5, 1))
    GL.glMaterialf(GL.GL_FRONT_AND_BACK, GL.GL_SHININESS, 20)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glFrustum(-0.6, 0.6, -0.6, 0.6, 1.5, 10)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glTranslatef(0, 0, -4)
    GL.glRotatef(30, 1, 0, 0)
    GL.glRotatef(-40, 0, 1, 0)


def read_rgba(GL, np, size):
    GL.glFinish()
    data = GL.glReadPixels(0, 0, size, size, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(size, size, 4).copy()


def feedback(GL, np, draw, kind=None, n=2_000_000):
    kind = GL.GL_3D_COLOR if kind is None else kind
    buf = GL.glFeedbackBuffer(n, kind)
    GL.glRenderMode(GL.GL_FEEDBACK)
    draw()
    GL.glRenderMode(GL.GL_RENDER)
    arr = np.array(buf, np.float32)
    nz = np.flatnonzero(arr)
    return arr[:nz[-1] + 1] if len(nz) else arr[:0]


def set_option(G, what, value):
    """glutSetOption in freeglut and in softgl.GLUT (its window module's option table)."""
    G.glutSetOption(what, value)
    window = sys.modules.setdefault("softgl.GLUT.window", types.ModuleType("softgl.GLUT.window"))
    if not hasattr(window, "_options"):
        window._options = {}
    window._options[what] = value


def check_shapes(G, GL, np, lib, shapes, size):
    bad = 0
    cases = shape_cases(G, lib)
    normals = [(label + " +normals", fg, name, args) for label, fg, name, args in cases
               if label.startswith(("SolidSphere 1", "SolidTeapot 0.7", "SolidCube 1.3",
                                    "SolidCone", "WireTorus"))]
    for label, fg_call, name, args in cases + normals:
        set_option(G, 517, int(label.endswith("+normals")))   # GLUT_GEOMETRY_VISUALIZE_NORMALS
        mine = getattr(shapes, name)
        images, fbs = [], []
        for call in (fg_call, mine):
            setup_scene(GL, size)
            GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
            call(*args)
            images.append(read_rgba(GL, np, size))
            fbs.append(feedback(GL, np, lambda: call(*args)))
        diff = int(np.any(images[0] != images[1], axis=-1).sum())
        same_fb = (fbs[0].shape == fbs[1].shape
                   and bool(np.array_equal(fbs[0], fbs[1], equal_nan=True)))
        covered = int(np.any(images[0] != images[0][0, 0], axis=-1).sum())
        ok = diff == 0 and same_fb
        bad += not ok
        print("%-32s %6d px covered  %5d px differ  feedback %s%s"
              % (label, covered, diff, "identical" if same_fb else "DIFFERS",
                 "" if ok else "   <---"))
    return bad


def object_feedback(GL, np, draw, extent=4):
    """Feedback of `draw` in object coordinates: ortho(-e..e) with viewport (-e,-e,2e,2e)
    maps x, y one to one; z is recovered from the depth range [-e, e]."""
    GL.glViewport(-extent, -extent, 2 * extent, 2 * extent)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(-extent, extent, -extent, extent, -extent, extent)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    return feedback(GL, np, draw, GL.GL_3D)


BITMAP_FONTS = [("GLUT_BITMAP_8_BY_13", "fixed8x13"), ("GLUT_BITMAP_9_BY_15", "fixed9x15"),
                ("GLUT_BITMAP_HELVETICA_10", "helvetica10"),
                ("GLUT_BITMAP_HELVETICA_12", "helvetica12"),
                ("GLUT_BITMAP_HELVETICA_18", "helvetica18"),
                ("GLUT_BITMAP_TIMES_ROMAN_10", "times10"),
                ("GLUT_BITMAP_TIMES_ROMAN_24", "times24")]
STROKE_FONTS = [("GLUT_STROKE_ROMAN", "roman"), ("GLUT_STROKE_MONO_ROMAN", "mono_roman")]
CELL = 32          # bitmap glyph grid: 16 x 16 cells, the origin at (8, 8) in each


def pixel_setup(GL, width, height):
    GL.glViewport(0, 0, width, height)
    GL.glDisable(GL.GL_LIGHTING)
    GL.glDisable(GL.GL_DEPTH_TEST)
    GL.glMatrixMode(GL.GL_PROJECTION)
    GL.glLoadIdentity()
    GL.glOrtho(0, width, 0, height, -1, 1)
    GL.glMatrixMode(GL.GL_MODELVIEW)
    GL.glLoadIdentity()
    GL.glClearColor(0, 0, 0, 0)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT)
    GL.glColor3f(1, 1, 1)


def bitmap_grid(GL, np, draw_char):
    """Every character 1..255 drawn alone in its cell; (256, CELL, CELL) bool, rows up."""
    size = 16 * CELL
    pixel_setup(GL, size, size)
    for c in range(1, 256):
        GL.glRasterPos2i((c % 16) * CELL + 8, (c // 16) * CELL + 8)
        draw_char(c)
    img = read_rgba(GL, np, size)[..., 0] > 0
    return img.reshape(16, CELL, 16, CELL).transpose(0, 2, 1, 3).reshape(256, CELL, CELL)


def bitmap_text(GL, np, draw_string, height):
    """All of 1..255 but the newline as 16 lines of glutBitmapString text."""
    pixel_setup(GL, 512, 512)
    GL.glRasterPos2i(4, 512 - height - 2)
    chars = bytes(c for c in range(1, 256) if c != 10)
    draw_string(b"\n".join(chars[i:i + 16] for i in range(0, len(chars), 16)))
    return read_rgba(GL, np, 512)


def stroke_grid(GL, np, draw_char):
    """Every character 0..127 at scale 0.2 in a 16 x 8 grid of 40 x 48 pixel cells."""
    pixel_setup(GL, 640, 384)
    for c in range(128):
        GL.glLoadIdentity()
        GL.glTranslatef((c % 16) * 40 + 5.25, (c // 16) * 48 + 10.5, 0)
        GL.glScalef(0.2, 0.2, 1)
        draw_char(c)
    return _read(GL, np, 640, 384)


def _read(GL, np, w, h):
    GL.glFinish()
    data = GL.glReadPixels(0, 0, w, h, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(h, w, 4).copy()


def stroke_text(GL, np, draw_string):
    pixel_setup(GL, 640, 384)
    GL.glTranslatef(4.5, 330.25, 0)
    GL.glScalef(0.17, 0.17, 1)
    chars = bytes(range(32, 128))
    draw_string(b"\n".join(chars[i:i + 24] for i in range(0, len(chars), 24)))
    return _read(GL, np, 640, 384)


def check_fonts(G, GL, np, lib, fonts):
    bad = 0
    lib.glutStrokeWidthf.restype = ctypes.c_float
    lib.glutStrokeWidthf.argtypes = [ctypes.c_void_p, ctypes.c_int]
    for name, key in BITMAP_FONTS:
        fg_font, my_font = getattr(G, name), getattr(fonts, name)
        a = bitmap_grid(GL, np, lambda c: G.glutBitmapCharacter(fg_font, c))
        b = bitmap_grid(GL, np, lambda c: fonts.glutBitmapCharacter(my_font, c))
        differ = [c for c in range(1, 256) if not np.array_equal(a[c], b[c])]
        ta = bitmap_text(GL, np, lambda s: G.glutBitmapString(fg_font, s),
                         G.glutBitmapHeight(fg_font))
        tb = bitmap_text(GL, np, lambda s: fonts.glutBitmapString(my_font, s),
                         fonts.glutBitmapHeight(my_font))
        text_px = int(np.any(ta != tb, axis=-1).sum())
        widths = all(G.glutBitmapWidth(fg_font, c) == fonts.glutBitmapWidth(my_font, c)
                     for c in range(256))
        same_h = G.glutBitmapHeight(fg_font) == fonts.glutBitmapHeight(my_font)
        ok = widths and same_h
        bad += not ok
        print("%-28s widths %s  height %s  glyphs differing %3d/255 %s  string: %d px differ"
              % (name, "same" if widths else "DIFFER", "same" if same_h else "DIFFERS",
                 len(differ), differ, text_px))
    for name, key in STROKE_FONTS:
        fg_font, my_font = getattr(G, name), getattr(fonts, name)
        a = stroke_grid(GL, np, lambda c: G.glutStrokeCharacter(fg_font, c))
        b = stroke_grid(GL, np, lambda c: fonts.glutStrokeCharacter(my_font, c))
        px = int(np.any(a != b, axis=-1).sum())
        set_option(G, 518, 1)                                 # GLUT_STROKE_FONT_DRAW_JOIN_DOTS
        GL.glPointSize(3)
        a = stroke_grid(GL, np, lambda c: G.glutStrokeCharacter(fg_font, c))
        b = stroke_grid(GL, np, lambda c: fonts.glutStrokeCharacter(my_font, c))
        GL.glPointSize(1)
        set_option(G, 518, 0)
        px += int(np.any(a != b, axis=-1).sum())
        ta = stroke_text(GL, np, lambda s: G.glutStrokeString(fg_font, s))
        tb = stroke_text(GL, np, lambda s: fonts.glutStrokeString(my_font, s))
        text_px = int(np.any(ta != tb, axis=-1).sum())
        widths = all(lib.glutStrokeWidthf(fg_font, c) == fonts.glutStrokeWidthf(my_font, c)
                     and G.glutStrokeWidth(fg_font, c) == fonts.glutStrokeWidth(my_font, c)
                     for c in range(128))
        same_h = abs(G.glutStrokeHeight(fg_font) - fonts.glutStrokeHeight(my_font)) == 0
        ok = widths and same_h and px == 0 and text_px == 0
        bad += not ok
        print("%-28s widths %s  height %s  glyph grid: %d px differ  string: %d px differ"
              % (name, "same" if widths else "DIFFER", "same" if same_h else "DIFFERS",
                 px, text_px))
    return bad


def capture_fonts(G, GL, np, lib):
    """freeglut's fonts for the unit tests: bitmap glyph masks (packed) and widths, stroke
    vertices through feedback in object coordinates, advances."""
    out = {}
    lib.glutStrokeWidthf.restype = ctypes.c_float
    lib.glutStrokeWidthf.argtypes = [ctypes.c_void_p, ctypes.c_int]
    for name, key in BITMAP_FONTS:
        font = getattr(G, name)
        masks = bitmap_grid(GL, np, lambda c: G.glutBitmapCharacter(font, c))
        out["bitmap:%s:masks" % key] = np.packbits(masks, axis=-1)
        out["bitmap:%s:widths" % key] = np.array([G.glutBitmapWidth(font, c)
                                                  for c in range(256)], np.int32)
        out["bitmap:%s:height" % key] = np.int32(G.glutBitmapHeight(font))
    for name, key in STROKE_FONTS:
        font = getattr(G, name)
        chunks = [object_feedback(GL, np, lambda: G.glutStrokeCharacter(font, c), 256)
                  for c in range(128)]
        out["stroke:%s:feedback" % key] = np.concatenate(chunks).astype(np.float32)
        out["stroke:%s:offsets" % key] = np.cumsum([0] + [len(x) for x in chunks]).astype(np.int32)
        out["stroke:%s:advance" % key] = np.array([lib.glutStrokeWidthf(font, c)
                                                   for c in range(128)], np.float32)
        out["stroke:%s:height" % key] = np.float32(G.glutStrokeHeight(font))
    return out


def write_reference(G, GL, np, lib):
    """freeglut's primitives for a few small shapes and its fonts, for the unit tests."""
    out = {}
    for label, fg_call, name, args in shape_cases(G, lib):
        if "Teapot 0.9" in label or "Sponge" in label or "1.3" in label:
            continue
        out["shape:" + name + ":" + repr(args)] = object_feedback(GL, np, lambda: fg_call(*args))
    out["shape:glutSolidSierpinskiSponge:(1, (0.1, -0.2, 0.05), 1.2)"] = object_feedback(
        GL, np, lambda: G.glutSolidSierpinskiSponge(1, (0.1, -0.2, 0.05), 1.2))
    out.update(capture_fonts(G, GL, np, lib))
    np.savez_compressed(REFERENCE, **out)
    print("wrote", REFERENCE.relative_to(ROOT), "(%d entries)" % len(out))


def child(args):
    import numpy as np
    from OpenGL import GL, GLUT as G
    from OpenGL.platform import PLATFORM
    lib = PLATFORM.GLUT
    G.glutInit()
    G.glutInitDisplayMode(G.GLUT_RGBA | G.GLUT_DEPTH | G.GLUT_DOUBLE)   # read the back buffer
    G.glutInitWindowSize(640, 640)
    G.glutCreateWindow(b"check_glut_shapes")
    GL.glDrawBuffer(GL.GL_BACK)
    GL.glReadBuffer(GL.GL_BACK)
    print("GL_RENDERER:", GL.glGetString(GL.GL_RENDERER).decode())
    shapes = import_softgl_glut("shapes")
    shapes.use_gl(GL)
    bad = 0
    if args.render_frames:
        sys.path.insert(0, str(ROOT / "tests"))
        import glut_render_scenes as scenes
        frames = {}
        for name, scene in scenes.SCENES.items():
            scene(GL, G)
            rgba = _read(GL, np, scenes.WIDTH, scenes.HEIGHT)
            frames[name] = rgba[::-1, :, :3].copy()           # top row first
        np.savez_compressed(args.render_frames, **frames)
        return 0
    if args.write_reference:
        write_reference(G, GL, np, lib)
        return 0
    bad += check_shapes(G, GL, np, lib, shapes, args.size)
    if args.fonts:
        fonts = import_softgl_glut("fonts")
        fonts.use_gl(GL)
        bad += check_fonts(G, GL, np, lib, fonts)
    print("%d case(s) differ" % bad)
    return 1 if bad else 0


def write_images():
    """Render the scenes on llvmpipe and softpipe; keep llvmpipe's frames and the
    difference between the two drivers as each scene's calibration."""
    import json
    import subprocess
    import tempfile
    import numpy as np
    sys.path.insert(0, str(ROOT / "tests"))
    from imagecompare import image_metrics
    frames = {}
    with tempfile.TemporaryDirectory() as tmp:
        for driver in mesa_common.DRIVERS:
            out = Path(tmp) / (driver + ".npz")
            subprocess.run([sys.executable, __file__, "--driver", driver, "--render-frames",
                            str(out)], check=True)
            with np.load(out) as data:
                frames[driver] = {k: data[k] for k in data.files}
    llvm, soft = frames["llvmpipe"], frames["softpipe"]
    calibration = {name: image_metrics(soft[name], llvm[name]) for name in llvm}
    np.savez_compressed(IMAGES, calibration=np.array(json.dumps(calibration, sort_keys=True)),
                        **{"frame:" + k: v for k, v in llvm.items()})
    for name, cal in sorted(calibration.items()):
        print("%-14s softpipe vs llvmpipe: %s" % (name, cal))
    print("wrote", IMAGES.relative_to(ROOT))
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--fonts", action="store_true", help="also compare the fonts")
    ap.add_argument("--write-reference", action="store_true",
                    help="store freeglut's geometry and glyphs for the unit tests")
    ap.add_argument("--driver", default="llvmpipe", choices=mesa_common.DRIVERS)
    ap.add_argument("--size", type=int, default=SIZE, help="image size (default %d)" % SIZE)
    ap.add_argument("--write-images", action="store_true",
                    help="store Mesa frames of tests/glut_render_scenes.py for the render tests")
    ap.add_argument("--render-frames", help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args.write_images:
        sys.exit(write_images())
    if not os.environ.get("SOFTGL_CHECK_GLUT_CHILD"):
        env = mesa_common.mesa_env(args.driver)
        env["SOFTGL_CHECK_GLUT_CHILD"] = "1"
        os.environ.clear()
        os.environ.update(env)
        if mesa_common.mesa_python() != sys.executable:
            os.execv(mesa_common.mesa_python(), [mesa_common.mesa_python()] + sys.argv)
    mesa_common.ensure_display(sys.argv)
    sys.exit(child(args))


if __name__ == "__main__":
    main()
