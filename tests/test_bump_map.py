"""Bump mapping (softgl extension, engine/bump.py) against the lighting equation.

A quad in the plane z = 0 seen orthographically, with texture coordinates spanning it
once: O_s and O_t are the quad's edges in eye space.  A height ramp T = g s along s
(scale included) tilts the true normal of the displaced surface z = g s(x) to
(-g ds/dx, 0, 1); with a directional light of direction l, diffuse material and light 1
and no ambient term the colour is max(0, n'.l) / |n'|, computed here by hand.
"""
import math

import numpy as np
import pytest

import softgl
from softgl.GL import *
from softgl.GLU import *

W = H = 32


def setup_scene(light):
    softgl.offscreen(W, H)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    glOrtho(-1, 1, -1, 1, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, list(light) + [0.0])
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, [0, 0, 0, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, [1, 1, 1, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0, 0, 0, 1])


def quad(texcoord=lambda x, y: ((x + 1) / 2, (y + 1) / 2)):
    glBegin(GL_QUADS)
    glNormal3f(0, 0, 1)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glTexCoord2f(*texcoord(x, y))
        glVertex2f(x, y)
    glEnd()


def red():
    rgb = np.frombuffer(glReadPixels(0, 0, W, H, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)
    return rgb.reshape(H, W, 3)[:, :, 0].astype(np.float64)


def diffuse(normal, light):
    n = np.asarray(normal, float) / np.linalg.norm(normal)
    l = np.asarray(light, float) / np.linalg.norm(light)
    return 255.0 * max(0.0, float(n @ l))


def ramp(width, rows=4):
    return np.tile(np.arange(width) / (width - 1.0), (rows, 1))


TILT = math.radians(30.0)


@pytest.mark.parametrize("light", [(1.0, 0.0, 1.0), (-1.0, 0.0, 1.0), (0.0, 1.0, 1.0)])
def test_linear_ramp_tilts_normal(light):
    # heights i / (w - 1) over texels of width 1/w in s: slope w / (w - 1) per unit s;
    # s = (x + 1) / 2, so dT/dx = scale * slope / 2 = tan(TILT)
    w = 64
    scale = 2.0 * math.tan(TILT) * (w - 1) / w
    setup_scene(light)
    softgl.set_bump_map(ramp(w), scale=scale, wrap="clamp")
    quad()
    expected = diffuse((-math.sin(TILT), 0.0, math.cos(TILT)), light)
    img = red()
    assert np.abs(img - expected).max() <= 1.0, (expected, np.unique(img))


def test_texture_object_as_height_source():
    # a 256-texel luminance ramp: texel i holds i / 255, slope 256 / 255 per unit s,
    # clamped at the edges (GL_CLAMP_TO_EDGE)
    light = (1.0, 0.0, 1.0)
    setup_scene(light)
    tex = glGenTextures(1)
    glBindTexture(GL_TEXTURE_2D, tex)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    texels = np.tile(np.arange(256, dtype=np.uint8), (2, 1))
    glTexImage2D(GL_TEXTURE_2D, 0, GL_LUMINANCE, 256, 2, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE,
                 texels)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE)
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)
    scale = 2.0 * math.tan(TILT) * 255.0 / 256.0
    softgl.set_bump_map(int(tex), scale=scale)
    quad()
    expected = diffuse((-math.sin(TILT), 0.0, math.cos(TILT)), light)
    assert np.abs(red() - expected).max() <= 1.0


