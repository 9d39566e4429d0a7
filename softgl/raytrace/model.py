"""Scene model built by the parser: cameras, lights, textures and objects as Python objects.

Transforms are 4x4 matrices in column-vector convention (``p_world = M @ p_object``).
Objects carry their accumulated object-to-world transform; textures carry their own
pattern-to-world transform, so a texture declared before a transform moves with the
object and one declared after it does not, as in POV-Ray.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

import numpy as np

IDENTITY = np.eye(4)


def translate_matrix(v) -> np.ndarray:
    m = np.eye(4)
    m[:3, 3] = v[:3]
    return m


def scale_matrix(v) -> np.ndarray:
    return np.diag([v[0], v[1], v[2], 1.0])


def rotate_matrix(v) -> np.ndarray:
    """POV-Ray's rotate <a, b, c>: about x by a degrees, then y by b, then z by c."""
    m = np.eye(4)
    for axis, angle in enumerate(v[:3]):
        if angle == 0.0:
            continue
        a = math.radians(angle)
        c, s = math.cos(a), math.sin(a)
        r = np.eye(4)
        i, j = [(1, 2), (2, 0), (0, 1)][axis]
        r[i, i] = c
        r[i, j] = -s
        r[j, i] = s
        r[j, j] = c
        m = r @ m
    return m


def pov_matrix(values) -> np.ndarray:
    """POV-Ray's ``matrix <m00, m01, m02, m10, ..., m32>`` (row vectors times the 4x3 matrix)."""
    v = np.asarray(values, dtype=float).reshape(4, 3)
    m = np.eye(4)
    m[:3, :3] = v[:3, :].T
    m[:3, 3] = v[3, :]
    return m


def transform_point(m, p):
    return m[:3, :3] @ np.asarray(p, float) + m[:3, 3]


def transform_direction(m, d):
    return m[:3, :3] @ np.asarray(d, float)


def transform_normal(m, n):
    """Normal transformed by the inverse transpose of ``m`` (normalized)."""
    r = np.linalg.inv(m[:3, :3]).T @ np.asarray(n, float)
    length = np.linalg.norm(r)
    return r / length if length > 0 else r


BLACK5 = (0.0, 0.0, 0.0, 0.0, 0.0)


@dataclass
class Pigment:
    kind: str = "solid"           # solid, checker, gradient, wood, image_map
    color: tuple = BLACK5         # rgbft for solid
    colors: tuple = ()            # checker: two rgbft colours
    color_map: list = field(default_factory=list)  # [(value, rgbft)] sorted by value
    vector: tuple = (0.0, 1.0, 0.0)  # gradient direction
    wave: str = "ramp"            # ramp, triangle, sine
    frequency: float = 1.0
    phase: float = 0.0
    image: np.ndarray | None = None   # (H, W, 5) float, linear rgbft
    image_once: bool = False
    image_interpolate: int = 0
    transform: np.ndarray = field(default_factory=lambda: IDENTITY.copy())

    def maybe_transparent(self) -> bool:
        cols = [self.color] + list(self.colors) + [c for _, c in self.color_map]
        if self.kind == "image_map":
            return self.image is not None and bool(np.any(self.image[..., 3:] > 0))
        return any(c[3] > 0 or c[4] > 0 for c in cols)


@dataclass
class Normal:
    kind: str = "bumps"           # bumps, dents, ripples, waves
    amount: float = 0.5
    frequency: float = 1.0
    phase: float = 0.0
    transform: np.ndarray = field(default_factory=lambda: IDENTITY.copy())


@dataclass
class Finish:
    ambient: tuple = (0.1, 0.1, 0.1)
    emission: tuple = (0.0, 0.0, 0.0)
    diffuse: float = 0.6
    brilliance: float = 1.0
    phong: float = 0.0
    phong_size: float = 40.0
    specular: float = 0.0
    roughness: float = 0.05
    reflection_min: tuple = (0.0, 0.0, 0.0)
    reflection_max: tuple = (0.0, 0.0, 0.0)
    reflection_falloff: float = 1.0
    reflection_fresnel: bool = False
    reflect_metallic: float = 0.0
    metallic: float = 0.0


@dataclass
class Interior:
    ior: float = 1.0
    dispersion: float = 1.0
    dispersion_samples: int = 7
    fade_distance: float = 0.0
    fade_power: float = 0.0
    fade_color: tuple = (0.0, 0.0, 0.0)


