"""Occlusion queries (GL 1.5): GL_SAMPLES_PASSED counts the fragments that pass the depth
and stencil tests -- checked against counts read back from the framebuffer (coverage and
depth images of the same geometry drawn alone), against counts worked out by hand
(rectangles, scissor, pixel rectangles, bitmaps) -- and the query objects' state and errors
(Mesa's, recorded by probing llvmpipe)."""
import numpy as np
import pytest

from conftest import pixel_ortho

RNG = np.random.default_rng(11)


def _count(gl, draw, name=1):
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, name)
    draw()
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    assert gl.glGetQueryObjectiv(name, gl.GL_QUERY_RESULT_AVAILABLE) == 1
    return int(gl.glGetQueryObjectuiv(name, gl.GL_QUERY_RESULT))


def _depth_image(gl):
    d = gl.glReadPixels(0, 0, 64, 64, gl.GL_DEPTH_COMPONENT, gl.GL_UNSIGNED_INT)
    return np.asarray(d).reshape(64, 64)


def _triangle(gl, tri):
    gl.glBegin(gl.GL_TRIANGLES)
    for x, y, z in tri:
        gl.glVertex3f(x, y, z)
    gl.glEnd()


def test_rectangles_with_and_without_depth_test(gl):
    pixel_ortho(gl)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    gl.glEnable(gl.GL_DEPTH_TEST)
    # two 10x10 squares at the same depth overlapping by 5x5: GL_LESS rejects the overlap
    assert _count(gl, lambda: (gl.glRectf(0, 0, 10, 10), gl.glRectf(5, 5, 15, 15))) == 175
    # the occlusion-culling idiom: no depth or colour writes, a box behind what is drawn
    gl.glDepthMask(gl.GL_FALSE)
    gl.glColorMask(0, 0, 0, 0)
    assert _count(gl, lambda: gl.glRectf(0, 0, 20, 20), 2) == 400 - 175
    gl.glDepthMask(gl.GL_TRUE)
    gl.glColorMask(1, 1, 1, 1)
    gl.glDisable(gl.GL_DEPTH_TEST)
    assert _count(gl, lambda: gl.glRectf(0, 0, 20, 20), 2) == 400
    assert gl.glGetError() == 0


@pytest.mark.parametrize("shade", ["flat", "smooth", "textured"])
def test_random_triangles_against_framebuffer_oracle(gl, shade):
    """Draw B after A with GL_LESS: the count is the pixels B covers where its depth is
    below A's, both read back from depth images of A and B drawn alone."""
    pixel_ortho(gl)
    gl.glShadeModel(gl.GL_FLAT if shade == "flat" else gl.GL_SMOOTH)
    if shade == "textured":
        gl.glBindTexture(gl.GL_TEXTURE_2D, 3)
        gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGB, 2, 2, 0, gl.GL_RGB,
                        gl.GL_UNSIGNED_BYTE, bytes(range(16)))
        gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
        gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glEnable(gl.GL_DEPTH_TEST)
    for _ in range(4):
        a = [(RNG.uniform(0, 64), RNG.uniform(0, 64), RNG.uniform(-0.9, 0.9)) for _ in range(3)]
        b = [(RNG.uniform(0, 64), RNG.uniform(0, 64), RNG.uniform(-0.9, 0.9)) for _ in range(3)]
        images = []
        for tri in (a, b):
            gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
            _triangle(gl, tri)
            images.append(_depth_image(gl))
        za, zb = images
        far = np.uint32(0xFFFFFFFF)
        covered_b = zb != far
        expect = int((covered_b & (zb < za)).sum())
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        _triangle(gl, a)
        assert _count(gl, lambda: _triangle(gl, b)) == expect
        gl.glClear(gl.GL_DEPTH_BUFFER_BIT)
        assert _count(gl, lambda: _triangle(gl, b)) == int(covered_b.sum())


def test_scissor_alpha_stencil_and_clear(gl):
    pixel_ortho(gl)
    gl.glClear(gl.GL_STENCIL_BUFFER_BIT)

    def draw():
        gl.glClear(gl.GL_COLOR_BUFFER_BIT)               # no fragments
        gl.glEnable(gl.GL_SCISSOR_TEST)
        gl.glScissor(0, 0, 3, 3)
        gl.glRectf(0, 0, 10, 10)                         # 9
        gl.glDisable(gl.GL_SCISSOR_TEST)
        gl.glEnable(gl.GL_ALPHA_TEST)
        gl.glAlphaFunc(gl.GL_GREATER, 0.5)
        gl.glColor4f(1, 1, 1, 0.2)
        gl.glRectf(0, 0, 10, 10)                         # 0
        gl.glDisable(gl.GL_ALPHA_TEST)
        gl.glEnable(gl.GL_STENCIL_TEST)
        gl.glStencilFunc(gl.GL_EQUAL, 1, 0xFF)
        gl.glRectf(0, 0, 10, 10)                         # 0: stencil is 0
        gl.glStencilFunc(gl.GL_ALWAYS, 1, 0xFF)
        gl.glRectf(20, 20, 24, 25)                       # 20
        gl.glDisable(gl.GL_STENCIL_TEST)
    assert _count(gl, draw) == 29


