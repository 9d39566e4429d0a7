"""Texture state around the images: display lists capture glTexImage data at compile time
(§5.4), glPushAttrib(GL_TEXTURE_BIT / GL_ENABLE_BIT) restores bindings, environment,
texgen and enables (§6.1.14, Table 6.x), level and object queries, proxy targets
(§3.8.1: a proxy that cannot be supported reports all-zero level parameters) and
texture object deletion unbinding.
"""
import numpy as np

from conftest import pixel_ortho

N = 64


def centre(gl):
    data = gl.glReadPixels(N // 2, N // 2, 1, 1, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE)
    return np.frombuffer(data, np.uint8).astype(int)


def draw(gl):
    pixel_ortho(gl)
    gl.glColor4f(1, 1, 1, 1)
    gl.glBegin(gl.GL_QUADS)
    for x, y in ((0, 0), (N, 0), (N, N), (0, N)):
        gl.glTexCoord2f(x / N, y / N)
        gl.glVertex2f(x, y)
    gl.glEnd()


def test_display_list_captures_texel_data_at_compile_time(gl):
    name = gl.glGenTextures(1)
    data = np.array([10, 20, 30, 40] * 4, np.uint8)
    lst = gl.glGenLists(1)
    gl.glNewList(lst, gl.GL_COMPILE)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glTexImage2D(gl.GL_TEXTURE_2D, 0, gl.GL_RGBA, 2, 2, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, data)
    gl.glTexParameteri(gl.GL_TEXTURE_2D, gl.GL_TEXTURE_MIN_FILTER, gl.GL_NEAREST)
    gl.glEndList()
    assert not gl.glIsTexture(name)                   # GL_COMPILE executed nothing
    data[:] = 99                                       # the client array changes afterwards
    gl.glCallList(lst)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_REPLACE)
    gl.glEnable(gl.GL_TEXTURE_2D)
    draw(gl)
    assert centre(gl).tolist() == [10, 20, 30, 40]
    assert gl.glGetError() == gl.GL_NO_ERROR


def test_push_attrib_texture_bit_restores_bindings_env_and_texgen(gl):
    a, b = gl.glGenTextures(2)
    gl.glBindTexture(gl.GL_TEXTURE_2D, a)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_DECAL)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0.25, 0.5, 0.75, 1.0))
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_OBJECT_LINEAR)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (1.0, 2.0, 3.0, 4.0))
    gl.glPushAttrib(gl.GL_TEXTURE_BIT)
    gl.glBindTexture(gl.GL_TEXTURE_2D, b)
    gl.glTexEnvi(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE, gl.GL_ADD)
    gl.glTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR, (0, 0, 0, 0))
    gl.glTexGeni(gl.GL_S, gl.GL_TEXTURE_GEN_MODE, gl.GL_SPHERE_MAP)
    gl.glTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE, (0.0, 0.0, 0.0, 0.0))
    gl.glEnable(gl.GL_TEXTURE_2D)
    gl.glPopAttrib()
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == a
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_DECAL
    assert np.allclose(gl.glGetTexEnvfv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_COLOR),
                       (0.25, 0.5, 0.75, 1.0))
    assert gl.glGetTexGeniv(gl.GL_S, gl.GL_TEXTURE_GEN_MODE) == gl.GL_OBJECT_LINEAR
    assert np.allclose(gl.glGetTexGenfv(gl.GL_S, gl.GL_OBJECT_PLANE), (1, 2, 3, 4))
    assert not gl.glIsEnabled(gl.GL_TEXTURE_2D)      # the enables are in TEXTURE_BIT too


def test_push_attrib_enable_bit_restores_texture_enables_per_unit(gl):
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glEnable(gl.GL_TEXTURE_3D)
    gl.glEnable(gl.GL_TEXTURE_GEN_T)
    gl.glPushAttrib(gl.GL_ENABLE_BIT)
    gl.glDisable(gl.GL_TEXTURE_3D)
    gl.glDisable(gl.GL_TEXTURE_GEN_T)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glEnable(gl.GL_TEXTURE_1D)
    gl.glPopAttrib()
    assert not gl.glIsEnabled(gl.GL_TEXTURE_1D)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    assert gl.glIsEnabled(gl.GL_TEXTURE_3D) and gl.glIsEnabled(gl.GL_TEXTURE_GEN_T)


