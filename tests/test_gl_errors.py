"""GL error semantics (§2.5): the offending command is ignored and changes nothing, the first
error is kept until glGetError, and with error checking on a GLError is raised (PyOpenGL)."""
import numpy as np
import pytest

import softgl
from softgl.error import GLError


def test_invalid_enum_is_recorded_and_the_call_ignored(gl):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glMatrixMode(0x1234)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert gl.glGetIntegerv(gl.GL_MATRIX_MODE) == gl.GL_PROJECTION
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_first_error_is_kept(gl):
    gl.glLineWidth(-1)                         # INVALID_VALUE
    gl.glEnable(0x9999)                        # INVALID_ENUM, not recorded over the first
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert gl.glGetFloatv(gl.GL_LINE_WIDTH) == 1.0


@pytest.mark.parametrize("args", [(0, 1, 0, 1, 0, 1), (-1, 1, -1, 1, -1, 10),
                                  (1, 1, 0, 1, 1, 10), (0, 1, 2, 2, 1, 10), (0, 1, 0, 1, 3, 3)])
def test_frustum_rejects_bad_planes(gl, args):
    before = gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX)
    gl.glFrustum(*args)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    assert np.array_equal(gl.glGetDoublev(gl.GL_MODELVIEW_MATRIX), before)


def test_matrix_stack_depths(gl):
    for _ in range(31):
        gl.glPushMatrix()
    assert gl.glGetError() == gl.GL_NO_ERROR
    gl.glTranslatef(5, 0, 0)
    gl.glPushMatrix()
    assert gl.glGetError() == gl.GL_STACK_OVERFLOW
    assert gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH) == 32
    assert gl.glGetFloatv(gl.GL_MODELVIEW_MATRIX)[3][0] == 5.0
    for _ in range(31):
        gl.glPopMatrix()
    gl.glPopMatrix()
    assert gl.glGetError() == gl.GL_STACK_UNDERFLOW
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glPushMatrix()
    assert gl.glGetError() == gl.GL_NO_ERROR
    gl.glPopMatrix()
    gl.glPopMatrix()
    assert gl.glGetError() == gl.GL_STACK_UNDERFLOW


def test_calls_between_begin_and_end(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    gl.glColor3f(1, 0, 0)
    gl.glNormal3f(0, 0, 1)
    gl.glVertex2f(0, 0)
    gl.glEnable(gl.GL_LIGHTING)                # not allowed inside: ignored
    gl.glPushMatrix()
    gl.glEnd()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    assert not gl.glIsEnabled(gl.GL_LIGHTING)
    assert gl.glGetIntegerv(gl.GL_MODELVIEW_STACK_DEPTH) == 1
    gl.glEnd()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glBegin(gl.GL_POINTS)
    gl.glBegin(gl.GL_POINTS)
    gl.glEnd()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glBegin(0x42)
    assert gl.glGetError() == gl.GL_INVALID_ENUM


def test_glerror_raised_with_checking_on(gl):
    softgl.ERROR_CHECKING = True
    with pytest.raises(GLError) as info:
        gl.glDepthFunc(gl.GL_TRIANGLES)
    assert info.value.err == gl.GL_INVALID_ENUM
    assert info.value.description == b"invalid enumerant"
    assert gl.glGetError() == gl.GL_NO_ERROR          # taken off the flag, as PyOpenGL does
    gl.glBegin(gl.GL_LINES)
    gl.glMatrixMode(gl.GL_PROJECTION)                 # recorded inside, raised at glEnd
    with pytest.raises(GLError) as info:
        gl.glEnd()
    assert info.value.err == gl.GL_INVALID_OPERATION


def test_other_invalid_values(gl):
    gl.glViewport(0, 0, -1, 10)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glScissor(0, 0, 10, -2)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glPointSize(0)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glClear(0x1)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glNewList(0, gl.GL_COMPILE)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glEndList()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glDrawBuffer(gl.GL_BACK)                       # single-buffered: no back buffer
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glLightf(gl.GL_LIGHT0, gl.GL_SPOT_CUTOFF, 95.0)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glMaterialf(gl.GL_FRONT, gl.GL_SHININESS, 200.0)
    assert gl.glGetError() == gl.GL_INVALID_VALUE
    gl.glAccum(gl.GL_ACCUM, 1.0)                      # no accumulation buffer
    assert gl.glGetError() == gl.GL_INVALID_OPERATION


def test_viewport_is_clamped_to_the_maximum(gl):
    gl.glViewport(0, 0, 10 ** 6, 10 ** 6)
    assert gl.glGetError() == gl.GL_NO_ERROR
    assert list(gl.glGetIntegerv(gl.GL_VIEWPORT)[2:]) == list(gl.glGetIntegerv(gl.GL_MAX_VIEWPORT_DIMS))
