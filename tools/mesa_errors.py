#!/usr/bin/env python3
"""Record Mesa's glGetError after every call of seeded GL 1.x call sequences.

    .mesa-venv/bin/python tools/mesa_errors.py              # writes tests/references/gl_errors.json
    options: --random N (random sequences, default 48)  --seed S  --out FILE  --list

The sequences mix valid calls with faulty ones (invalid enums and values, commands between
glBegin and glEnd, stack overflow / underflow, bad glFrustum / glOrtho planes, negative
sizes, display list, texture and buffer object misuse, selection mode, ...).  Each faulty
call carries exactly one fault, because the GL leaves open which error a call with two
faults reports.  "directed" sequences exercise every fault kind at least once; "random"
ones combine fragments at random (seeded, reproducible).

Every call is (function name, arguments) with arguments that are numbers, lists, null,
GL enum names ("GL_FRONT", resolved with getattr on the GL module) or typed arrays
{"array": "uint8", "values": [...]} -- nothing is ever evaluated.  Each sequence runs in a
fresh GLUT window (GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL, no accumulation,
alpha or aux buffers) on llvmpipe and on softpipe; both must agree.  After every call made
outside glBegin/glEnd the errors are drained with glGetError and recorded (calls inside
are not checked: glGetError itself is illegal there, their error shows at glEnd); state
queries also record their result (the first `count` values).

tests/test_gl_errors_differential.py replays the file on softgl and compares.
"""
import argparse
import json
import random
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import mesa_common  # noqa: E402

DISPLAY_MODE = ["GLUT_DOUBLE", "GLUT_RGB", "GLUT_DEPTH", "GLUT_STENCIL"]
WINDOW_SIZE = [32, 32]
DEFAULT_RANDOM_SEQUENCES = 48
DEFAULT_SEED = 20240601
ERROR_NAMES = ["GL_NO_ERROR", "GL_INVALID_ENUM", "GL_INVALID_VALUE", "GL_INVALID_OPERATION",
               "GL_STACK_OVERFLOW", "GL_STACK_UNDERFLOW", "GL_OUT_OF_MEMORY"]

# ---------------------------------------------------------------------------------------
# vocabulary
# ---------------------------------------------------------------------------------------

CAPS = ["GL_DEPTH_TEST", "GL_LIGHTING", "GL_LIGHT0", "GL_LIGHT3", "GL_CULL_FACE", "GL_BLEND",
        "GL_TEXTURE_2D", "GL_TEXTURE_1D", "GL_FOG", "GL_STENCIL_TEST", "GL_ALPHA_TEST",
        "GL_SCISSOR_TEST", "GL_NORMALIZE", "GL_COLOR_MATERIAL", "GL_LINE_STIPPLE",
        "GL_POLYGON_OFFSET_FILL", "GL_CLIP_PLANE0", "GL_CLIP_PLANE2", "GL_DITHER",
        "GL_POLYGON_STIPPLE", "GL_COLOR_LOGIC_OP", "GL_TEXTURE_GEN_S", "GL_POINT_SMOOTH",
        "GL_LINE_SMOOTH", "GL_RESCALE_NORMAL"]
# enums that are no capability, matrix mode, primitive, ... in any GL version
NOT_A_CAP = ["GL_TEXTURE_ENV", "GL_FRONT", "GL_LESS", "GL_MODELVIEW", "GL_RGBA",
             "GL_SRC_ALPHA", "GL_LINE", "GL_FLAT", "GL_COMPILE"]
MATRIX_MODES = ["GL_MODELVIEW", "GL_PROJECTION", "GL_TEXTURE"]
NOT_A_MATRIX_MODE = ["GL_TEXTURE_2D", "GL_FRONT", "GL_LESS", "GL_LIGHTING"]
PRIMITIVES = ["GL_POINTS", "GL_LINES", "GL_LINE_STRIP", "GL_LINE_LOOP", "GL_TRIANGLES",
              "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN", "GL_QUADS", "GL_QUAD_STRIP", "GL_POLYGON"]
# (values 10..14 are valid primitives since GL 3.2 / 4.0 and must not be used as "bad")
NOT_A_PRIMITIVE = ["GL_FRONT", "GL_LESS", "GL_RGBA", "GL_COMPILE"]
FUNCS = ["GL_NEVER", "GL_LESS", "GL_EQUAL", "GL_LEQUAL", "GL_GREATER", "GL_NOTEQUAL",
         "GL_GEQUAL", "GL_ALWAYS"]
NOT_A_FUNC = ["GL_FRONT", "GL_ONE", "GL_LINE", "GL_KEEP"]
BLEND_SRC = ["GL_ZERO", "GL_ONE", "GL_DST_COLOR", "GL_ONE_MINUS_DST_COLOR", "GL_SRC_ALPHA",
             "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA",
             "GL_SRC_ALPHA_SATURATE"]
BLEND_DST = ["GL_ZERO", "GL_ONE", "GL_SRC_COLOR", "GL_ONE_MINUS_SRC_COLOR", "GL_SRC_ALPHA",
             "GL_ONE_MINUS_SRC_ALPHA", "GL_DST_ALPHA", "GL_ONE_MINUS_DST_ALPHA"]
NOT_A_BLEND_FACTOR = ["GL_FRONT", "GL_LESS", "GL_LINE", "GL_RGBA"]
STENCIL_OPS = ["GL_KEEP", "GL_ZERO", "GL_REPLACE", "GL_INCR", "GL_DECR", "GL_INVERT"]
LOGIC_OPS = ["GL_CLEAR", "GL_AND", "GL_COPY", "GL_XOR", "GL_OR", "GL_NOR", "GL_EQUIV",
             "GL_INVERT", "GL_NAND", "GL_SET", "GL_NOOP"]
FACES = ["GL_FRONT", "GL_BACK", "GL_FRONT_AND_BACK"]
POLYGON_MODES = ["GL_POINT", "GL_LINE", "GL_FILL"]
HINT_TARGETS = ["GL_PERSPECTIVE_CORRECTION_HINT", "GL_POINT_SMOOTH_HINT", "GL_LINE_SMOOTH_HINT",
                "GL_POLYGON_SMOOTH_HINT", "GL_FOG_HINT"]
HINT_MODES = ["GL_FASTEST", "GL_NICEST", "GL_DONT_CARE"]
TEX_ENV_MODES = ["GL_MODULATE", "GL_DECAL", "GL_REPLACE", "GL_BLEND", "GL_ADD"]
INTERNAL_FORMATS = ["GL_RGB", "GL_RGBA", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA",
                    "GL_INTENSITY", "GL_RGB8", "GL_RGBA8", 3, 4]
PIXEL_FORMATS = ["GL_RGB", "GL_RGBA", "GL_LUMINANCE", "GL_ALPHA", "GL_LUMINANCE_ALPHA",
                 "GL_RED", "GL_GREEN", "GL_BLUE", "GL_BGR", "GL_BGRA"]
