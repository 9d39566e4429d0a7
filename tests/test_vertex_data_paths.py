"""Every way vertex data enters gives the same image: immediate mode, vertex arrays
(client memory, interleaved, buffer objects, PyOpenGL's vbo helper), glDrawElements and
glArrayElement, display lists (compiled, nested, COMPILE_AND_EXECUTE) — and display lists
capture array data at compile time but use current values at execution time."""
import ctypes

import numpy as np
import pytest

from conftest import pixel_ortho, read_rgb

VERTS = np.array([[8, 8], [56, 10], [30, 56], [10, 40]], np.float32)
COLORS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0]], np.float32)
QUAD = [0, 1, 2, 0, 2, 3]


def immediate(gl):
    gl.glBegin(gl.GL_TRIANGLES)
    for i in QUAD:
        gl.glColor3fv(COLORS[i])
        gl.glVertex2fv(VERTS[i])
    gl.glEnd()


def reference(gl):
    pixel_ortho(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    immediate(gl)
    return read_rgb(gl)


def test_client_arrays_and_elements(gl):
    ref = reference(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, VERTS)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, COLORS)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, np.array(QUAD, np.uint32))
    assert np.array_equal(read_rgb(gl), ref)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)
    gl.glDrawRangeElements(gl.GL_TRIANGLES, 0, 3, 3, gl.GL_UNSIGNED_SHORT, np.array([0, 2, 3], np.uint16))
    assert np.array_equal(read_rgb(gl), ref)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glBegin(gl.GL_TRIANGLES)
    for i in QUAD:
        gl.glArrayElement(i)
    gl.glEnd()
    assert np.array_equal(read_rgb(gl), ref)


def test_elements_not_starting_at_zero(gl):
    """Indices whose smallest is not 0 (softgl reads only the range they use) draw what
    glDrawArrays draws from that first vertex, and the caller's index array is left as
    it was."""
    pixel_ortho(gl)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, VERTS)
    gl.glColorPointer(3, gl.GL_FLOAT, 0, COLORS)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glDrawArrays(gl.GL_TRIANGLES, 1, 3)
    ref = read_rgb(gl)
    assert len(np.unique(ref.reshape(-1, 3), axis=0)) > 10
    for idx in (np.array([1, 2, 3], np.uint32), np.array([1, 2, 3], np.int64)):
        kept = idx.copy()
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)
        gl.glDrawElements(gl.GL_TRIANGLES, 3, gl.GL_UNSIGNED_INT, idx)
        assert np.array_equal(read_rgb(gl), ref)
        assert np.array_equal(idx, kept)


def test_interleaved_and_integer_colours(gl):
    ref = reference(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    data = np.hstack([COLORS, VERTS, np.zeros((4, 1), np.float32)]).astype(np.float32)
    gl.glInterleavedArrays(gl.GL_C3F_V3F, 0, data)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_BYTE, bytes(QUAD))
    assert np.array_equal(read_rgb(gl), ref)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColorPointer(3, gl.GL_UNSIGNED_BYTE, 0, (COLORS * 255).astype(np.uint8))
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, VERTS)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glDisableClientState(gl.GL_NORMAL_ARRAY)
    gl.glDisableClientState(gl.GL_TEXTURE_COORD_ARRAY)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, QUAD)
    assert np.array_equal(read_rgb(gl), ref)


