"""The rasterizer's fused fast paths (flat colour, smooth colour with only the depth test)
must give exactly the pixels of the general fragment path.  The general path is forced by
state that changes no fragment: an alpha test with GL_ALWAYS."""
import numpy as np
import pytest

from conftest import read_rgb


def _projection(gl, perspective):
    gl.glMatrixMode(gl.GL_PROJECTION)
    gl.glLoadIdentity()
    if perspective:
        gl.glFrustum(-1, 1, -1, 1, 1, 10)
    else:
        gl.glOrtho(-1, 1, -1, 1, 1, 10)
    gl.glMatrixMode(gl.GL_MODELVIEW)
    gl.glLoadIdentity()


def _fast_and_general(gl, draw):
    """The image draw() gives on the fast path, and with the general fragment path forced
    (an alpha test that passes everything)."""
    fast = draw()
    gl.glEnable(gl.GL_ALPHA_TEST)
    gl.glAlphaFunc(gl.GL_ALWAYS, 0.0)
    general = draw()
    gl.glDisable(gl.GL_ALPHA_TEST)
    return fast, general


def _scene(gl, rng, mode, perspective, depth_func):
    gl.glClearColor(0.1, 0.2, 0.3, 1.0)
    gl.glClearDepth(0.0 if depth_func == gl.GL_GREATER else 1.0)
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _projection(gl, perspective)
    gl.glEnable(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(depth_func)
    gl.glShadeModel(gl.GL_SMOOTH)
    n = 60 if mode == gl.GL_TRIANGLES else 200
    pos = np.c_[rng.uniform(-3, 3, (n * 3, 2)), rng.uniform(-9, -1.5, (n * 3, 1))]
    col = rng.uniform(0, 1, (n * 3, 4))
    gl.glBegin(mode)
    for p, c in zip(pos, col):
        gl.glColor4f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()
    return read_rgb(gl).copy()


@pytest.mark.parametrize("perspective", [False, True])
@pytest.mark.parametrize("prim", ["GL_TRIANGLES", "GL_LINES"])
@pytest.mark.parametrize("depth_func", ["GL_LESS", "GL_LEQUAL", "GL_GREATER"])
def test_smooth_fast_path_equals_general_path(gl, prim, perspective, depth_func):
    mode, func = getattr(gl, prim), getattr(gl, depth_func)
    fast, general = _fast_and_general(
        gl, lambda: _scene(gl, np.random.default_rng(7), mode, perspective, func))
    assert len(np.unique(fast.reshape(-1, 3), axis=0)) > 100      # many colours drawn
    assert np.array_equal(fast, general)


def _fused_state(gl, perspective, depth, blend, flat):
    """Clear, then the state the fused paths accept: GL_LESS or no depth test, the
    over-blend or none, flat or smooth shading."""
    gl.glClear(gl.GL_COLOR_BUFFER_BIT | gl.GL_DEPTH_BUFFER_BIT)
    _projection(gl, perspective)
    (gl.glEnable if depth else gl.glDisable)(gl.GL_DEPTH_TEST)
    gl.glDepthFunc(gl.GL_LESS)
    (gl.glEnable if blend else gl.glDisable)(gl.GL_BLEND)
    gl.glBlendFunc(gl.GL_SRC_ALPHA, gl.GL_ONE_MINUS_SRC_ALPHA)
    gl.glShadeModel(gl.GL_FLAT if flat else gl.GL_SMOOTH)


def _smooth_lines(gl, rng, perspective, depth, blend, flat, width):
    gl.glClearColor(0.3, 0.1, 0.2, 0.6)
    _fused_state(gl, perspective, depth, blend, flat)
    gl.glEnable(gl.GL_LINE_SMOOTH)
    gl.glLineWidth(width)
    n = 120
    pos = np.c_[rng.uniform(-2, 2, (n * 2, 2)), rng.uniform(-9, -1.5, (n * 2, 1))]
    col = rng.uniform(0, 1, (n * 2, 4))
    gl.glBegin(gl.GL_LINES)
    for p, c in zip(pos, col):
        gl.glColor4f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


@pytest.mark.parametrize("perspective", [False, True])
@pytest.mark.parametrize("depth", [False, True])
@pytest.mark.parametrize("blend", [False, True])
@pytest.mark.parametrize("flat,width", [(False, 1.0), (False, 3.5), (True, 2.0)])
def test_smooth_line_fused_path_equals_general_path(gl, perspective, depth, blend, flat,
                                                    width):
    """Smooth lines with only coverage, a GL_LESS depth test and the over-blend or a plain
    write take antialias.fused_line_span; the general fragment path (forced by an alpha
    test that passes everything) must give the same bytes, alpha included."""
    args = (perspective, depth, blend, flat, width)
    fast, general = _fast_and_general(
        gl, lambda: _smooth_lines(gl, np.random.default_rng(11), *args))
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 100      # many colours drawn
    assert np.array_equal(fast, general)


def _fogged_triangles(gl, rng, perspective, depth, blend, flat, fog_mode, prim):
    gl.glClearColor(0.2, 0.3, 0.1, 0.7)
    _fused_state(gl, perspective, depth, blend, flat)
    if fog_mode is None:
        gl.glDisable(gl.GL_FOG)
    else:
        gl.glEnable(gl.GL_FOG)
        gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
        gl.glFogf(gl.GL_FOG_START, 2.0 if fog_mode == "GL_LINEAR" else 2.5)
        gl.glFogf(gl.GL_FOG_END, 8.5 if fog_mode == "GL_LINEAR" else 2.5)
        gl.glFogfv(gl.GL_FOG_COLOR, (0.8, 0.4, 0.6, 1.0))
    mode = getattr(gl, prim)
    n = 60 if prim == "GL_TRIANGLES" else 150
    per = 3 if prim == "GL_TRIANGLES" else 2
    pos = np.c_[rng.uniform(-3, 3, (n * per, 2)), rng.uniform(-9, -1.5, (n * per, 1))]
    col = rng.uniform(0, 1, (n * per, 4))
    gl.glBegin(mode)
    for p, c in zip(pos, col):
        gl.glColor4f(*c)
        gl.glVertex3f(*p)
    gl.glEnd()
    gl.glDisable(gl.GL_FOG)
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


@pytest.mark.parametrize("perspective", [False, True])
@pytest.mark.parametrize("depth,blend", [(True, True), (False, True), (True, False)])
@pytest.mark.parametrize("flat", [False, True])
@pytest.mark.parametrize("fog_mode,prim", [("GL_LINEAR", "GL_TRIANGLES"),
                                           ("GL_LINEAR", "GL_LINES"),
                                           ("GL_LINEAR_EMPTY", "GL_TRIANGLES"),
                                           (None, "GL_TRIANGLES")])
def test_fog_blend_fused_path_equals_general_path(gl, perspective, depth, blend, flat,
                                                  fog_mode, prim):
    """Triangles and thin lines with linear fog (GL_LINEAR_EMPTY: start = end) and/or the
    over-blend (and a GL_LESS depth test or none) take the rasterizer's fused loop
    (fragment.fog_blend_path); the general fragment path must give the same bytes, alpha
    included."""
    args = (perspective, depth, blend, flat, fog_mode, prim)
    fast, general = _fast_and_general(
        gl, lambda: _fogged_triangles(gl, np.random.default_rng(5), *args))
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 15       # many colours drawn
    assert np.array_equal(fast, general)


def _screen_parallel_triangles(gl, rng, perspective, blend, fog, depth=True):
    """Flat triangles each at one eye depth (faces parallel to the screen: the span's depth,
    and under fog its fog coordinate, are constant), several sharing a depth (GL_LESS ties)."""
    gl.glClearColor(0.2, 0.3, 0.1, 0.7)
    _fused_state(gl, perspective, depth, blend, True)
    (gl.glEnable if fog else gl.glDisable)(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 2.0)
    gl.glFogf(gl.GL_FOG_END, 8.5)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.8, 0.4, 0.6, 1.0))
    n = 60
    depths = rng.choice(np.linspace(-9, -1.5, 12), n)
    gl.glBegin(gl.GL_TRIANGLES)
    for k in range(n):
        gl.glColor4f(*rng.uniform(0, 1, 4))
        for p in rng.uniform(-3, 3, (3, 2)):
            gl.glVertex3f(p[0], p[1], depths[k])
    gl.glEnd()
    gl.glDisable(gl.GL_FOG)
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