def test_points_lines_pixel_rectangles_and_bitmaps(gl):
    pixel_ortho(gl)

    def draw():
        gl.glBegin(gl.GL_POINTS)
        gl.glVertex2f(40.5, 40.5)                        # 1
        gl.glEnd()
        gl.glBegin(gl.GL_LINES)
        gl.glVertex2f(0, 50.5)                           # 10
        gl.glVertex2f(10, 50.5)
        gl.glEnd()
        gl.glWindowPos2i(30, 30)
        gl.glDrawPixels(4, 4, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, bytes(64))          # 16
        gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
        gl.glWindowPos2i(2, 2)
        gl.glBitmap(8, 8, 0, 0, 0, 0, bytes([0xF0] * 8))                          # 32
    assert _count(gl, draw) == 1 + 10 + 16 + 32


def test_results_accumulate_over_draws_and_restart(gl):
    pixel_ortho(gl)
    names = gl.glGenQueries(2)
    assert names.dtype == np.uint32 and len(names) == 2
    q = int(names[0])
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, q)
    for k in range(5):
        gl.glRectf(k, 0, k + 1, 3)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    assert gl.glGetQueryObjectuiv(q, gl.GL_QUERY_RESULT) == 15
    # a new query on the same object starts from zero; draws in between are not counted
    gl.glRectf(0, 0, 30, 30)
    assert _count(gl, lambda: gl.glRectf(0, 0, 2, 2), q) == 4
    assert _count(gl, lambda: None, q) == 0


def test_query_state_and_errors(gl):
    ids = gl.glGenQueries(3)
    assert not gl.glIsQuery(int(ids[0]))           # a name becomes a query at glBeginQuery
    assert gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY) == 0
    assert gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_QUERY_COUNTER_BITS) == 64
    cases = [
        (lambda: gl.glBeginQuery(gl.GL_FRONT, 1), gl.GL_INVALID_ENUM),
        (lambda: gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 0), gl.GL_INVALID_OPERATION),
        (lambda: gl.glEndQuery(gl.GL_SAMPLES_PASSED), gl.GL_INVALID_OPERATION),
        (lambda: gl.glEndQuery(gl.GL_FRONT), gl.GL_INVALID_ENUM),
        (lambda: gl.glGetQueryObjectuiv(int(ids[1]), gl.GL_QUERY_RESULT),
         gl.GL_INVALID_OPERATION),                  # never begun
        (lambda: gl.glGetQueryObjectuiv(77, gl.GL_QUERY_RESULT), gl.GL_INVALID_OPERATION),
        (lambda: gl.glGetQueryiv(gl.GL_FRONT, gl.GL_CURRENT_QUERY), gl.GL_INVALID_ENUM),
        (lambda: gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_FRONT), gl.GL_INVALID_ENUM),
        (lambda: gl.glDeleteQueries(-1, [1]), gl.GL_INVALID_VALUE),
        (lambda: gl.glGenQueries(-1), gl.GL_INVALID_VALUE),
    ]
    for call, error in cases:
        call()
        assert gl.glGetError() == error
    # any name works in the compatibility profile
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 50)
    assert gl.glIsQuery(50)
    assert gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY) == 50
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 51)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glGetQueryObjectuiv(50, gl.GL_QUERY_RESULT)                # still active
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glBegin(gl.GL_POINTS)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)                          # not between glBegin/glEnd
    gl.glEnd()
    assert gl.glGetError() == gl.GL_INVALID_OPERATION
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glGetQueryObjectuiv(50, gl.GL_FRONT)
    assert gl.glGetError() == gl.GL_INVALID_ENUM
    assert int(gl.glGenQueries(1)[0]) == 51                      # after the largest name
    # deleting the active query ends it
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 5)
    gl.glDeleteQueries(1, [5])
    assert gl.glGetQueryiv(gl.GL_SAMPLES_PASSED, gl.GL_CURRENT_QUERY) == 0
    assert not gl.glIsQuery(5)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    assert gl.glGetError() == gl.GL_INVALID_OPERATION


def test_begin_and_end_query_are_compiled_into_lists(gl):
    pixel_ortho(gl)
    gl.glNewList(1, gl.GL_COMPILE)
    gl.glBeginQuery(gl.GL_SAMPLES_PASSED, 7)
    gl.glRectf(0, 0, 4, 4)
    gl.glEndQuery(gl.GL_SAMPLES_PASSED)
    gl.glEndList()
    assert not gl.glIsQuery(7)
    gl.glCallList(1)
    assert gl.glGetQueryObjectuiv(7, gl.GL_QUERY_RESULT) == 16


def test_arb_names_and_the_inspector_alongside(gl):
    import softgl.inspect
    from softgl.GL.ARB import occlusion_query as ARB
    pixel_ortho(gl)
    assert ARB.glInitOcclusionQueryARB()
    softgl.inspect.watch_pixel(3, 3)
    try:
        ARB.glBeginQueryARB(ARB.GL_SAMPLES_PASSED_ARB, 9)
        gl.glRectf(0, 0, 8, 8)
        ARB.glEndQueryARB(ARB.GL_SAMPLES_PASSED_ARB)
        assert ARB.glGetQueryObjectuivARB(9, ARB.GL_QUERY_RESULT_ARB) == 64
    finally:
        softgl.inspect.unwatch()
