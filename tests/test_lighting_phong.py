"""Per-fragment Phong shading (softgl extension): the lighting equation at every pixel.

The pixels are compared with the equation evaluated by hand (NumPy, float64) at the
pixel centre, from the linearly interpolated eye position and normal, renormalised --
which is what Phong shading is (§5.3.2) -- and with Gouraud shading where the two must
agree.
"""
import numpy as np
import pytest

import softgl
from softgl.GL import *
from softgl.GLU import *

SIZE = 32


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


@pytest.fixture(autouse=True)
def context():
    ctx = softgl.offscreen(SIZE, SIZE)
    glMatrixMode(GL_PROJECTION)
    glOrtho(-1, 1, -1, 1, -10, 10)
    glMatrixMode(GL_MODELVIEW)
    glEnable(GL_LIGHTING)
    glEnable(GL_LIGHT0)
    glEnable(GL_NORMALIZE)                # Phong shading renormalises anyway
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, [0, 0, 0, 1])
    return ctx


def pixels():
    data = glReadPixels(0, 0, SIZE, SIZE, GL_RGB, GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).reshape(SIZE, SIZE, 3).astype(int)


def centres():
    """Eye (x, y) of every pixel centre, rows bottom-up as glReadPixels returns them."""
    c = (np.arange(SIZE) + 0.5) / SIZE * 2 - 1
    return np.meshgrid(c, c)


def bent_quad(z=0.0, bend=0.5):
    """The square [-1, 1]^2 at depth z with normals (bend x, bend y, 1) at the corners:
    linear in x and y, so any triangulation interpolates them exactly."""
    glBegin(GL_QUADS)
    for x, y in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        glNormal3f(bend * x, bend * y, 1.0)
        glVertex3f(x, y, z)
    glEnd()


def draw(scene, phong, reflection="blinn"):
    softgl.set_phong_shading(phong, reflection)
    glClear(GL_COLOR_BUFFER_BIT)
    scene()
    return pixels()


def specular_setup(shininess=30.0):
    glLightfv(GL_LIGHT0, GL_DIFFUSE, [0.4, 0.4, 0.4, 1])
    glLightfv(GL_LIGHT0, GL_SPECULAR, [1, 1, 1, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, [0, 0, 0, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, [0.5, 0.5, 0.5, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, [0.6, 0.6, 0.6, 1])
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess)


def expected_pixels(light, reflection="blinn", shininess=30.0, bend=0.5, local=False):
    """The equation at every pixel centre of bent_quad() (z = 0), as 8-bit values."""
    x, y = centres()
    p = np.stack([x, y, np.zeros_like(x)], -1)
    n = unit(np.stack([bend * x, bend * y, np.ones_like(x)], -1))
    light = np.asarray(light, float)
    to_light = unit(light[:3] - p) if light[3] else np.broadcast_to(unit(light[:3]), p.shape)
    to_eye = unit(-p) if local else np.broadcast_to([0.0, 0.0, 1.0], p.shape)
    nl = (n * to_light).sum(-1)
    if reflection == "blinn":
        cosine = (n * unit(to_light + to_eye)).sum(-1)
    else:
        r = 2 * nl[..., None] * n - to_light
        cosine = (r * to_eye).sum(-1)
    spec = np.where(nl > 0, np.maximum(cosine, 0) ** shininess, 0.0)
    value = 0.4 * 0.5 * np.maximum(nl, 0) + 0.6 * spec
    return np.clip(value, 0, 1) * 255


@pytest.mark.parametrize("light, local", [([0.3, 0.2, 1.0, 0.0], False),
                                          ([0.4, -0.3, 1.5, 1.0], False),
                                          ([-0.2, 0.5, 2.0, 1.0], True)])
def test_every_pixel_is_the_equation_at_its_centre(light, local):
    specular_setup()
    glLightfv(GL_LIGHT0, GL_POSITION, light)
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, local)
    got = draw(bent_quad, True)[..., 0]
    want = expected_pixels(light, local=local)
    assert np.abs(got - want).max() <= 1.5


def test_phong_reflection_model():
    specular_setup(12.0)
    light = [0.5, 0.3, 1.0, 0.0]
    glLightfv(GL_LIGHT0, GL_POSITION, light)
    got = draw(bent_quad, True, "phong")[..., 0]
    want = expected_pixels(light, "phong", 12.0)
    assert np.abs(got - want).max() <= 1.5
    # (R.V)^s and (n.h)^s are different functions: the highlight is narrower
    blinn = draw(bent_quad, True, "blinn")[..., 0]
    assert (blinn >= got - 1).all() and (blinn - got).max() > 20


def test_gouraud_misses_a_highlight_inside_a_triangle():
    specular_setup(60.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    gouraud = draw(bent_quad, False)[..., 0]
    phong = draw(bent_quad, True)[..., 0]
    # the highlight (0.4 * 0.5 + 0.6 = 0.8 at its peak) sits at the centre, where no
    # vertex is: only Phong shading shows it
    assert phong.max() >= 195 and gouraud.max() < 60
    assert phong[SIZE // 2, SIZE // 2] >= 195


def test_phong_equals_gouraud_where_the_light_is_constant():
    """A flat quad under a directional light, infinite viewer: every term is constant."""
    specular_setup(8.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.3, 0.4, 1.0, 0.0])

    def flat():
        bent_quad(bend=0.0)

    assert np.array_equal(draw(flat, False), draw(flat, True))


def test_color_material_uses_the_interpolated_colour():
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])
    glColorMaterial(GL_FRONT, GL_DIFFUSE)
    glEnable(GL_COLOR_MATERIAL)

    def quad():
        glBegin(GL_QUADS)
        glNormal3f(0, 0, 1)
        for (x, y), c in zip(((-1, -1), (1, -1), (1, 1), (-1, 1)),
                             ((1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0))):
            glColor3f(*c)
            glVertex2f(x, y)
        glEnd()

    # lighting is linear in the diffuse colour here, so both shadings agree
    assert np.abs(draw(quad, True) - draw(quad, False)).max() <= 1