@pytest.mark.parametrize("perspective", [False, True])
@pytest.mark.parametrize("blend,fog", [(False, False), (True, False), (False, True),
                                       (True, True)])
def test_screen_parallel_faces_equal_general_path(gl, perspective, blend, fog):
    """Faces parallel to the screen take the fused loops' constant-depth variants (the plain
    flat fill, and the fog/blend loop); the general fragment path gives the same bytes."""
    fast, general = _fast_and_general(
        gl, lambda: _screen_parallel_triangles(gl, np.random.default_rng(3), perspective,
                                               blend, fog))
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 8        # many colours drawn
    assert np.array_equal(fast, general)


@pytest.mark.parametrize("depth,alpha", [(False, True), (True, False), (False, False)])
def test_screen_parallel_blend_variants_equal_general_path(gl, depth, alpha):
    """The blended screen-parallel loop's variants for the depth test off and for a
    framebuffer without alpha bits give the general path's bytes; without alpha bits the
    stored alpha is 255 (what blending with GL_DST_ALPHA and copies read back as 1)."""
    import softgl
    ctx = softgl.offscreen(64, 64, double=False, alpha=alpha)
    stored = []

    def draw():
        image = _screen_parallel_triangles(gl, np.random.default_rng(4), False, True, True,
                                           depth)
        stored.append(ctx.framebuffer.colors[..., 3].copy())
        return image
    fast, general = _fast_and_general(gl, draw)
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 6
    assert (fast[..., 3] == 255).all() != alpha
    assert np.array_equal(fast, general)
    assert np.array_equal(stored[0], stored[1])