def test_defaults_and_level_queries(gl):
    """Table 6.17-6.19 defaults; level parameters of a bordered RGB level."""
    gl.glBindTexture(gl.GL_TEXTURE_2D, gl.glGenTextures(1))
    P = gl.GL_TEXTURE_2D
    assert gl.glGetTexParameteriv(P, gl.GL_TEXTURE_MIN_FILTER) == gl.GL_NEAREST_MIPMAP_LINEAR
    assert gl.glGetTexParameteriv(P, gl.GL_TEXTURE_MAG_FILTER) == gl.GL_LINEAR
    for p in (gl.GL_TEXTURE_WRAP_S, gl.GL_TEXTURE_WRAP_T, gl.GL_TEXTURE_WRAP_R):
        assert gl.glGetTexParameteriv(P, p) == gl.GL_REPEAT
    assert gl.glGetTexParameteriv(P, gl.GL_TEXTURE_BASE_LEVEL) == 0
    assert gl.glGetTexParameteriv(P, gl.GL_TEXTURE_MAX_LEVEL) == 1000
    assert gl.glGetTexParameterfv(P, gl.GL_TEXTURE_MIN_LOD) == -1000
    assert gl.glGetTexParameterfv(P, gl.GL_TEXTURE_MAX_LOD) == 1000
    assert np.allclose(gl.glGetTexParameterfv(P, gl.GL_TEXTURE_BORDER_COLOR), 0)
    assert gl.glGetTexEnviv(gl.GL_TEXTURE_ENV, gl.GL_TEXTURE_ENV_MODE) == gl.GL_MODULATE
    gl.glPixelStorei(gl.GL_UNPACK_ALIGNMENT, 1)
    gl.glTexImage2D(P, 0, gl.GL_RGB8, 6, 4, 1, gl.GL_RGB, gl.GL_UNSIGNED_BYTE,
                    np.zeros(6 * 4 * 3, np.uint8))
    q = {name: gl.glGetTexLevelParameteriv(P, 0, getattr(gl, "GL_TEXTURE_" + name))
         for name in ("WIDTH", "HEIGHT", "BORDER", "INTERNAL_FORMAT", "RED_SIZE", "ALPHA_SIZE")}
    assert q == {"WIDTH": 6, "HEIGHT": 4, "BORDER": 1, "INTERNAL_FORMAT": gl.GL_RGB8,
                 "RED_SIZE": 8, "ALPHA_SIZE": 0}
    assert gl.glGetTexLevelParameteriv(P, 1, gl.GL_TEXTURE_WIDTH) == 0     # undefined level


def test_proxy_texture_reports_support(gl):
    big = int(gl.glGetIntegerv(gl.GL_MAX_TEXTURE_SIZE))
    PX = gl.GL_PROXY_TEXTURE_2D
    gl.glTexImage2D(PX, 0, gl.GL_RGBA, 64, 32, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert gl.glGetTexLevelParameteriv(PX, 0, gl.GL_TEXTURE_WIDTH) == 64
    assert gl.glGetTexLevelParameteriv(PX, 0, gl.GL_TEXTURE_HEIGHT) == 32
    gl.glTexImage2D(PX, 0, gl.GL_RGBA, 2 * big, 1, 0, gl.GL_RGBA, gl.GL_UNSIGNED_BYTE, None)
    assert gl.glGetError() == gl.GL_NO_ERROR               # no error for a proxy (Mesa 22 too)
    assert gl.glGetTexLevelParameteriv(PX, 0, gl.GL_TEXTURE_WIDTH) == 0
    assert gl.glGetTexLevelParameteriv(PX, 0, gl.GL_TEXTURE_INTERNAL_FORMAT) == 0


def test_deleting_a_bound_texture_reverts_to_the_default(gl):
    name = gl.glGenTextures(1)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    gl.glBindTexture(gl.GL_TEXTURE_2D, name)
    gl.glActiveTexture(gl.GL_TEXTURE0)
    gl.glDeleteTextures([name])
    assert not gl.glIsTexture(name)
    gl.glActiveTexture(gl.GL_TEXTURE1)
    assert gl.glGetIntegerv(gl.GL_TEXTURE_BINDING_2D) == 0