@dataclass
class Texture:
    pigment: Pigment = field(default_factory=Pigment)
    normal: Normal | None = None
    finish: Finish = field(default_factory=Finish)

    def transformed(self, m: np.ndarray) -> "Texture":
        t = copy.copy(self)
        t.pigment = copy.copy(self.pigment)
        t.pigment.transform = m @ self.pigment.transform
        if self.normal is not None:
            t.normal = copy.copy(self.normal)
            t.normal.transform = m @ self.normal.transform
        return t


class SceneObject:
    """Common part of primitives, meshes and CSG: texture, interior and flags."""

    def __init__(self):
        self.texture: Texture | None = None
        self.interior: Interior | None = None
        self.no_shadow = False
        self.inverse = False

    def apply_transform(self, m: np.ndarray):
        if self.texture is not None:
            self.texture = self.texture.transformed(m)

    def copy(self):
        return copy.deepcopy(self)


class Primitive(SceneObject):
    """A single analytic shape: kind in sphere, plane, box, cylinder, cone, torus, disc,
    triangle, smooth_triangle; ``params`` in object space, ``transform`` object-to-world."""

    def __init__(self, kind: str, params: dict):
        super().__init__()
        self.kind = kind
        self.params = params
        self.transform = IDENTITY.copy()
        self.open = False

    def apply_transform(self, m):
        super().apply_transform(m)
        self.transform = m @ self.transform


class Mesh(SceneObject):
    """Triangles in world space: vertices (n, 3, 3), optional vertex normals (n, 3, 3),
    and per-triangle texture indices into ``textures`` (-1: the mesh's texture)."""

    def __init__(self, vertices, normals, tex_index, textures):
        super().__init__()
        self.vertices = np.asarray(vertices, float).reshape(-1, 3, 3)
        self.normals = None if normals is None else np.asarray(normals, float).reshape(-1, 3, 3)
        self.tex_index = np.asarray(tex_index, np.int64)
        self.textures = list(textures)

    def apply_transform(self, m):
        super().apply_transform(m)
        v = self.vertices.reshape(-1, 3)
        self.vertices = (v @ m[:3, :3].T + m[:3, 3]).reshape(-1, 3, 3)
        if self.normals is not None:
            nm = np.linalg.inv(m[:3, :3]).T
            n = self.normals.reshape(-1, 3) @ nm.T
            n /= np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-300)
            self.normals = n.reshape(-1, 3, 3)
        self.textures = [t.transformed(m) for t in self.textures]


class CSG(SceneObject):
    """union, intersection, difference or merge of child objects."""

    def __init__(self, kind: str, children: list):
        super().__init__()
        self.kind = kind
        self.children = children

    def apply_transform(self, m):
        super().apply_transform(m)
        for c in self.children:
            c.apply_transform(m)


@dataclass
class Camera:
    kind: str = "perspective"
    location: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0]))
    direction: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    up: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))
    right: np.ndarray = field(default_factory=lambda: np.array([1.33, 0.0, 0.0]))
    sky: np.ndarray = field(default_factory=lambda: np.array([0.0, 1.0, 0.0]))
    aperture: float = 0.0
    blur_samples: int = 0
    focal_point: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 0.0]))
    focal_point_set: bool = False


@dataclass
class Light:
    position: np.ndarray
    color: tuple = (1.0, 1.0, 1.0)
    kind: str = "point"           # point, spotlight, parallel
    point_at: np.ndarray = field(default_factory=lambda: np.array([0.0, 0.0, 1.0]))
    radius: float = 30.0
    falloff: float = 45.0
    tightness: float = 0.0
    area: bool = False
    axis1: np.ndarray = field(default_factory=lambda: np.zeros(3))
    axis2: np.ndarray = field(default_factory=lambda: np.zeros(3))
    size1: int = 1
    size2: int = 1
    adaptive: int = 0
    jitter: bool = False
    circular: bool = False
    orient: bool = False
    shadowless: bool = False
    fade_distance: float = 0.0
    fade_power: float = 0.0


@dataclass
class GlobalSettings:
    assumed_gamma: float = 1.0
    max_trace_level: int = 5
    adc_bailout: float = 1.0 / 255.0
    ambient_light: tuple = (1.0, 1.0, 1.0)


@dataclass
class SceneDescription:
    """Everything a scene file declares, before flattening to arrays."""
    filename: str = "<scene>"
    camera: Camera = field(default_factory=Camera)
    lights: list = field(default_factory=list)
    objects: list = field(default_factory=list)
    background: tuple = (0.0, 0.0, 0.0)
    settings: GlobalSettings = field(default_factory=GlobalSettings)
    version: float = 3.7
    warnings: list = field(default_factory=list)