def _faces_tilted_in_y(gl, rng, blend):
    """Flat quads whose eye depth changes with y only (orthographic): under linear fog each
    span has one colour, which changes from row to row."""
    gl.glClearColor(0.2, 0.3, 0.1, 0.7)
    _fused_state(gl, False, True, blend, True)
    gl.glEnable(gl.GL_FOG)
    gl.glFogi(gl.GL_FOG_MODE, gl.GL_LINEAR)
    gl.glFogf(gl.GL_FOG_START, 1.0)
    gl.glFogf(gl.GL_FOG_END, 10.0)
    gl.glFogfv(gl.GL_FOG_COLOR, (0.8, 0.4, 0.6, 1.0))
    gl.glBegin(gl.GL_QUADS)
    for k in range(12):
        gl.glColor4f(*rng.uniform(0, 1, 4))
        x0, x1 = np.sort(rng.uniform(-1, 1, 2))
        y0, y1 = np.sort(rng.uniform(-1, 1, 2))
        z0, z1 = rng.uniform(-9, -1.5, 2)
        for x, y, z in ((x0, y0, z0), (x1, y0, z0), (x1, y1, z1), (x0, y1, z1)):
            gl.glVertex3f(x, y, z)
    gl.glEnd()
    gl.glDisable(gl.GL_FOG)
    data = gl.glReadPixels(0, 0, 64, 64, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(64, 64, 4).copy()


@pytest.mark.parametrize("blend", [False, True])
def test_faces_fogged_along_y_equal_general_path(gl, blend):
    """A span-wise constant fogged colour (the fused loop's per-span variant) gives the
    general path's bytes."""
    fast, general = _fast_and_general(
        gl, lambda: _faces_tilted_in_y(gl, np.random.default_rng(6), blend))
    assert len(np.unique(fast.reshape(-1, 4), axis=0)) > 40      # fog shades rows apart
    assert np.array_equal(fast, general)
