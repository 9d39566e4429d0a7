"""The GL state machine: defaults of the spec's state tables, glEnable/glIsEnabled, glGet*
conversions (§6.1.2) and return types as PyOpenGL gives them, glPushAttrib/glPopAttrib."""
import numpy as np
import pytest


def test_defaults_of_the_state_tables(gl):
    assert not gl.glIsEnabled(gl.GL_DEPTH_TEST)
    assert gl.glIsEnabled(gl.GL_DITHER)                      # the one capability on by default
    assert gl.glIsEnabled(gl.GL_MULTISAMPLE)
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_MODELVIEW
    assert gl.glGetIntegerv(gl.GL_DEPTH_FUNC) == gl.GL_LESS
    assert gl.glGetIntegerv(gl.GL_FRONT_FACE) == gl.GL_CCW
    assert gl.glGetIntegerv(gl.GL_CULL_FACE_MODE) == gl.GL_BACK
    assert list(gl.glGetIntegerv(gl.GL_POLYGON_MODE)) == [gl.GL_FILL, gl.GL_FILL]
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_SMOOTH
    assert gl.glGetIntegerv(gl.GL_LINE_STIPPLE_PATTERN) == 0xFFFF
    assert gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT) == 4
    assert gl.glGetIntegerv(gl.GL_FOG_MODE) == gl.GL_EXP
    assert gl.glGetIntegerv(gl.GL_DRAW_BUFFER) == gl.GL_FRONT      # single-buffered context
    assert gl.glGetIntegerv(gl.GL_MAX_LIGHTS) >= 8
    assert gl.glGetIntegerv(gl.GL_MAX_MODELVIEW_STACK_DEPTH) >= 32
    assert gl.glGetIntegerv(gl.GL_MAX_PROJECTION_STACK_DEPTH) >= 2
    assert list(gl.glGetIntegerv(gl.GL_VIEWPORT)) == [0, 0, 64, 64]
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == [1, 1, 1, 1]
    assert list(gl.glGetFloatv(gl.GL_CURRENT_NORMAL)) == [0, 0, 1]
    assert list(gl.glGetFloatv(gl.GL_LIGHT_MODEL_AMBIENT)) == pytest.approx([0.2, 0.2, 0.2, 1])
    assert list(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_DIFFUSE)) == [1, 1, 1, 1]
    assert list(gl.glGetLightfv(gl.GL_LIGHT1, gl.GL_DIFFUSE)) == [0, 0, 0, 1]
    assert list(gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_POSITION)) == [0, 0, 1, 0]
    assert gl.glGetLightfv(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF) == 180
    assert list(gl.glGetMaterialfv(gl.GL_FRONT, gl.GL_DIFFUSE)) == pytest.approx([0.8, 0.8, 0.8, 1])
    assert gl.glGetString(gl.GL_VERSION).startswith(b"1.5")


def test_return_types_follow_pyopengl(gl):
    mode = gl.glGetIntegerv(gl.GL_MATRIX_MODE)
    assert isinstance(mode, np.int32)
    vp = gl.glGetIntegerv(gl.GL_VIEWPORT)
    assert vp.dtype == np.int32 and vp.shape == (4,)
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert m.dtype == np.float32 and m.shape == (4, 4)
    assert gl.glGetDoublev(gl.GL_PROJECTION_MATRIX).dtype == np.float64
    wm = gl.glGetBooleanv(gl.GL_COLOR_WRITEMASK)
    assert wm.dtype == np.uint8 and list(wm) == [1, 1, 1, 1]
    assert isinstance(gl.glGetFloatv(gl.GL_LINE_WIDTH), np.float32)
    assert gl.glGenLists(1) == 1 and isinstance(gl.glGenLists(1), int)


def test_matrix_queries_are_column_major(gl):
    gl.glTranslatef(1, 2, 3)
    m = gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)
    assert list(m[3]) == [1, 2, 3, 1]                 # PyOpenGL: row 3 holds the translation
    t = gl.glGetFloatv(gl.GL_TRANSPOSE_MODELVIEW_MATRIX)
    assert list(t[:, 3]) == [1, 2, 3, 1]


def test_integer_queries_of_colours_map_to_the_integer_range(gl):
    gl.glClearColor(1.0, 0.0, 0.5, 0.25)
    v = gl.glGetIntegerv(gl.GL_COLOR_CLEAR_VALUE)
    assert v[0] == 2147483647 and v[1] == 0
    assert abs(v[2] - 2147483647 // 2) <= 64
    gl.glLineWidth(2.6)
    assert gl.glGetIntegerv(gl.GL_LINE_WIDTH) == 3    # other floats round to nearest
    assert gl.glGetBooleanv(gl.GL_LINE_WIDTH) == 1
    assert gl.glGetFloatv(gl.GL_DEPTH_TEST) == 0.0


def test_enable_disable_and_per_unit_capabilities(gl):
    gl.glEnable(gl.GL_LIGHT3)
    assert gl.glIsEnabled(gl.GL_LIGHT3) and not gl.glIsEnabled(gl.GL_LIGHT2)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glEnable(gl.GL_TEXTURE_2D)
    assert gl.glIsEnabled(gl.GL_TEXTURE_2D)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    assert gl.glIsEnabled(gl.GL_VERTEX_ARRAY)


def test_push_pop_attrib_restores_exactly_the_groups_saved(gl):
    gl.glEnable(gl.GL_LIGHTING)
    gl.glShadeModel(gl.GL_FLAT)
    gl.glLineWidth(3.0)
    gl.glPushAttrib(gl.GL_ENABLE_BIT | gl.GL_LIGHTING_BIT)
    gl.glDisable(gl.GL_LIGHTING)
    gl.glShadeModel(gl.GL_SMOOTH)
    gl.glEnable(gl.GL_FOG)
    gl.glLineWidth(5.0)                                # LINE_BIT was not saved
    gl.glPopAttrib()
    assert gl.glIsEnabled(gl.GL_LIGHTING) and not gl.glIsEnabled(gl.GL_FOG)
    assert gl.glGetIntegerv(gl.GL_SHADE_MODEL) == gl.GL_FLAT
    assert gl.glGetFloatv(gl.GL_LINE_WIDTH) == 5.0
    assert gl.glGetIntegerv(gl.GL_ATTRIB_STACK_DEPTH) == 0


def test_attrib_stack_overflow_and_underflow(gl):
    gl.glPopAttrib()
    assert gl.glGetError() == gl.GL_STACK_UNDERFLOW
    depth = gl.glGetIntegerv(gl.GL_MAX_ATTRIB_STACK_DEPTH)
    for _ in range(depth):
        gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    assert gl.glGetError() == gl.GL_NO_ERROR
    gl.glPushAttrib(gl.GL_ALL_ATTRIB_BITS)
    assert gl.glGetError() == gl.GL_STACK_OVERFLOW


def test_client_attrib_saves_pixel_store(gl):
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glPushClientAttrib(gl.GL_CLIENT_PIXEL_STORE_BIT)
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 8)
    gl.glPopClientAttrib()
    assert gl.glGetIntegerv(gl.GL_UNPACK_ALIGNMENT) == 1


def test_constants_are_named_ints(gl):
    assert gl.GL_LESS == 0x0201 and str(gl.GL_LESS) == "GL_LESS"
    assert gl.GL_TEXTURE0 == 0x84C0 and gl.GL_ARRAY_BUFFER == 0x8892
    assert {513: "x"}[gl.GL_LESS] == "x"