def test_two_sided_phong_uses_the_back_material():
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])
    glMaterialfv(GL_FRONT, GL_DIFFUSE, [1, 0, 0, 1])
    glMaterialfv(GL_BACK, GL_DIFFUSE, [0, 0, 1, 1])
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, [0, 0, 0, 1])

    def back_facing():
        glBegin(GL_TRIANGLES)
        glNormal3f(0, 0, -1)                 # the front faces away; the back faces the light
        for x, y in ((-1, -1), (-1, 1), (1, -1)):
            glVertex2f(x, y)
        glEnd()

    got = draw(back_facing, True)
    assert list(got[4, 4]) == [0, 0, 255]
    assert np.array_equal(got, draw(back_facing, False))


def test_separate_specular_in_phong_mode_is_added_after_texturing():
    specular_setup(1.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0, 0, 1, 0])
    glLightModeli(GL_LIGHT_MODEL_COLOR_CONTROL, GL_SEPARATE_SPECULAR_COLOR)
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 1, 1, 0, GL_RGB, GL_UNSIGNED_BYTE, b"\0\0\0\0")
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST)
    glEnable(GL_TEXTURE_2D)

    def quad():
        glTexCoord2f(0, 0)
        bent_quad(bend=0.0)

    got = draw(quad, True)
    assert (got[..., 0] == 153).all()                 # 0.6 * 1 * (n.h)^1, after the texture


def test_switches():
    assert not glIsEnabled(SOFTGL_PHONG_SHADING)
    glEnable(SOFTGL_PHONG_SHADING)
    assert glIsEnabled(SOFTGL_PHONG_SHADING)
    glPushAttrib(GL_LIGHTING_BIT)
    softgl.set_phong_shading(False)
    assert not glIsEnabled(SOFTGL_PHONG_SHADING)
    glPopAttrib()
    assert glIsEnabled(SOFTGL_PHONG_SHADING)
    glDisable(SOFTGL_PHONG_SHADING)
    assert not glIsEnabled(SOFTGL_PHONG_SHADING)
    with pytest.raises(ValueError):
        softgl.set_phong_shading(True, reflection="torrance")


def test_flat_shading_and_unlit_drawing_are_unaffected():
    specular_setup(60.0)
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    glShadeModel(GL_FLAT)
    assert np.array_equal(draw(bent_quad, True), draw(bent_quad, False))
    glShadeModel(GL_SMOOTH)
    glDisable(GL_LIGHTING)
    glColor3f(0.2, 0.4, 0.6)
    assert np.array_equal(draw(bent_quad, True), draw(bent_quad, False))


def test_feedback_reports_per_vertex_colours_in_phong_mode():
    specular_setup()
    glLightfv(GL_LIGHT0, GL_POSITION, [0.3, 0.2, 1.0, 0.0])

    def fed_back(phong):
        softgl.set_phong_shading(phong)
        glFeedbackBuffer(100, GL_3D_COLOR)
        glRenderMode(GL_FEEDBACK)
        bent_quad()
        return [v.color for r in glRenderMode(GL_RENDER) for v in r[2:]]

    assert fed_back(True) == fed_back(False)


def test_lines_and_points_are_lit_per_fragment():
    specular_setup()
    glLightfv(GL_LIGHT0, GL_POSITION, [0.0, 0.0, 1.0, 0.0])
    glPointSize(3.0)

    def primitives():
        glBegin(GL_LINES)
        glNormal3f(-0.5, 0, 1)
        glVertex2f(-1, 0)
        glNormal3f(0.5, 0, 1)
        glVertex2f(1, 0)
        glEnd()
        glBegin(GL_POINTS)
        glNormal3f(0, 0, 1)
        glVertex2f(0.5, 0.5)
        glEnd()

    gouraud, phong = draw(primitives, False), draw(primitives, True)
    row = SIZE // 2
    # the line's middle faces the light head-on only in between its vertices
    assert phong[row - 1:row + 1, SIZE // 2 - 1:SIZE // 2 + 1, 0].max() >= 200
    assert gouraud[row - 1:row + 1, :, 0].max() < 150
    # a point has one normal: both shadings agree
    assert np.array_equal(phong[row + 6:row + 10, 22:26], gouraud[row + 6:row + 10, 22:26])