POT_SIZES = [1, 2, 4, 8, 16]
TEX_PARAMETERS = [("GL_TEXTURE_MIN_FILTER", ["GL_NEAREST", "GL_LINEAR", "GL_NEAREST_MIPMAP_NEAREST",
                                             "GL_LINEAR_MIPMAP_LINEAR", "GL_NEAREST_MIPMAP_LINEAR"]),
                  ("GL_TEXTURE_MAG_FILTER", ["GL_NEAREST", "GL_LINEAR"]),
                  ("GL_TEXTURE_WRAP_S", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"]),
                  ("GL_TEXTURE_WRAP_T", ["GL_REPEAT", "GL_CLAMP", "GL_CLAMP_TO_EDGE"])]
BAD_TEX_PARAMETER_VALUES = [("GL_TEXTURE_MIN_FILTER", "GL_REPEAT"),
                            ("GL_TEXTURE_MAG_FILTER", "GL_LINEAR_MIPMAP_LINEAR"),
                            ("GL_TEXTURE_WRAP_S", "GL_LINEAR"), ("GL_TEXTURE_WRAP_T", "GL_FRONT")]
# textures 1..4 are only ever 2D (4 is kept for glTexSubImage2D), 5..6 only 1D (binding one
# to the other target is a fault)
TEXTURES_2D = [1, 2, 3]
TEXTURE_FOR_SUBIMAGE = 4
TEXTURES_1D = [5, 6]
BUFFER_TARGETS = ["GL_ARRAY_BUFFER", "GL_ELEMENT_ARRAY_BUFFER"]
BUFFER_USAGES = ["GL_STATIC_DRAW", "GL_DYNAMIC_DRAW", "GL_STREAM_DRAW"]
LISTS = [3, 4, 7, 20]

# queries: (function, args, number of meaningful values)
STATE_QUERIES = [
    ("glGetIntegerv", ["GL_MATRIX_MODE"], 1), ("glGetIntegerv", ["GL_MODELVIEW_STACK_DEPTH"], 1),
    ("glGetIntegerv", ["GL_PROJECTION_STACK_DEPTH"], 1), ("glGetIntegerv", ["GL_TEXTURE_STACK_DEPTH"], 1),
    ("glGetIntegerv", ["GL_ATTRIB_STACK_DEPTH"], 1), ("glGetIntegerv", ["GL_DEPTH_FUNC"], 1),
    ("glGetIntegerv", ["GL_BLEND_SRC"], 1), ("glGetIntegerv", ["GL_BLEND_DST"], 1),
    ("glGetIntegerv", ["GL_SHADE_MODEL"], 1), ("glGetIntegerv", ["GL_CULL_FACE_MODE"], 1),
    ("glGetIntegerv", ["GL_FRONT_FACE"], 1), ("glGetIntegerv", ["GL_POLYGON_MODE"], 2),
    ("glGetIntegerv", ["GL_VIEWPORT"], 4), ("glGetIntegerv", ["GL_SCISSOR_BOX"], 4),
    ("glGetIntegerv", ["GL_STENCIL_FUNC"], 1), ("glGetIntegerv", ["GL_STENCIL_FAIL"], 1),
    ("glGetIntegerv", ["GL_LOGIC_OP_MODE"], 1), ("glGetIntegerv", ["GL_FOG_MODE"], 1),
    ("glGetIntegerv", ["GL_LIST_INDEX"], 1), ("glGetIntegerv", ["GL_LIST_MODE"], 1),
    ("glGetIntegerv", ["GL_TEXTURE_BINDING_2D"], 1), ("glGetIntegerv", ["GL_TEXTURE_BINDING_1D"], 1),
    ("glGetIntegerv", ["GL_ARRAY_BUFFER_BINDING"], 1),
    ("glGetIntegerv", ["GL_ELEMENT_ARRAY_BUFFER_BINDING"], 1),
    # (no GL_PACK_* queries: PyOpenGL resets the pack state inside every call that takes
    # or returns an image, an artefact of the wrapper rather than of GL)
    ("glGetIntegerv", ["GL_UNPACK_ALIGNMENT"], 1),
    ("glGetIntegerv", ["GL_RENDER_MODE"], 1), ("glGetIntegerv", ["GL_DRAW_BUFFER"], 1),
    ("glGetIntegerv", ["GL_READ_BUFFER"], 1), ("glGetIntegerv", ["GL_COLOR_MATERIAL_PARAMETER"], 1),
    ("glGetFloatv", ["GL_LINE_WIDTH"], 1), ("glGetFloatv", ["GL_POINT_SIZE"], 1),
    ("glGetFloatv", ["GL_DEPTH_RANGE"], 2), ("glGetFloatv", ["GL_FOG_DENSITY"], 1),
    ("glGetFloatv", ["GL_ALPHA_TEST_REF"], 1), ("glGetFloatv", ["GL_MODELVIEW_MATRIX"], 16),
    ("glGetFloatv", ["GL_PROJECTION_MATRIX"], 16), ("glGetFloatv", ["GL_CURRENT_COLOR"], 4),
    ("glGetBooleanv", ["GL_DEPTH_WRITEMASK"], 1), ("glGetBooleanv", ["GL_COLOR_WRITEMASK"], 4),
]


class Builder:
    """Collects the calls of one sequence and knows whether we are inside glBegin/glEnd."""

    def __init__(self, rng):
        self.rng = rng
        self.calls = []
        self.inside_begin = False

    def call(self, name, *args, checked=None, count=None):
        """Append a call; `count` makes it a query whose first `count` values are kept."""
        entry = {"call": name, "args": list(args)}
        if checked is None:
            checked = not self.inside_begin
        if checked:
            entry["check"] = True
        if count is not None:
            entry["count"] = count
        self.calls.append(entry)

    def query(self, name, args, count):
        self.call(name, *args, count=count)

    def pick(self, seq):
        return self.rng.choice(seq)

    def uniform(self, low, high, digits=3):
        return round(self.rng.uniform(low, high), digits)


def typed(dtype, values):
    return {"array": dtype, "values": list(values)}


# ---------------------------------------------------------------------------------------
# fragments: each writes a few calls; `fault` names the one fault to put in (None: valid)
# ---------------------------------------------------------------------------------------

def frag_enable(b, fault):
    cap = b.pick(CAPS)
    b.call(b.pick(["glEnable", "glDisable"]), cap)
    if fault == "bad_cap":
        b.call(b.pick(["glEnable", "glDisable"]), b.pick(NOT_A_CAP))
    elif fault == "bad_isenabled":
        b.query("glIsEnabled", [b.pick(NOT_A_CAP)], 1)
    b.query("glIsEnabled", [cap], 1)


frag_enable.faults = ["bad_cap", "bad_isenabled"]


def frag_matrix(b, fault):
    mode = b.pick(MATRIX_MODES)
    b.call("glMatrixMode", mode)
    if fault == "bad_matrix_mode":
        b.call("glMatrixMode", b.pick(NOT_A_MATRIX_MODE))
    operations = ["identity", "translate", "rotate", "scale", "ortho", "frustum", "load", "mult"]
    for _ in range(b.rng.randint(1, 4)):
        op = b.pick(operations)
        if op == "identity":
            b.call("glLoadIdentity")
        elif op == "translate":
            b.call("glTranslatef", b.uniform(-3, 3), b.uniform(-3, 3), b.uniform(-3, 3))
        elif op == "rotate":
            b.call("glRotatef", b.uniform(-180, 180, 1), *b.pick([(0, 0, 1), (1, 0, 0), (0, 1, 0), (1, 1, 0)]))
        elif op == "scale":
            b.call("glScalef", b.uniform(0.5, 2), b.uniform(0.5, 2), b.uniform(0.5, 2))
        elif op == "ortho":
            b.call("glOrtho", -1.5, 2.0, -1.0, 1.25, 0.5, 9.0)
        elif op == "frustum":
            b.call("glFrustum", -0.5, 0.75, -0.5, 0.5, 1.0, 20.0)
        elif op == "load":
            b.call("glLoadMatrixf", [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 2, -1, 0.25, 1])
        else:
            b.call("glMultMatrixf", [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0.5, 0, 0, 1, 0, 1])
    bad_planes = {"frustum_near_zero": ("glFrustum", [-1, 1, -1, 1, 0.0, 10.0]),
                  "frustum_near_negative": ("glFrustum", [-1, 1, -1, 1, -1.0, 10.0]),
                  "frustum_far_negative": ("glFrustum", [-1, 1, -1, 1, 1.0, -5.0]),
                  "frustum_near_equals_far": ("glFrustum", [-1, 1, -1, 1, 5.0, 5.0]),
                  "frustum_left_equals_right": ("glFrustum", [1, 1, -1, 1, 1.0, 10.0]),
                  "frustum_bottom_equals_top": ("glFrustum", [-1, 1, 2, 2, 1.0, 10.0]),
                  "ortho_left_equals_right": ("glOrtho", [3, 3, -1, 1, -1, 1]),
                  "ortho_bottom_equals_top": ("glOrtho", [-1, 1, 0.5, 0.5, -1, 1]),
                  "ortho_near_equals_far": ("glOrtho", [-1, 1, -1, 1, 2, 2])}
    if fault in bad_planes:
        name, args = bad_planes[fault]
        b.call(name, *args)
    b.query("glGetIntegerv", ["GL_MATRIX_MODE"], 1)
    matrix = {"GL_MODELVIEW": "GL_MODELVIEW_MATRIX", "GL_PROJECTION": "GL_PROJECTION_MATRIX",
              "GL_TEXTURE": "GL_TEXTURE_MATRIX"}[mode]
    b.query("glGetFloatv", [matrix], 16)


frag_matrix.faults = ["bad_matrix_mode", "frustum_near_zero", "frustum_near_negative",
                      "frustum_far_negative", "frustum_near_equals_far",
                      "frustum_left_equals_right", "frustum_bottom_equals_top",
                      "ortho_left_equals_right", "ortho_bottom_equals_top",
                      "ortho_near_equals_far"]


def frag_stacks(b, fault):
    mode = b.pick(MATRIX_MODES)
    b.call("glMatrixMode", mode)
    depth_query = {"GL_MODELVIEW": "GL_MODELVIEW_STACK_DEPTH",
                   "GL_PROJECTION": "GL_PROJECTION_STACK_DEPTH",
                   "GL_TEXTURE": "GL_TEXTURE_STACK_DEPTH"}[mode]
    if fault == "modelview_overflow":
        b.call("glMatrixMode", "GL_MODELVIEW")
        for _ in range(33):               # the stack holds 32: the 32nd push overflows
            b.call("glPushMatrix")
        b.query("glGetIntegerv", ["GL_MODELVIEW_STACK_DEPTH"], 1)
        for _ in range(33):
            b.call("glPopMatrix")
        b.query("glGetIntegerv", ["GL_MODELVIEW_STACK_DEPTH"], 1)
        return
    if fault == "matrix_underflow":
        b.call("glPopMatrix")
        b.query("glGetIntegerv", [depth_query], 1)
        return
    if fault == "attrib_underflow":
        b.call(b.pick(["glPopAttrib", "glPopClientAttrib"]))
        return
    if fault == "attrib_overflow":
        for _ in range(17):               # 16 levels (the minimum, and Mesa's)
            b.call("glPushAttrib", "GL_ALL_ATTRIB_BITS")
        b.query("glGetIntegerv", ["GL_ATTRIB_STACK_DEPTH"], 1)
        for _ in range(17):
            b.call("glPopAttrib")
        return
    pushes = b.rng.randint(1, 2 if mode != "GL_MODELVIEW" else 5)
    for _ in range(pushes):
        b.call("glPushMatrix")
        b.call("glTranslatef", b.uniform(-1, 1), 0.5, 0.0)
    b.query("glGetIntegerv", [depth_query], 1)
    for _ in range(pushes):
        b.call("glPopMatrix")
    mask = b.pick(["GL_ENABLE_BIT", "GL_CURRENT_BIT", "GL_LINE_BIT", "GL_POLYGON_BIT",
                   "GL_DEPTH_BUFFER_BIT", "GL_ALL_ATTRIB_BITS"])
    b.call("glPushAttrib", mask)
    b.call("glLineWidth", b.uniform(1, 6, 1))
    b.call("glEnable", "GL_CULL_FACE")
    b.call("glPopAttrib")
    b.query("glGetFloatv", ["GL_LINE_WIDTH"], 1)
    b.query("glIsEnabled", ["GL_CULL_FACE"], 1)


frag_stacks.faults = ["modelview_overflow", "matrix_underflow", "attrib_underflow",
                      "attrib_overflow"]


FORBIDDEN_INSIDE_BEGIN = [
    ("glEnable", ["GL_LIGHTING"]), ("glDisable", ["GL_DEPTH_TEST"]), ("glMatrixMode", ["GL_PROJECTION"]),
    ("glPushMatrix", []), ("glPopMatrix", []), ("glLoadIdentity", []), ("glLineWidth", [2.0]),
    ("glPointSize", [3.0]), ("glViewport", [0, 0, 8, 8]), ("glNewList", [30, "GL_COMPILE"]),
    ("glEndList", []), ("glGenLists", [1]), ("glBindTexture", ["GL_TEXTURE_2D", 1]),
    ("glTexParameteri", ["GL_TEXTURE_2D", "GL_TEXTURE_MIN_FILTER", "GL_NEAREST"]),
    ("glClear", ["GL_COLOR_BUFFER_BIT"]), ("glFlush", []), ("glFinish", []),
    ("glPixelStorei", ["GL_UNPACK_ALIGNMENT", 1]), ("glDepthFunc", ["GL_LEQUAL"]),
    ("glShadeModel", ["GL_FLAT"]), ("glRasterPos2f", [0.1, 0.1]), ("glHint", ["GL_FOG_HINT", "GL_NICEST"]),
    ("glPushAttrib", ["GL_ENABLE_BIT"]), ("glDeleteLists", [3, 1]), ("glOrtho", [-1, 1, -1, 1, -1, 1]),
    ("glBlendFunc", ["GL_ONE", "GL_ONE"]), ("glLightf", ["GL_LIGHT0", "GL_SPOT_EXPONENT", 2.0]),
    ("glBegin", ["GL_POINTS"]),
]


def emit_vertices(b, count):
    for _ in range(count):
        what = b.rng.random()
        if what < 0.25:
            b.call("glColor3f", b.uniform(0, 1), b.uniform(0, 1), b.uniform(0, 1))
        elif what < 0.35:
            b.call("glNormal3f", 0.0, 0.0, 1.0)
        elif what < 0.45:
            b.call("glTexCoord2f", b.uniform(0, 1), b.uniform(0, 1))
        elif what < 0.5:
            b.call("glMaterialf", "GL_FRONT", "GL_SHININESS", b.uniform(0, 100, 1))
        elif what < 0.55:
            b.call("glEdgeFlag", b.pick([0, 1]))
        if b.rng.random() < 0.5:
            b.call("glVertex2f", b.uniform(-1, 1), b.uniform(-1, 1))
        else:
            b.call("glVertex3f", b.uniform(-1, 1), b.uniform(-1, 1), b.uniform(-1, 1))


def frag_begin_end(b, fault):
    if fault == "end_without_begin":
        b.call("glEnd")
        return
    if fault == "bad_primitive":
        b.call("glBegin", b.pick(NOT_A_PRIMITIVE))
        b.call("glEnd")                  # not inside: also an error
        return
    b.call("glBegin", b.pick(PRIMITIVES))
    b.inside_begin = True
    emit_vertices(b, b.rng.randint(1, 6))
    if fault == "forbidden_inside_begin":
        name, args = b.pick(FORBIDDEN_INSIDE_BEGIN)
        b.call(name, *args)
        emit_vertices(b, b.rng.randint(0, 2))
    b.inside_begin = False
    b.call("glEnd")
    b.query("glGetFloatv", ["GL_CURRENT_COLOR"], 4)


frag_begin_end.faults = ["end_without_begin", "bad_primitive", "forbidden_inside_begin"]


def frag_lists(b, fault):
    name = b.pick(LISTS)
    if fault == "newlist_zero":
        b.call("glNewList", 0, "GL_COMPILE")
    elif fault == "newlist_bad_mode":
        b.call("glNewList", name, "GL_FRONT")
    elif fault == "endlist_without_newlist":
        b.call("glEndList")
    elif fault == "deletelists_negative":
        b.call("glDeleteLists", name, -1)
    elif fault == "genlists_negative":
        b.call("glGenLists", -1)
    b.call("glNewList", name, b.pick(["GL_COMPILE", "GL_COMPILE_AND_EXECUTE"]))
    b.query("glGetIntegerv", ["GL_LIST_INDEX"], 1)
    b.query("glGetIntegerv", ["GL_LIST_MODE"], 1)
    if fault == "newlist_while_compiling":
        b.call("glNewList", name + 1, "GL_COMPILE")
    b.call("glLineWidth", b.uniform(1, 4, 1))
    b.call("glColor3f", b.uniform(0, 1), b.uniform(0, 1), b.uniform(0, 1))
    if fault == "compiled_bad_enum":                 # stored now, reported when called
        b.call("glEnable", b.pick(NOT_A_CAP))
    elif fault == "compiled_bad_value":
        b.call("glLineWidth", -1.0)
    elif fault == "compiled_underflow":
        b.call("glMatrixMode", "GL_PROJECTION")
        b.call("glPopMatrix")
        b.call("glMatrixMode", "GL_MODELVIEW")
    if b.rng.random() < 0.3:
        b.call("glCallList", b.pick(LISTS))
    b.call("glEndList")
    b.query("glIsList", [name], 1)
    b.call("glCallList", name)
    if b.rng.random() < 0.4:
        b.call("glListBase", 0)
        b.call("glCallLists", typed("uint32", [name, b.pick(LISTS), 999]))
    if b.rng.random() < 0.3:
        b.call("glDeleteLists", name, b.rng.randint(0, 2))
        b.query("glIsList", [name], 1)
    b.call("glGenLists", 0)
    b.query("glGetFloatv", ["GL_LINE_WIDTH"], 1)


frag_lists.faults = ["newlist_zero", "newlist_bad_mode", "endlist_without_newlist",
                     "deletelists_negative", "genlists_negative", "newlist_while_compiling",
                     "compiled_bad_enum", "compiled_bad_value", "compiled_underflow"]


TWO_D_ONLY_FAULTS = {"subimage_out_of_bounds", "subimage_negative_size",
                     "subimage_undefined_level", "copyteximage_negative"}


def frag_textures(b, fault):
    one_d = b.rng.random() < 0.25 and fault not in TWO_D_ONLY_FAULTS
    target = "GL_TEXTURE_1D" if one_d else "GL_TEXTURE_2D"
    name = b.pick(TEXTURES_1D if one_d else TEXTURES_2D)
    if fault == "bind_bad_target":
        b.call("glBindTexture", "GL_FRONT", name)
    b.call("glBindTexture", target, name)
    if fault == "bind_wrong_target":
        b.call("glBindTexture", "GL_TEXTURE_2D" if one_d else "GL_TEXTURE_1D", name)
    size = b.pick(POT_SIZES)
    height = b.pick(POT_SIZES)
    level = b.rng.randint(0, 2)
    internal = b.pick(INTERNAL_FORMATS)
    fmt = b.pick(["GL_RGB", "GL_RGBA", "GL_LUMINANCE"])
    args = {"level": level, "internal": internal, "width": size, "height": height, "border": 0,
            "format": fmt, "type": "GL_UNSIGNED_BYTE"}
    bad_image = {"image_negative_width": ("width", -size), "image_negative_height": ("height", -2),
                 "image_border_2": ("border", 2), "image_negative_level": ("level", -1),
                 "image_bad_format": ("format", "GL_FRONT"),
                 "image_bad_internal_format": ("internal", b.pick([0, 5, "GL_FRONT"])),
                 "image_packed_type_mismatch": ("type", "GL_UNSIGNED_SHORT_5_6_5"),
                 "image_bad_target": None}
    if fault in bad_image and bad_image[fault] is not None:
        key, value = bad_image[fault]
        args[key] = value
        if fault == "image_packed_type_mismatch":
            args["format"] = "GL_RGBA"
    image_target = target
    if fault == "image_bad_target":
        image_target = "GL_TEXTURE_1D" if not one_d else "GL_PROXY_TEXTURE_2D"
    if one_d and fault != "image_bad_target":
        b.call("glTexImage1D", image_target, args["level"], args["internal"], args["width"],
               args["border"], args["format"], args["type"], None)
    elif not one_d:
        b.call("glTexImage2D", image_target, args["level"], args["internal"], args["width"],
               args["height"], args["border"], args["format"], args["type"], None)
    else:
        b.call("glTexImage1D", "GL_TEXTURE_2D", 0, "GL_RGB", 4, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None)
    pname, values = b.pick(TEX_PARAMETERS)
    if fault == "texparameter_bad_value":
        pname, value = b.pick(BAD_TEX_PARAMETER_VALUES)
        b.call("glTexParameteri", target, pname, value)
    elif fault == "texparameter_bad_pname":
        b.call("glTexParameteri", target, "GL_FRONT", "GL_LINEAR")
    else:
        b.call("glTexParameteri", target, pname, b.pick(values))
    b.query("glGetTexParameteriv", [target, pname], 1)
    if fault == "texenv_bad_mode":
        b.call("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", "GL_FRONT")
    elif fault == "texenv_bad_target":
        b.call("glTexEnvi", "GL_TEXTURE_2D", "GL_TEXTURE_ENV_MODE", "GL_MODULATE")
    else:
        b.call("glTexEnvi", "GL_TEXTURE_ENV", "GL_TEXTURE_ENV_MODE", b.pick(TEX_ENV_MODES))
    if not one_d:
        # a defined 8x8 level 0 to update (on a texture of its own, 4)
        b.call("glBindTexture", "GL_TEXTURE_2D", TEXTURE_FOR_SUBIMAGE)
        b.call("glTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 8, 8, 0, "GL_RGB", "GL_UNSIGNED_BYTE", None)
        sub = [0, 2, 2, 4, 4]
        if fault == "subimage_out_of_bounds":
            sub = [0, 6, 2, 4, 4]
        elif fault == "subimage_negative_size":
            sub = [0, 1, 1, -2, 2]
        elif fault == "subimage_undefined_level":
            sub = [3, 0, 0, 1, 1]
        b.call("glTexSubImage2D", "GL_TEXTURE_2D", sub[0], sub[1], sub[2], sub[3], sub[4],
               "GL_RGB", "GL_UNSIGNED_BYTE", None)
        if fault == "copyteximage_negative":
            b.call("glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, -4, 4, 0)
        elif b.rng.random() < 0.4:
            b.call("glCopyTexImage2D", "GL_TEXTURE_2D", 0, "GL_RGB", 0, 0, 8, 8, 0)
    b.query("glGetIntegerv", ["GL_TEXTURE_BINDING_1D" if one_d else "GL_TEXTURE_BINDING_2D"], 1)
    b.query("glIsTexture", [name], 1)
    if b.rng.random() < 0.3:
        b.call("glDeleteTextures", [name])
        b.query("glIsTexture", [name], 1)
        b.query("glGetIntegerv", ["GL_TEXTURE_BINDING_1D" if one_d else "GL_TEXTURE_BINDING_2D"], 1)


frag_textures.faults = ["bind_bad_target", "bind_wrong_target", "image_negative_width",
                        "image_negative_height", "image_border_2", "image_negative_level",
                        "image_bad_format", "image_bad_internal_format",
                        "image_packed_type_mismatch", "image_bad_target",
                        "texparameter_bad_value", "texparameter_bad_pname", "texenv_bad_mode",
                        "texenv_bad_target", "subimage_out_of_bounds", "subimage_negative_size",
                        "subimage_undefined_level", "copyteximage_negative"]


def frag_buffers(b, fault):
    target = b.pick(BUFFER_TARGETS)
    name = b.pick([3, 5, 9])
    binding = {"GL_ARRAY_BUFFER": "GL_ARRAY_BUFFER_BINDING",
               "GL_ELEMENT_ARRAY_BUFFER": "GL_ELEMENT_ARRAY_BUFFER_BINDING"}[target]
    if fault == "bind_buffer_bad_target":
        b.call("glBindBuffer", "GL_FRONT", name)
    if fault == "bufferdata_nothing_bound":
        b.call("glBindBuffer", target, 0)
        b.call("glBufferData", target, 16, None, "GL_STATIC_DRAW")
        return
    b.call("glBindBuffer", target, name)
    size = b.pick([0, 8, 16, 64])
    usage = b.pick(BUFFER_USAGES)
    if fault == "bufferdata_negative_size":
        b.call("glBufferData", target, -8, None, usage)
    elif fault == "bufferdata_bad_usage":
        b.call("glBufferData", target, size, None, "GL_FRONT")
    elif fault == "bufferdata_bad_target":
        b.call("glBufferData", "GL_FRONT", size, None, usage)
    b.call("glBufferData", target, 16, None, usage)
    data = typed("uint8", [1, 2, 3, 4])
    if fault == "buffersubdata_out_of_range":
        b.call("glBufferSubData", target, 14, 4, data)
    elif fault == "buffersubdata_negative_offset":
        b.call("glBufferSubData", target, -1, 4, data)
    else:
        b.call("glBufferSubData", target, b.pick([0, 4, 12]), 4, data)
    b.query("glGetIntegerv", [binding], 1)
    b.query("glIsBuffer", [name], 1)
    if b.rng.random() < 0.3:
        b.call("glDeleteBuffers", 1, [name])
        b.query("glIsBuffer", [name], 1)
        b.query("glGetIntegerv", [binding], 1)


frag_buffers.faults = ["bind_buffer_bad_target", "bufferdata_nothing_bound",
                       "bufferdata_negative_size", "bufferdata_bad_usage",
                       "bufferdata_bad_target", "buffersubdata_out_of_range",
                       "buffersubdata_negative_offset"]


def frag_raster_state(b, fault):
    choice = b.rng.randint(0, 6)
    if fault == "line_width_zero":
        b.call("glLineWidth", b.pick([0.0, -1.5]))
    elif fault == "point_size_negative":
        b.call("glPointSize", b.pick([0.0, -3.0]))
    elif fault == "polygon_mode_bad_face":
        b.call("glPolygonMode", b.pick(["GL_LESS", "GL_LINE"]), "GL_LINE")
    elif fault == "polygon_mode_bad_mode":
        b.call("glPolygonMode", b.pick(FACES), b.pick(["GL_LESS", "GL_FRONT"]))
    elif fault == "cull_face_bad":
        b.call("glCullFace", b.pick(["GL_LINE", "GL_CCW"]))
    elif fault == "front_face_bad":
        b.call("glFrontFace", b.pick(["GL_FRONT", "GL_LINE"]))
    elif fault == "shade_model_bad":
        b.call("glShadeModel", b.pick(["GL_LINE", "GL_FRONT"]))
    elif fault == "viewport_negative":
        b.call("glViewport", 0, 0, b.pick([-1, 8]), b.pick([-4]))
    elif fault == "scissor_negative":
        b.call("glScissor", 1, 1, -2, 8)
    elif fault == "hint_bad_target":
        b.call("glHint", "GL_FRONT", "GL_NICEST")
    elif fault == "hint_bad_mode":
        b.call("glHint", b.pick(HINT_TARGETS), "GL_FRONT")
    if choice == 0:
        b.call("glLineWidth", b.uniform(0.5, 8, 1))
        b.call("glPointSize", b.uniform(0.5, 8, 1))
    elif choice == 1:
        b.call("glPolygonMode", b.pick(FACES), b.pick(POLYGON_MODES))
    elif choice == 2:
        b.call("glCullFace", b.pick(FACES))
        b.call("glFrontFace", b.pick(["GL_CW", "GL_CCW"]))
    elif choice == 3:
        b.call("glShadeModel", b.pick(["GL_FLAT", "GL_SMOOTH"]))
        b.call("glLineStipple", b.rng.randint(1, 300), b.rng.randint(0, 65535))
    elif choice == 4:
        b.call("glViewport", b.rng.randint(0, 8), b.rng.randint(0, 8), b.rng.randint(0, 40), b.rng.randint(0, 40))
        b.call("glScissor", b.rng.randint(0, 8), b.rng.randint(0, 8), b.rng.randint(0, 40), b.rng.randint(0, 40))
    elif choice == 5:
        b.call("glDepthRange", b.uniform(-0.5, 1.5), b.uniform(-0.5, 1.5))
        b.call("glPolygonOffset", b.uniform(-2, 2), b.uniform(-2, 2))
    else:
        b.call("glHint", b.pick(HINT_TARGETS), b.pick(HINT_MODES))
    for query in b.rng.sample([q for q in STATE_QUERIES if q[1][0] in (
            "GL_LINE_WIDTH", "GL_POINT_SIZE", "GL_POLYGON_MODE", "GL_CULL_FACE_MODE",
            "GL_FRONT_FACE", "GL_SHADE_MODEL", "GL_VIEWPORT", "GL_SCISSOR_BOX",
            "GL_DEPTH_RANGE")], 3):
        b.query(query[0], query[1], query[2])


frag_raster_state.faults = ["line_width_zero", "point_size_negative", "polygon_mode_bad_face",
                            "polygon_mode_bad_mode", "cull_face_bad", "front_face_bad",
                            "shade_model_bad", "viewport_negative", "scissor_negative",
                            "hint_bad_target", "hint_bad_mode"]


def frag_fragment_ops(b, fault):
    faults = {
        "depth_func_bad": ("glDepthFunc", [b.pick(NOT_A_FUNC)]),
        "alpha_func_bad": ("glAlphaFunc", [b.pick(NOT_A_FUNC), 0.5]),
        "blend_src_bad": ("glBlendFunc", [b.pick(NOT_A_BLEND_FACTOR), "GL_ONE"]),
        "blend_dst_bad": ("glBlendFunc", ["GL_ONE", b.pick(NOT_A_BLEND_FACTOR)]),
        "blend_equation_bad": ("glBlendEquation", [b.pick(["GL_FRONT", "GL_ONE"])]),
        "stencil_func_bad": ("glStencilFunc", [b.pick(NOT_A_FUNC), 1, 255]),
        "stencil_op_bad": ("glStencilOp", ["GL_KEEP", b.pick(["GL_FRONT", "GL_LESS"]), "GL_KEEP"]),
        "logic_op_bad": ("glLogicOp", [b.pick(["GL_FRONT", "GL_LESS"])]),
        "clear_bad_bits": ("glClear", [b.pick([0x1, 0x8000 | 0x100000])]),
        "accum_without_buffer": ("glAccum", [b.pick(["GL_ACCUM", "GL_LOAD", "GL_RETURN"]), 0.5]),
        "draw_buffer_aux": ("glDrawBuffer", ["GL_AUX0"]),
        "draw_buffer_bad": ("glDrawBuffer", ["GL_LESS"]),
        "read_buffer_bad": ("glReadBuffer", [b.pick(["GL_LESS", "GL_AUX1"])]),
        "fog_mode_bad": ("glFogi", ["GL_FOG_MODE", "GL_FRONT"]),
        "fog_density_negative": ("glFogf", ["GL_FOG_DENSITY", -0.5]),
    }
    if fault in faults:
        name, args = faults[fault]
        b.call(name, *args)
    choice = b.rng.randint(0, 5)
    if choice == 0:
        b.call("glDepthFunc", b.pick(FUNCS))
        b.call("glDepthMask", b.pick([0, 1]))
        b.query("glGetIntegerv", ["GL_DEPTH_FUNC"], 1)
        b.query("glGetBooleanv", ["GL_DEPTH_WRITEMASK"], 1)
    elif choice == 1:
        b.call("glBlendFunc", b.pick(BLEND_SRC), b.pick(BLEND_DST))
        b.call("glAlphaFunc", b.pick(FUNCS), b.uniform(0, 1))
        b.query("glGetIntegerv", ["GL_BLEND_SRC"], 1)
        b.query("glGetIntegerv", ["GL_BLEND_DST"], 1)
        b.query("glGetFloatv", ["GL_ALPHA_TEST_REF"], 1)
    elif choice == 2:
        b.call("glStencilFunc", b.pick(FUNCS), b.rng.randint(0, 255), 255)
        b.call("glStencilOp", b.pick(STENCIL_OPS), b.pick(STENCIL_OPS), b.pick(STENCIL_OPS))
        b.call("glStencilMask", b.rng.randint(0, 255))
        b.query("glGetIntegerv", ["GL_STENCIL_FUNC"], 1)
        b.query("glGetIntegerv", ["GL_STENCIL_FAIL"], 1)
    elif choice == 3:
        b.call("glLogicOp", b.pick(LOGIC_OPS))
        b.call("glColorMask", b.pick([0, 1]), b.pick([0, 1]), 1, 1)
        b.call("glClearColor", b.uniform(0, 1), b.uniform(0, 1), b.uniform(0, 1), 1.0)
        b.call("glClearDepth", b.uniform(0, 1))
        b.call("glClearStencil", b.rng.randint(0, 255))
        b.call("glClear", b.pick(["GL_COLOR_BUFFER_BIT", "GL_DEPTH_BUFFER_BIT", "GL_STENCIL_BUFFER_BIT"]))
        b.query("glGetIntegerv", ["GL_LOGIC_OP_MODE"], 1)
        b.query("glGetBooleanv", ["GL_COLOR_WRITEMASK"], 4)
        b.call("glColorMask", 1, 1, 1, 1)
    elif choice == 4:
        # (no front buffer: Mesa 22's softpipe crashes on Xvfb when it touches one)
        b.call("glDrawBuffer", b.pick(["GL_BACK", "GL_BACK_LEFT", "GL_NONE"]))
        b.call("glReadBuffer", b.pick(["GL_BACK", "GL_BACK_LEFT"]))
        b.query("glGetIntegerv", ["GL_DRAW_BUFFER"], 1)
        b.query("glGetIntegerv", ["GL_READ_BUFFER"], 1)
        b.call("glDrawBuffer", "GL_BACK")
    else:
        b.call("glFogi", "GL_FOG_MODE", b.pick(["GL_LINEAR", "GL_EXP", "GL_EXP2"]))
        b.call("glFogf", "GL_FOG_DENSITY", b.uniform(0, 2))
        b.call("glFogfv", "GL_FOG_COLOR", [b.uniform(0, 1), 0.5, 0.25, 1.0])
        b.query("glGetIntegerv", ["GL_FOG_MODE"], 1)
        b.query("glGetFloatv", ["GL_FOG_DENSITY"], 1)


frag_fragment_ops.faults = ["depth_func_bad", "alpha_func_bad", "blend_src_bad", "blend_dst_bad",
                            "blend_equation_bad", "stencil_func_bad", "stencil_op_bad",
                            "logic_op_bad", "clear_bad_bits", "accum_without_buffer",
                            "draw_buffer_aux", "draw_buffer_bad", "read_buffer_bad",
                            "fog_mode_bad", "fog_density_negative"]


def frag_lighting(b, fault):
    light = b.pick(["GL_LIGHT0", "GL_LIGHT1", "GL_LIGHT7"])
    faults = {
        "spot_cutoff_bad": ("glLightf", [light, "GL_SPOT_CUTOFF", b.pick([100.0, -1.0, 90.5])]),
        "spot_exponent_bad": ("glLightf", [light, "GL_SPOT_EXPONENT", b.pick([129.0, -1.0])]),
        "attenuation_negative": ("glLightf", [light, b.pick(["GL_CONSTANT_ATTENUATION",
                                                              "GL_LINEAR_ATTENUATION",
                                                              "GL_QUADRATIC_ATTENUATION"]), -0.5]),
        "light_bad_enum": ("glLightf", ["GL_FRONT", "GL_SPOT_EXPONENT", 1.0]),
        "light_bad_pname": ("glLightf", [light, "GL_FRONT", 1.0]),
        "shininess_bad": ("glMaterialf", ["GL_FRONT", "GL_SHININESS", b.pick([129.0, -2.0])]),
        "material_bad_face": ("glMaterialf", ["GL_LESS", "GL_SHININESS", 10.0]),
        "light_model_bad_pname": ("glLightModeli", ["GL_FRONT", 1]),
        "color_material_bad_mode": ("glColorMaterial", ["GL_FRONT", "GL_LESS"]),
        "color_material_bad_face": ("glColorMaterial", ["GL_LESS", "GL_DIFFUSE"]),
    }
    if fault in faults:
        name, args = faults[fault]
        b.call(name, *args)
    choice = b.rng.randint(0, 3)
    if choice == 0:
        b.call("glLightf", light, "GL_SPOT_CUTOFF", b.pick([0.0, 30.0, 90.0, 180.0]))
        b.call("glLightf", light, "GL_SPOT_EXPONENT", b.uniform(0, 128, 1))
        b.query("glGetLightfv", [light, "GL_SPOT_CUTOFF"], 1)
    elif choice == 1:
        b.call("glLightfv", light, "GL_DIFFUSE", [b.uniform(0, 1), b.uniform(0, 1), 0.5, 1.0])
        b.call("glLightfv", light, "GL_POSITION", [b.uniform(-2, 2), 1.0, 1.0, b.pick([0.0, 1.0])])
        b.query("glGetLightfv", [light, "GL_DIFFUSE"], 4)
    elif choice == 2:
        b.call("glMaterialf", b.pick(FACES), "GL_SHININESS", b.uniform(0, 128, 1))
        b.call("glMaterialfv", b.pick(FACES), "GL_AMBIENT", [0.1, 0.2, 0.3, 1.0])
        b.query("glGetMaterialfv", ["GL_FRONT", "GL_SHININESS"], 1)
    else:
        b.call("glLightModeli", b.pick(["GL_LIGHT_MODEL_TWO_SIDE", "GL_LIGHT_MODEL_LOCAL_VIEWER"]),
               b.pick([0, 1]))
        b.call("glLightModelfv", "GL_LIGHT_MODEL_AMBIENT", [0.3, 0.3, 0.3, 1.0])
        b.call("glColorMaterial", b.pick(FACES), b.pick(["GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR",
                                                         "GL_EMISSION", "GL_AMBIENT_AND_DIFFUSE"]))
        b.query("glGetIntegerv", ["GL_COLOR_MATERIAL_PARAMETER"], 1)


frag_lighting.faults = ["spot_cutoff_bad", "spot_exponent_bad", "attenuation_negative",
                        "light_bad_enum", "light_bad_pname", "shininess_bad", "material_bad_face",
                        "light_model_bad_pname", "color_material_bad_mode",
                        "color_material_bad_face"]


def frag_pixels(b, fault):
    faults = {
        "unpack_alignment_bad": ("glPixelStorei", ["GL_UNPACK_ALIGNMENT", b.pick([0, 3, 16])]),
        "pack_row_length_negative": ("glPixelStorei", ["GL_PACK_ROW_LENGTH", -1]),
        "pixel_store_bad_pname": ("glPixelStorei", ["GL_FRONT", 1]),
        "pixel_transfer_bad_pname": ("glPixelTransferf", ["GL_FRONT", 1.0]),
        "drawpixels_negative": ("glDrawPixels", [-2, 2, "GL_RGB", "GL_UNSIGNED_BYTE",
                                                 typed("uint8", [0] * 12)]),
        "bitmap_negative": ("glBitmap", [-1, 1, 0, 0, 0, 0, None]),
        "copypixels_negative": ("glCopyPixels", [0, 0, -3, 3, "GL_COLOR"]),
        "copypixels_bad_type": ("glCopyPixels", [0, 0, 3, 3, "GL_RGB"]),
    }
    if fault in faults:
        name, args = faults[fault]
        b.call(name, *args)
    b.call("glPixelStorei", "GL_UNPACK_ALIGNMENT", b.pick([1, 2, 4, 8]))
    b.call(b.pick(["glRasterPos2f", "glWindowPos2f"]), b.uniform(0, 0.5), b.uniform(0, 0.5))
    b.call("glPixelZoom", b.uniform(0.5, 2), b.uniform(0.5, 2))
    b.call("glPixelTransferf", b.pick(["GL_RED_SCALE", "GL_GREEN_BIAS"]), b.uniform(0, 1))
    # 16 bytes cover two rows under any unpack alignment up to 8
    b.call("glDrawPixels", 2, 2, b.pick(["GL_RGB", "GL_LUMINANCE"]), "GL_UNSIGNED_BYTE",
           typed("uint8", list(range(16))))
    b.call("glBitmap", 0, 0, 0, 0, b.uniform(-2, 2), 1.0, None)
    b.call("glCopyPixels", 0, 0, 4, 4, b.pick(["GL_COLOR", "GL_DEPTH", "GL_STENCIL"]))
    b.query("glGetIntegerv", ["GL_UNPACK_ALIGNMENT"], 1)
    b.call("glPixelTransferf", "GL_RED_SCALE", 1.0)
    b.call("glPixelTransferf", "GL_GREEN_BIAS", 0.0)
    b.call("glPixelZoom", 1.0, 1.0)


frag_pixels.faults = ["unpack_alignment_bad", "pack_row_length_negative", "pixel_store_bad_pname",
                      "pixel_transfer_bad_pname", "drawpixels_negative", "bitmap_negative",
                      "copypixels_negative", "copypixels_bad_type"]


def frag_arrays(b, fault):
    faults = {
        "drawarrays_bad_mode": ("glDrawArrays", [b.pick(NOT_A_PRIMITIVE), 0, 3]),
        "drawarrays_negative_count": ("glDrawArrays", ["GL_TRIANGLES", 0, -3]),
        "drawelements_bad_type": ("glDrawElements", ["GL_TRIANGLES", 3, "GL_FLOAT",
                                                     typed("uint32", [0, 1, 2])]),
        "drawelements_negative_count": ("glDrawElements", ["GL_TRIANGLES", -3, "GL_UNSIGNED_INT",
                                                           typed("uint32", [0, 1, 2])]),
        "vertexpointer_bad_size": ("glVertexPointer", [b.pick([1, 5]), "GL_FLOAT", 0, None]),
        "vertexpointer_negative_stride": ("glVertexPointer", [3, "GL_FLOAT", -4, None]),
        "vertexpointer_bad_type": ("glVertexPointer", [3, "GL_UNSIGNED_BYTE", 0, None]),
        "colorpointer_bad_size": ("glColorPointer", [2, "GL_FLOAT", 0, None]),
        "enable_client_state_bad": ("glEnableClientState", [b.pick(["GL_FRONT", "GL_LIGHTING"])]),
    }
    if fault in faults:
        name, args = faults[fault]
        b.call(name, *args)
    # all arrays stay disabled: the draws below are valid and draw nothing
    b.call("glDrawArrays", b.pick(PRIMITIVES), 0, b.rng.randint(0, 6))
    b.call("glDrawElements", b.pick(PRIMITIVES), 3, "GL_UNSIGNED_SHORT", typed("uint16", [0, 1, 2]))
    b.call("glEnableClientState", b.pick(["GL_NORMAL_ARRAY", "GL_COLOR_ARRAY"]))
    b.query("glIsEnabled", ["GL_COLOR_ARRAY"], 1)
    b.call("glDisableClientState", "GL_NORMAL_ARRAY")
    b.call("glDisableClientState", "GL_COLOR_ARRAY")


frag_arrays.faults = ["drawarrays_bad_mode", "drawarrays_negative_count", "drawelements_bad_type",
                      "drawelements_negative_count", "vertexpointer_bad_size",
                      "vertexpointer_negative_stride", "vertexpointer_bad_type",
                      "colorpointer_bad_size", "enable_client_state_bad"]


def frag_selection(b, fault):
    if fault == "rendermode_bad":
        b.call("glRenderMode", "GL_FRONT")
        return
    if fault == "feedback_bad_type":
        b.call("glFeedbackBuffer", 32, "GL_FRONT")
        return
    b.call("glSelectBuffer", 32)
    b.call("glRenderMode", "GL_SELECT")
    b.query("glGetIntegerv", ["GL_RENDER_MODE"], 1)
    if fault == "selectbuffer_in_select_mode":
        b.call("glSelectBuffer", 32)
    b.call("glInitNames")
    if fault == "loadname_empty_stack":
        b.call("glLoadName", 3)
    if fault == "popname_underflow":
        b.call("glPopName")
    b.call("glPushName", 1)
    b.call("glLoadName", 2)
    b.call("glPopName")
    b.call("glRenderMode", "GL_RENDER")
    b.call("glPushName", 5)                   # ignored outside selection mode: no error
    b.call("glPopName")


# (no "glRenderMode(GL_SELECT) before glSelectBuffer": Mesa 22 reports GL_INVALID_OPERATION
# but enters selection mode anyway, and PyOpenGL then fails to leave it)
frag_selection.faults = ["rendermode_bad",
                         "feedback_bad_type", "selectbuffer_in_select_mode",
                         "loadname_empty_stack", "popname_underflow"]


def frag_misc(b, fault):
    faults = {
        "clip_plane_bad": ("glClipPlane", ["GL_FRONT", [1.0, 0.0, 0.0, 0.0]]),
        "texgen_bad_coord": ("glTexGeni", ["GL_FRONT", "GL_TEXTURE_GEN_MODE", "GL_OBJECT_LINEAR"]),
        "texgen_bad_mode": ("glTexGeni", ["GL_S", "GL_TEXTURE_GEN_MODE", "GL_FRONT"]),
        "texgen_r_sphere_map": ("glTexGeni", ["GL_R", "GL_TEXTURE_GEN_MODE", "GL_SPHERE_MAP"]),
        "interleaved_bad_format": ("glInterleavedArrays", ["GL_FRONT", 0, None]),
    }
    if fault in faults:
        name, args = faults[fault]
        b.call(name, *args)
    b.call("glClipPlane", b.pick(["GL_CLIP_PLANE0", "GL_CLIP_PLANE1", "GL_CLIP_PLANE5"]),
           [b.uniform(-1, 1), b.uniform(-1, 1), 0.0, b.uniform(-1, 1)])
    b.call("glTexGeni", b.pick(["GL_S", "GL_T"]), "GL_TEXTURE_GEN_MODE",
           b.pick(["GL_OBJECT_LINEAR", "GL_EYE_LINEAR", "GL_SPHERE_MAP"]))
    b.call("glColor4f", b.uniform(0, 1), b.uniform(0, 1), b.uniform(0, 1), b.uniform(0, 1))
    b.call("glNormal3f", b.uniform(-1, 1), b.uniform(-1, 1), b.uniform(-1, 1))
    b.call(b.pick(["glFlush", "glFinish"]))
    b.query("glGetFloatv", ["GL_CURRENT_COLOR"], 4)


frag_misc.faults = ["clip_plane_bad", "texgen_bad_coord", "texgen_bad_mode",
                    "texgen_r_sphere_map", "interleaved_bad_format"]


FRAGMENTS = [frag_enable, frag_matrix, frag_stacks, frag_begin_end, frag_lists, frag_textures,
             frag_buffers, frag_raster_state, frag_fragment_ops, frag_lighting, frag_pixels,
             frag_arrays, frag_selection, frag_misc]


def final_snapshot(b):
    for name, args, count in STATE_QUERIES:
        b.query(name, args, count)


def directed_sequences(seed):
    """One sequence per fragment kind: each fault once, with valid fragments between."""
    sequences = []
    for index, fragment in enumerate(FRAGMENTS):
        b = Builder(random.Random(seed * 1000 + index))
        for fault in fragment.faults:
            fragment(b, fault)
            fragment(b, None)
        fragment(b, None)
        final_snapshot(b)
        sequences.append({"id": "directed-%s" % fragment.__name__[len("frag_"):],
                          "calls": b.calls})
    return sequences


def random_sequences(count, seed):
    sequences = []
    for index in range(count):
        rng = random.Random(seed + 7919 * index)
        b = Builder(rng)
        for _ in range(rng.randint(5, 10)):
            fragment = rng.choice(FRAGMENTS)
            fault = rng.choice(fragment.faults) if rng.random() < 0.4 else None
            fragment(b, fault)
        final_snapshot(b)
        sequences.append({"id": "random-%03d" % index, "calls": b.calls})
    return sequences


# ---------------------------------------------------------------------------------------
# child: replay on Mesa
# ---------------------------------------------------------------------------------------

def resolve(value, gl_module):
    """Turn a JSON argument into a call argument (enum names via getattr, typed arrays)."""
    import numpy
    if isinstance(value, str):
        if not value.startswith("GL_"):
            raise ValueError("not a GL enum name: %r" % value)
        return getattr(gl_module, value)
    if isinstance(value, list):
        return [resolve(v, gl_module) for v in value]
    if isinstance(value, dict):
        return numpy.array(value["values"], dtype=value["array"])
    return value


def normalized_result(result, count):
    import numpy
    if isinstance(result, (bytes, bytearray)):
        values = numpy.frombuffer(bytes(result), numpy.uint8)
    else:
        values = numpy.asarray(result, dtype=numpy.float64).ravel()
    return [float("%.7g" % v) for v in values[:count]]


def run_child(sequence_file, out_file):
    import OpenGL
    OpenGL.ERROR_CHECKING = False
    import OpenGL.GL as gl
    import OpenGL.GLUT as glut
    data = json.loads(Path(sequence_file).read_text())
    codes = {int(getattr(gl, name)): name for name in ERROR_NAMES}
    glut.glutInit([b"mesa_errors"])
    mode = 0
    for name in data["display_mode"]:
        mode |= int(getattr(glut, name))
    glut.glutInitDisplayMode(mode)
    glut.glutInitWindowSize(*data["window_size"])
    results = []
    for sequence in data["sequences"]:
        window = glut.glutCreateWindow(b"mesa_errors")
        glut.glutDisplayFunc(lambda: None)
        while gl.glGetError() != gl.GL_NO_ERROR:
            pass
        outcome = []
        for entry in sequence["calls"]:
            function = getattr(gl, entry["call"])
            args = [resolve(a, gl) for a in entry["args"]]
            record = {}
            try:
                value = function(*args)
            except Exception as problem:          # a PyOpenGL-side failure: generator bug
                record["exception"] = "%s: %s" % (type(problem).__name__, str(problem)[:200])
                value = None
            if entry.get("check"):
                errors = []
                for _ in range(8):
                    code = int(gl.glGetError())
                    if code == int(gl.GL_NO_ERROR):
                        break
                    errors.append(codes.get(code, "0x%x" % code))
                record["errors"] = errors
            if "count" in entry and "exception" not in record:
                record["result"] = normalized_result(value, entry["count"])
            outcome.append(record)
        results.append(outcome)
        glut.glutDestroyWindow(window)
    Path(out_file).write_text(json.dumps(results))


# ---------------------------------------------------------------------------------------
# parent
# ---------------------------------------------------------------------------------------

def run_on_mesa(payload, driver):
    with tempfile.TemporaryDirectory(prefix="mesa_errors_") as scratch:
        sequences = Path(scratch) / "sequences.json"
        results = Path(scratch) / "results.json"
        sequences.write_text(json.dumps(payload))
        command = [mesa_common.mesa_python(), str(Path(__file__).resolve()), "--child",
                   str(sequences), str(results)]
        completed = subprocess.run(command, env=mesa_common.mesa_env(driver),
                                   stdin=subprocess.DEVNULL, capture_output=True, timeout=600)
        if completed.returncode != 0 or not results.exists():
            raise SystemExit("the Mesa run on %s failed (exit %d):\n%s" % (
                driver, completed.returncode, completed.stderr.decode("utf-8", "replace")[-3000:]))
        return json.loads(results.read_text())


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] == ["--child"]:
        run_child(argv[1], argv[2])
        return 0
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--random", type=int, default=DEFAULT_RANDOM_SEQUENCES)
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED)
    parser.add_argument("--out", type=Path, default=mesa_common.REFERENCE_DIR / "gl_errors.json")
    parser.add_argument("--list", action="store_true", help="print the fault kinds and exit")
    args = parser.parse_args(argv)
    if args.list:
        for fragment in FRAGMENTS:
            print("%-20s %s" % (fragment.__name__, ", ".join(fragment.faults)))
        return 0
    mesa_common.ensure_display([str(Path(__file__).resolve()), *argv])
    started = time.time()
    sequences = directed_sequences(args.seed) + random_sequences(args.random, args.seed)
    payload = {"display_mode": DISPLAY_MODE, "window_size": WINDOW_SIZE, "sequences": sequences}
    outcomes = {driver: run_on_mesa(payload, driver) for driver in mesa_common.DRIVERS}
    problems = []
    for s_index, sequence in enumerate(sequences):
        for c_index, entry in enumerate(sequence["calls"]):
            reference = outcomes["llvmpipe"][s_index][c_index]
            other = outcomes["softpipe"][s_index][c_index]
            where = "%s #%d %s%s" % (sequence["id"], c_index, entry["call"], entry["args"])
            if "exception" in reference:
                problems.append("%s raised in PyOpenGL: %s" % (where, reference["exception"]))
            elif reference != other:
                problems.append("%s: llvmpipe %s, softpipe %s" % (where, reference, other))
            else:
                entry.update({k: v for k, v in reference.items() if k in ("errors", "result")})
    if problems:
        print("\n".join(problems[:60]))
        raise SystemExit("%d calls cannot be recorded; fix the generator" % len(problems))
    for sequence in sequences:
        for entry in sequence["calls"]:
            entry.pop("check", None)
    calls = sum(len(s["calls"]) for s in sequences)
    checked = sum(1 for s in sequences for e in s["calls"] if "errors" in e)
    faulty = sum(1 for s in sequences for e in s["calls"] if e.get("errors"))
    header = {
        "about": "glGetError after every call, recorded on Mesa by tools/mesa_errors.py; "
                 "'errors' is the list drained with glGetError after the call (absent: inside "
                 "glBegin/glEnd, not checked); 'result' holds the first 'count' values of a query.",
        "display_mode": DISPLAY_MODE, "window_size": WINDOW_SIZE, "seed": args.seed,
    }
    lines = ["{"]
    for key, value in header.items():
        lines.append("%s: %s," % (json.dumps(key), json.dumps(value)))
    lines.append('"sequences": [')
    for s_index, sequence in enumerate(sequences):
        lines.append('{"id": %s, "calls": [' % json.dumps(sequence["id"]))
        body = [json.dumps(entry, separators=(",", ":")) for entry in sequence["calls"]]
        lines.append(",\n".join(body))
        lines.append("]}" + ("," if s_index < len(sequences) - 1 else ""))
    lines.append("]}")
    args.out.write_text("\n".join(lines) + "\n")
    print("%d sequences, %d calls (%d checked, %d with an error) -> %s in %.0f s" % (
        len(sequences), calls, checked, faulty, args.out, time.time() - started))
    return 0


if __name__ == "__main__":
    sys.exit(main())