def test_rotated_and_mirrored_parameterisations():
    # s runs up the quad (s = (y + 1) / 2), t runs right to left: the ramp in s must tilt
    # the normal towards -y whichever way t runs (sigma = (O_s x O_t) . n takes the sign)
    w = 64
    scale = 2.0 * math.tan(TILT) * (w - 1) / w
    expected = {(0.0, 1.0, 1.0): diffuse((0.0, -math.sin(TILT), math.cos(TILT)), (0, 1, 1)),
                (0.0, -1.0, 1.0): diffuse((0.0, -math.sin(TILT), math.cos(TILT)), (0, -1, 1))}
    for light, value in expected.items():
        for tsign in (1.0, -1.0):
            setup_scene(light)
            softgl.set_bump_map(ramp(w), scale=scale, wrap="clamp")
            quad(lambda x, y: ((y + 1) / 2, tsign * (1 - x) / 2))
            assert np.abs(red() - value).max() <= 1.0, (light, tsign)


def test_ramp_along_t_and_back_faces():
    # a ramp in t (rows) tilts the normal towards -y; on a back face (two-sided
    # lighting, the quad wound clockwise) the sheet is displaced along its own normal
    w = 64
    scale = 2.0 * math.tan(TILT) * (w - 1) / w
    light = (0.0, -1.0, 1.0)
    setup_scene(light)
    softgl.set_bump_map(ramp(w, rows=w).T.copy(), scale=scale, wrap="clamp")
    quad()
    front = red()
    assert np.abs(front - diffuse((0.0, -math.sin(TILT), math.cos(TILT)), light)).max() <= 1.0
    setup_scene(light)
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    softgl.set_bump_map(ramp(w, rows=w).T.copy(), scale=scale, wrap="clamp")
    glBegin(GL_QUADS)
    glNormal3f(0, 0, -1)                   # the sheet faces -z; we look at its back
    for x, y in ((-1, -1), (-1, 1), (1, 1), (1, -1)):
        glTexCoord2f((x + 1) / 2, (y + 1) / 2)
        glVertex2f(x, y)
    glEnd()
    # displaced along its normal -z the sheet is z = -tan(TILT) (y + 1): its side facing
    # us has the normal (0, sin, cos)
    assert np.abs(red() - diffuse((0.0, math.sin(TILT), math.cos(TILT)), light)).max() <= 1.0


