#!/usr/bin/env python3
"""Compare the GL call stream of softgl.GLU with the real libGLU, call for call, bit for bit.

libGLU is a client of libGL: it reaches GL only through the gl* symbols it imports. This
tool compiles a tiny C library that defines those symbols (glBegin, glVertex3f, glNormal3f,
glMultMatrixf, ...) and records every call, loads it with RTLD_GLOBAL *before* libGLU.so.1,
so that libGLU's gl* references bind to the recorder, and then runs gluSphere, gluCylinder,
gluDisk, gluPartialDisk (every draw style, normal mode, orientation, texturing) and
gluPerspective / gluLookAt / gluOrtho2D / gluPickMatrix through it. The same calls are made
on softgl.GLU with a Python recorder as its GL, and the two streams are compared exactly.

No GL context is needed (no gl* call reaches a real GL). Needs gcc and libGLU.so.1
(Debian: libglu1-mesa).

    python tools/check_glu_calls.py            # compare and report
    python tools/check_glu_calls.py --write    # also store libGLU's streams as test data
                                               # (tests/data/glu_libglu_calls.npz)
"""
import argparse
import ctypes
import itertools
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
DATA = ROOT / "tests" / "data" / "glu_libglu_calls.npz"

SHIM_C = r"""
#include <string.h>
typedef unsigned int GLenum;
#define MAXCALLS 4000000
static int ops[MAXCALLS];
static double args[MAXCALLS][16];
static int n = 0;
static void rec(int op, int k, const double *a) {
    if (n >= MAXCALLS) return;
    ops[n] = op;
    for (int i = 0; i < 16; i++) args[n][i] = i < k ? a[i] : 0.0;
    n++;
}
void trace_reset(void) { n = 0; }
int trace_count(void) { return n; }
int trace_get(int i, double *out) { memcpy(out, args[i], sizeof(double) * 16); return ops[i]; }
void glBegin(GLenum m) { double a[1] = {m}; rec(1, 1, a); }
void glEnd(void) { rec(2, 0, 0); }
void glVertex3f(float x, float y, float z) { double a[3] = {x, y, z}; rec(3, 3, a); }
void glNormal3f(float x, float y, float z) { double a[3] = {x, y, z}; rec(4, 3, a); }
void glTexCoord2f(float s, float t) { double a[2] = {s, t}; rec(5, 2, a); }
void glMultMatrixf(const float *m) { double a[16]; for (int i = 0; i < 16; i++) a[i] = m[i]; rec(6, 16, a); }
void glMultMatrixd(const double *m) { rec(7, 16, m); }
void glTranslated(double x, double y, double z) { double a[3] = {x, y, z}; rec(8, 3, a); }
void glTranslatef(float x, float y, float z) { double a[3] = {x, y, z}; rec(9, 3, a); }
void glScalef(float x, float y, float z) { double a[3] = {x, y, z}; rec(10, 3, a); }
void glOrtho(double l, double r, double b, double t, double n_, double f) {
    double a[6] = {l, r, b, t, n_, f}; rec(11, 6, a); }
"""
OPS = {1: "glBegin", 2: "glEnd", 3: "glVertex3f", 4: "glNormal3f", 5: "glTexCoord2f",
       6: "glMultMatrixf", 7: "glMultMatrixd", 8: "glTranslated", 9: "glTranslatef",
       10: "glScalef", 11: "glOrtho"}
NARGS = {1: 1, 2: 0, 3: 3, 4: 3, 5: 2, 6: 16, 7: 16, 8: 3, 9: 3, 10: 3, 11: 6}
CODES = {v: k for k, v in OPS.items()}


def load_libglu_with_recorder():
    tmp = Path(tempfile.mkdtemp(prefix="glutrace"))
    (tmp / "shim.c").write_text(SHIM_C)
    subprocess.run(["gcc", "-O1", "-shared", "-fPIC", "-o", str(tmp / "libshim.so"),
                    str(tmp / "shim.c")], check=True)
    shim = ctypes.CDLL(str(tmp / "libshim.so"), mode=ctypes.RTLD_GLOBAL)
    glu = ctypes.CDLL("libGLU.so.1")
    shim.trace_get.argtypes = [ctypes.c_int, ctypes.POINTER(ctypes.c_double)]
    glu.gluNewQuadric.restype = ctypes.c_void_p
    for name in ("gluQuadricDrawStyle", "gluQuadricNormals", "gluQuadricOrientation"):
        getattr(glu, name).argtypes = [ctypes.c_void_p, ctypes.c_uint]
    glu.gluQuadricTexture.argtypes = [ctypes.c_void_p, ctypes.c_ubyte]
    d, i = ctypes.c_double, ctypes.c_int
    glu.gluSphere.argtypes = [ctypes.c_void_p, d, i, i]
    glu.gluCylinder.argtypes = [ctypes.c_void_p, d, d, d, i, i]
    glu.gluDisk.argtypes = [ctypes.c_void_p, d, d, i, i]
    glu.gluPartialDisk.argtypes = [ctypes.c_void_p, d, d, i, i, d, d]
    glu.gluPerspective.argtypes = [d] * 4
    glu.gluLookAt.argtypes = [d] * 9
    glu.gluOrtho2D.argtypes = [d] * 4
    glu.gluPickMatrix.argtypes = [d, d, d, d, ctypes.POINTER(ctypes.c_int)]
    return shim, glu


