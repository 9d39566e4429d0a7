"""Geometry and scene constants shared by the benchmark workloads (NumPy only, no GL).

The numbers define the workloads and are the same as in the Mesa baselines these
benchmarks are compared with: a torus (major radius 1, minor radius 0.4) around the z axis,
seen from (0, -3.2, 2.4), lit by one white directional light given in eye space.
"""
import math

import numpy as np

TORUS_BIG = (1000, 500)      # (rings around the axis, segments per ring): 1M triangles, 500k vertices
TORUS_SMALL = (250, 100)     # 50k triangles, 25k vertices
MAJOR_RADIUS = 1.0
MINOR_RADIUS = 0.4

FIELD_OF_VIEW = 40.0           # degrees, gluPerspective at 4:3
FIELD_OF_VIEW_SQUARE = 45.0    # at 512x512 (accum), so the torus stays inside the frame
NEAR, FAR = 1.0, 10.0
EYE_POINT = (0.0, -3.2, 2.4)
LOOK_AT = (0.0, 0.0, -0.15)
UP_VECTOR = (0.0, 0.0, 1.0)
SPIN_PER_FRAME = 1.0           # degrees about the torus axis, so no two frames are equal

LIGHT_DIRECTION = (0.5, 0.3, 1.0, 0.0)     # w = 0: directional, set with an identity modelview
LIGHT_COLOR = (1.0, 1.0, 1.0, 1.0)         # diffuse and specular
MODEL_AMBIENT = (0.2, 0.2, 0.2, 1.0)
SURFACE_COLOR = (0.85, 0.45, 0.15, 1.0)    # ambient and diffuse
SURFACE_SPECULAR = (0.6, 0.6, 0.6, 1.0)
SURFACE_SHININESS = 40.0
BACKGROUND = (0.05, 0.05, 0.15, 1.0)

# 8 sub-pixel sample positions for jittered antialiasing (the Red Book's table), pixels
JITTER_8 = ((0.5625, 0.4375), (0.0625, 0.9375), (0.3125, 0.6875), (0.6875, 0.8125),
            (0.8125, 0.1875), (0.9375, 0.5625), (0.4375, 0.0625), (0.1875, 0.3125))


def torus_mesh(rings, segments, major=MAJOR_RADIUS, minor=MINOR_RADIUS):
    """Vertices, unit normals (both float32 (rings*segments, 3)) and triangle indices
    (uint32 (2*rings*segments, 3), counter-clockwise from outside) of a torus.

    Vertex (i, j) sits at angle 2*pi*i/rings around the axis and 2*pi*j/segments around
    the tube; quad (i, j) is split into (i,j)(i+1,j)(i+1,j+1) and (i,j)(i+1,j+1)(i,j+1),
    the two triangles of a quad adjacent in the index list."""
    around = 2.0 * np.pi * np.arange(rings) / rings
    tube = 2.0 * np.pi * np.arange(segments) / segments
    theta, phi = np.meshgrid(around, tube, indexing="ij")
    radial = major + minor * np.cos(phi)
    positions = np.empty((rings, segments, 3))
    positions[..., 0] = radial * np.cos(theta)
    positions[..., 1] = radial * np.sin(theta)
    positions[..., 2] = minor * np.sin(phi)
    normals = np.empty((rings, segments, 3))
    normals[..., 0] = np.cos(phi) * np.cos(theta)
    normals[..., 1] = np.cos(phi) * np.sin(theta)
    normals[..., 2] = np.sin(phi)

    ring = np.arange(rings).reshape(-1, 1)
    seg = np.arange(segments).reshape(1, -1)
    next_ring = (ring + 1) % rings
    next_seg = (seg + 1) % segments
    here = ring * segments + seg
    across = next_ring * segments + seg
    diagonal = next_ring * segments + next_seg
    up = ring * segments + next_seg
    quads = np.stack([here, across, diagonal, here, diagonal, up], axis=-1)
    triangles = quads.reshape(-1, 3).astype(np.uint32)
    return (positions.reshape(-1, 3).astype(np.float32),
            normals.reshape(-1, 3).astype(np.float32), triangles)


def _perspective(fovy, aspect, near, far):
    f = 1.0 / math.tan(math.radians(fovy) * 0.5)
    return np.array([[f / aspect, 0, 0, 0], [0, f, 0, 0],
                     [0, 0, (far + near) / (near - far), 2 * far * near / (near - far)],
                     [0, 0, -1, 0]], float)


def _view():
    eye, center, up = (np.array(v, float) for v in (EYE_POINT, LOOK_AT, UP_VECTOR))
    forward = (center - eye) / np.linalg.norm(center - eye)
    side = np.cross(forward, up)
    side /= np.linalg.norm(side)
    true_up = np.cross(side, forward)
    rot = np.identity(4)
    rot[0, :3], rot[1, :3], rot[2, :3] = side, true_up, -forward
    move = np.identity(4)
    move[:3, 3] = -eye
    return rot @ move


def torus_counts(rings, segments, width, height, fovy=FIELD_OF_VIEW):
    """Per-draw counts for derived rates: triangles, vertices, indices, and the summed
    window-space area of the triangles at spin 0 (a nominal fragment count)."""
    positions, _, triangles = torus_mesh(rings, segments)
    clip = np.c_[positions.astype(float), np.ones(len(positions))] @ (
        _perspective(fovy, width / height, NEAR, FAR) @ _view()).T
    x = (clip[:, 0] / clip[:, 3] + 1.0) * 0.5 * width
    y = (clip[:, 1] / clip[:, 3] + 1.0) * 0.5 * height
    a, b, c = triangles[:, 0], triangles[:, 1], triangles[:, 2]
    area = 0.5 * np.abs((x[b] - x[a]) * (y[c] - y[a]) - (x[c] - x[a]) * (y[b] - y[a]))
    return {"triangles": len(triangles), "vertices": len(positions),
            "indices": triangles.size, "fragments": float(area.sum())}