def sphere_image(bump, watch=None):
    softgl.offscreen(48, 48)
    if watch is not None:
        import softgl.inspect as inspect
        inspect.watch_pixel(*watch)
    glClearColor(0, 0, 0, 1)
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT)
    glEnable(GL_DEPTH_TEST)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(40, 1, 1, 10)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    gluLookAt(0, 0.5, 4, 0, 0, 0, 0, 1, 0)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glLightfv(GL_LIGHT0, GL_POSITION, [2, 3, 4, 1])
    glMaterialfv(GL_FRONT, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialf(GL_FRONT, GL_SHININESS, 30)
    if bump is None:
        softgl.set_phong_shading(True)
    else:
        softgl.set_bump_map(bump, scale=0.05)
    q = gluNewQuadric()
    gluQuadricTexture(q, GL_TRUE)
    gluSphere(q, 1.0, 24, 12)
    return np.frombuffer(glReadPixels(0, 0, 48, 48, GL_RGB, GL_UNSIGNED_BYTE), np.uint8)


def test_flat_height_map_gives_the_unbumped_image_exactly():
    phong = sphere_image(None)
    assert phong.max() > 100
    for level in (0.0, 0.7):
        assert np.array_equal(sphere_image(np.full((8, 16), level)), phong)
    rough = sphere_image(np.random.default_rng(1).uniform(0, 1, (16, 32)))
    assert not np.array_equal(rough, phong)


def test_switching_off_and_errors():
    setup_scene((1.0, 0.0, 1.0))
    softgl.set_bump_map(ramp(16), scale=1.0)
    softgl.set_bump_map(None)
    quad()                                      # lit per vertex again: n = (0, 0, 1)
    assert np.abs(red() - diffuse((0, 0, 1), (1, 0, 1))).max() <= 1.0
    for bad in (dict(source=np.zeros(4)), dict(source=np.zeros((0, 3))),
                dict(source=[["a"]]), dict(source=np.zeros((2, 2)), scale=float("nan")),
                dict(source=np.zeros((2, 2)), wrap="mirror"),
                dict(source=np.zeros((2, 2)), unit=99), dict(source=12345)):
        with pytest.raises(ValueError):
            softgl.set_bump_map(**bad)


def test_hostile_values_do_not_crash():
    setup_scene((1.0, 0.0, 1.0))
    h = ramp(8)
    h[1, 2] = np.nan
    h[2, 3] = np.inf
    h[3, 4] = 1e300
    softgl.set_bump_map(h, scale=1e30)
    quad()
    quad(lambda x, y: (np.nan if x > 0 else 0.5, 1e30 * y))
    glBegin(GL_TRIANGLES)                       # texture coordinates that span no plane
    for x, y in ((-1, -1), (1, -1), (0, 1)):
        glTexCoord2f(0.5, 0.5)
        glVertex2f(x, y)
    glEnd()
    glBegin(GL_LINES)
    glVertex2f(-1, 0)
    glVertex2f(1, 0.5)
    glEnd()
    img = red()
    assert np.isfinite(img).all()


def test_watched_pixel_leaves_bump_mapping_alone():
    # the inspector's records sit in fsf before the bump map's block
    import softgl.inspect as inspect
    rough = np.random.default_rng(2).uniform(0, 1, (16, 32))
    plain = sphere_image(rough)
    watched = sphere_image(rough, watch=(24, 24))
    assert len(inspect.fragments(current=True)) > 0
    assert np.array_equal(watched, plain)


def test_with_a_colour_texture_and_another_unit():
    # unit 0 modulates with a uniform grey texture; the bump map reads unit 1's
    # coordinates (glMultiTexCoord), which run along s as in test_linear_ramp_tilts_normal
    light = (1.0, 0.0, 1.0)
    w = 64
    scale = 2.0 * math.tan(TILT) * (w - 1) / w
    setup_scene(light)
    glBindTexture(GL_TEXTURE_2D, glGenTextures(1))
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 2, 2, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 np.full((2, 2, 3), 128, np.uint8))
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE)
    softgl.set_bump_map(ramp(w), scale=scale, wrap="clamp", unit=1)
    glBegin(GL_QUADS)
    glNormal3f(0, 0, 1)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glMultiTexCoord2f(GL_TEXTURE0, 0.3, 0.9)      # unit 0: one grey texel everywhere
        glMultiTexCoord2f(GL_TEXTURE1, (x + 1) / 2, (y + 1) / 2)
        glVertex2f(x, y)
    glEnd()
    lit = diffuse((-math.sin(TILT), 0.0, math.cos(TILT)), light) / 255.0
    assert np.abs(red() - 255.0 * lit * (128 / 255.0)).max() <= 1.0


def test_tilted_plane_in_perspective():
    # the ramp quad turned 50 degrees about y and seen in perspective: s is no longer
    # affine in window space, yet every fragment must get the same tilted normal
    # R_y(50) (-sin T, 0, cos T), i.e. one colour all over
    light = (-0.5, 0.2, 1.0)
    w = 64
    scale = 2.0 * math.tan(TILT) * (w - 1) / w
    setup_scene(light)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPerspective(60, 1, 0.5, 10)
    glMatrixMode(GL_MODELVIEW)
    glTranslatef(0, 0, -2.2)
    glRotatef(50, 0, 1, 0)
    softgl.set_bump_map(ramp(w), scale=scale, wrap="clamp")
    quad()
    a = math.radians(50)
    nx, nz = -math.sin(TILT), math.cos(TILT)
    expected = diffuse((nx * math.cos(a) + nz * math.sin(a), 0.0,
                        -nx * math.sin(a) + nz * math.cos(a)), light)
    img = red()
    covered = img > 0
    assert covered.sum() > 200
    assert np.abs(img[covered] - expected).max() <= 1.0, (expected, np.unique(img[covered]))