def read_trace(shim):
    out = []
    buf = (ctypes.c_double * 16)()
    for k in range(shim.trace_count()):
        op = shim.trace_get(k, buf)
        out.append((OPS[op], tuple(buf[:NARGS[op]])))
    shim.trace_reset()
    return out


class Recorder:
    """A stand-in GL module for softgl.GLU that records the same calls as the C shim."""

    def __init__(self):
        self.calls = []

    def _rec(self, name, args, single):
        vals = [float(np.float32(a)) if single else float(a) for a in args]
        self.calls.append((name, tuple(vals)))

    def glBegin(self, mode): self._rec("glBegin", (mode,), False)
    def glEnd(self): self._rec("glEnd", (), False)
    def glVertex3f(self, *a): self._rec("glVertex3f", a, True)
    def glNormal3f(self, *a): self._rec("glNormal3f", a, True)
    def glTexCoord2f(self, *a): self._rec("glTexCoord2f", a, True)
    def glMultMatrixf(self, m): self._rec("glMultMatrixf", list(np.ravel(m)), True)
    def glMultMatrixd(self, m): self._rec("glMultMatrixd", list(np.ravel(m)), False)
    def glTranslated(self, *a): self._rec("glTranslated", a, False)
    def glTranslatef(self, *a): self._rec("glTranslatef", a, True)
    def glScalef(self, *a): self._rec("glScalef", a, True)
    def glOrtho(self, *a): self._rec("glOrtho", a, False)

    def take(self):
        out, self.calls = self.calls, []
        return out


def cases():
    """(label, glu call name, args, quadric state) — the configurations compared."""
    from softgl.GLU import constants as C
    styles = [C.GLU_FILL, C.GLU_LINE, C.GLU_SILHOUETTE, C.GLU_POINT]
    normals = [C.GLU_SMOOTH, C.GLU_FLAT, C.GLU_NONE]
    orient = [C.GLU_OUTSIDE, C.GLU_INSIDE]
    shapes = [("gluSphere", (1.5, 7, 5)), ("gluSphere", (0.75, 12, 9)),
              ("gluSphere", (1.0, 3, 1)), ("gluSphere", (2.0, 5, 2)),
              ("gluCylinder", (1.0, 0.5, 2.0, 7, 3)), ("gluCylinder", (0.0, 1.25, 1.5, 5, 2)),
              ("gluCylinder", (0.7, 0.7, 0.3, 9, 1)),
              ("gluDisk", (0.0, 1.0, 6, 3)), ("gluDisk", (0.4, 1.2, 7, 2)),
              ("gluDisk", (1.0, 1.0, 5, 2)), ("gluDisk", (0.0, 2.0, 4, 1)),
              ("gluPartialDisk", (0.3, 1.0, 6, 2, 30.0, 120.0)),
              ("gluPartialDisk", (0.0, 1.0, 5, 3, 10.0, -200.0)),
              ("gluPartialDisk", (0.2, 0.9, 8, 2, -45.0, 360.0)),
              ("gluPartialDisk", (0.5, 1.0, 4, 1, 0.0, -400.0))]
    for (fn, args), st, nm, o, tex in itertools.product(shapes, styles, normals, orient, (0, 1)):
        # libGLU reads uninitialised normal tables for FLAT with POINT/SILHOUETTE
        # (quadrics) and for a SMOOTH sphere's south pole when stacks > slices: not comparable.
        if nm == C.GLU_FLAT and st in (C.GLU_POINT, C.GLU_SILHOUETTE) and fn != "gluDisk" \
                and fn != "gluPartialDisk":
            continue
        if fn == "gluSphere" and nm == C.GLU_SMOOTH and st == C.GLU_FILL and not tex \
                and args[2] > args[1]:
            continue
        label = "%s%s style=%d normals=%d orient=%d tex=%d" % (fn, args, st, nm, o, tex)
        yield label, fn, args, (st, nm, o, tex)
    for fn, args in [("gluPerspective", (45.0, 1.3333, 0.1, 100.0)),
                     ("gluPerspective", (90.0, 1.0, 1.0, 10.0)),
                     ("gluPerspective", (30.0, 0.5, 2.5, 7.25)),
                     ("gluLookAt", (1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)),
                     ("gluLookAt", (-3.5, 0.25, 7.0, 0.5, -1.0, 2.0, 0.1, 0.9, 0.2)),
                     ("gluLookAt", (0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0)),
                     ("gluOrtho2D", (0.0, 640.0, 0.0, 480.0)),
                     ("gluPickMatrix", (10.0, 20.0, 5.0, 5.0, (0, 0, 100, 100))),
                     ("gluPickMatrix", (123.5, 77.25, 3.0, 7.0, (10, 20, 300, 200)))]:
        yield "%s%s" % (fn, args), fn, args, None
    # bigger tessellations (slices beyond libGLU's 239 limit are clamped) in the common state
    for fn, args in [("gluSphere", (1.0, 32, 16)), ("gluSphere", (0.5, 300, 250)),
                     ("gluCylinder", (1.0, 1.0, 3.0, 300, 4)), ("gluDisk", (0.25, 1.0, 40, 5))]:
        for st in (C.GLU_FILL, C.GLU_LINE):
            state = (st, C.GLU_SMOOTH, C.GLU_OUTSIDE, 1)
            yield "%s%s style=%d" % (fn, args, st), fn, args, state
    for fn, args in []:
        yield "%s%s" % (fn, args), fn, args, None