def test_buffer_objects_map_and_vbo_helper(gl):
    ref = reference(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    vbo, ibo = gl.glGenBuffers(2)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, vbo)
    inter = np.hstack([VERTS, COLORS]).astype(np.float32)
    gl.glBufferData(gl.GL_ARRAY_BUFFER, inter.nbytes, None, gl.GL_STATIC_DRAW)
    ptr = gl.glMapBuffer(gl.GL_ARRAY_BUFFER, gl.GL_WRITE_ONLY)
    ctypes.memmove(ptr, inter.tobytes(), inter.nbytes)
    assert gl.glUnmapBuffer(gl.GL_ARRAY_BUFFER)
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glEnableClientState(gl.GL_COLOR_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 20, None)
    gl.glColorPointer(3, gl.GL_FLOAT, 20, ctypes.c_void_p(8))
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, ibo)
    gl.glBufferData(gl.GL_ELEMENT_ARRAY_BUFFER, np.array(QUAD, np.uint16), gl.GL_STATIC_DRAW)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_SHORT, None)
    assert np.array_equal(read_rgb(gl), ref)
    assert gl.glGetBufferParameteriv(gl.GL_ARRAY_BUFFER, gl.GL_BUFFER_SIZE) == inter.nbytes
    assert gl.glIsBuffer(vbo) and not gl.glIsBuffer(99)
    gl.glBindBuffer(gl.GL_ARRAY_BUFFER, 0)
    gl.glBindBuffer(gl.GL_ELEMENT_ARRAY_BUFFER, 0)
    from softgl.arrays import vbo as vbo_module
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    buf = vbo_module.VBO(inter)
    buf.bind()
    gl.glVertexPointer(2, gl.GL_FLOAT, 20, buf)
    gl.glColorPointer(3, gl.GL_FLOAT, 20, buf + 8)
    gl.glDrawElements(gl.GL_TRIANGLES, 6, gl.GL_UNSIGNED_INT, QUAD)
    buf.unbind()
    assert np.array_equal(read_rgb(gl), ref)


def test_display_lists(gl):
    ref = reference(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    inner = gl.glGenLists(2)
    gl.glNewList(inner, gl.GL_COMPILE)
    immediate(gl)
    gl.glEndList()
    gl.glNewList(inner + 1, gl.GL_COMPILE)
    gl.glCallList(inner)                         # nested
    gl.glEndList()
    assert not read_rgb(gl).any()                # GL_COMPILE draws nothing
    gl.glCallList(inner + 1)
    assert np.array_equal(read_rgb(gl), ref)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glListBase(inner)
    gl.glCallLists([1])
    assert np.array_equal(read_rgb(gl), ref)
    assert gl.glIsList(inner) and not gl.glIsList(inner + 7)
    gl.glDeleteLists(inner, 2)
    assert not gl.glIsList(inner)


def test_lists_capture_arrays_but_not_current_values(gl):
    pixel_ortho(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    verts = VERTS.copy()
    gl.glEnableClientState(gl.GL_VERTEX_ARRAY)
    gl.glVertexPointer(2, gl.GL_FLOAT, 0, verts)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE_AND_EXECUTE)
    gl.glDrawArrays(gl.GL_TRIANGLES, 0, 3)       # array data dereferenced now
    gl.glBegin(gl.GL_POINTS)                      # no colour given: current at execution
    gl.glVertex2f(60.5, 60.5)
    gl.glEnd()
    gl.glEndList()
    first = read_rgb(gl)
    assert tuple(first[60, 60]) == (255, 255, 255)
    verts[:] = 0                                  # changing the client array afterwards ...
    gl.glClear(gl.GL_COLOR_BUFFER_BIT)
    gl.glColor3f(0, 1, 0)
    gl.glCallList(lst)
    img = read_rgb(gl)
    assert lit_count(img) == lit_count(first)     # ... does not change the list
    assert tuple(img[60, 60]) == (0, 255, 0)      # the point takes the current colour


def lit_count(img):
    return int((img.max(axis=2) > 0).sum())


def test_current_values_after_end_are_the_last_given(gl):
    gl.glBegin(gl.GL_POINTS)
    gl.glColor3f(0.5, 0.25, 1.0)
    gl.glNormal3f(0, 1, 0)
    gl.glVertex2f(1, 1)
    gl.glColor4ub(255, 0, 51, 102)
    gl.glVertex2f(2, 2)
    gl.glEnd()
    assert list(gl.glGetFloatv(gl.GL_CURRENT_COLOR)) == pytest.approx([1, 0, 0.2, 0.4])
    assert list(gl.glGetFloatv(gl.GL_CURRENT_NORMAL)) == [0, 1, 0]