def run_libglu(shim, glu, fn, args, state):
    if state is not None:
        q = glu.gluNewQuadric()
        st, nm, o, tex = state
        glu.gluQuadricDrawStyle(q, st)
        glu.gluQuadricNormals(q, nm)
        glu.gluQuadricOrientation(q, o)
        glu.gluQuadricTexture(q, tex)
        getattr(glu, fn)(q, *args)
    elif fn == "gluPickMatrix":
        vp = (ctypes.c_int * 4)(*args[4])
        glu.gluPickMatrix(*args[:4], vp)
    else:
        getattr(glu, fn)(*args)
    return read_trace(shim)


def run_softgl(rec, fn, args, state):
    import softgl.GLU as G
    if state is not None:
        q = G.gluNewQuadric()
        st, nm, o, tex = state
        G.gluQuadricDrawStyle(q, st)
        G.gluQuadricNormals(q, nm)
        G.gluQuadricOrientation(q, o)
        G.gluQuadricTexture(q, tex)
        getattr(G, fn)(q, *args)
    else:
        getattr(G, fn)(*args)
    return rec.take()


def first_difference(a, b):
    for k, (x, y) in enumerate(zip(a, b)):
        if x != y:
            return k, x, y
    if len(a) != len(b):
        return min(len(a), len(b)), "length %d" % len(a), "length %d" % len(b)
    return None


def encode(calls):
    """Calls -> (op codes int8, float64 args flattened) for the npz test data."""
    ops = np.array([CODES[name] for name, _ in calls], dtype=np.int8)
    vals = np.array([v for _, a in calls for v in a], dtype=np.float64)
    return ops, vals


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--write", action="store_true", help="store libGLU's streams as test data")
    args = ap.parse_args()
    import softgl.GLU as G
    shim, glu = load_libglu_with_recorder()
    rec = Recorder()
    G.use_gl(rec)
    n_same = n_diff = n_calls = 0
    store = {}
    labels = []
    for idx, (label, fn, fargs, state) in enumerate(cases()):
        ref = run_libglu(shim, glu, fn, fargs, state)
        mine = run_softgl(rec, fn, fargs, state)
        n_calls += len(ref)
        diff = first_difference(ref, mine)
        if diff is None:
            n_same += 1
        else:
            n_diff += 1
            print("DIFFERS %s at call %d:\n  libGLU %s\n  softgl %s" % ((label,) + diff))
        if len(ref) <= 2000:      # the big tessellations are compared here, not stored
            ops, vals = encode(ref)
            store["ops_%d" % len(labels)], store["args_%d" % len(labels)] = ops, vals
            labels.append(repr((fn, fargs, None if state is None else tuple(int(x) for x in state))))
    print("%d configurations identical, %d differ (%d libGLU calls compared)"
          % (n_same, n_diff, n_calls))
    if args.write:
        DATA.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(DATA, labels=np.array(labels), **store)
        print("wrote", DATA.relative_to(ROOT))
    return 1 if n_diff else 0


if __name__ == "__main__":
    sys.exit(main())
