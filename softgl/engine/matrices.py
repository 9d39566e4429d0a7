"""Matrix stacks and the transformations of §2 (glTranslate, glRotate, glOrtho, ...).

Matrices are 4x4 NumPy arrays in the mathematical orientation (v' = M v); GL's
column-major 16-element form is their transpose flattened, which is what glLoadMatrix
takes and glGet returns.
"""
import math

import numpy as np


class MatrixStack:
    """A stack of 4x4 matrices with a maximum depth (GL_MAX_*_STACK_DEPTH)."""

    def __init__(self, max_depth):
        self.max_depth = max_depth
        self.stack = [np.identity(4)]
        self.version = 0     # bumped on every change, for caches of derived matrices

    @property
    def top(self):
        return self.stack[-1]

    @property
    def depth(self):
        return len(self.stack)

    def load(self, m):
        self.stack[-1] = m
        self.version += 1

    def multiply(self, m):
        self.stack[-1] = self.stack[-1] @ m
        self.version += 1

    def push(self):
        """False when the stack is full (the caller records GL_STACK_OVERFLOW)."""
        if len(self.stack) >= self.max_depth:
            return False
        self.stack.append(self.stack[-1].copy())
        return True

    def pop(self):
        """False when only one matrix is left (GL_STACK_UNDERFLOW)."""
        if len(self.stack) <= 1:
            return False
        self.stack.pop()
        self.version += 1
        return True


def from_gl(values):
    """A matrix from GL's 16 column-major values."""
    return np.asarray(values, dtype=np.float64).reshape(4, 4).T.copy()


def to_gl(m):
    """GL's column-major form, as the (4, 4) array PyOpenGL's glGet returns (rows = columns)."""
    return np.ascontiguousarray(m.T)


def translation(x, y, z):
    m = np.identity(4)
    m[0, 3], m[1, 3], m[2, 3] = x, y, z
    return m


def scaling(x, y, z):
    return np.diag([float(x), float(y), float(z), 1.0])


def rotation(angle_degrees, x, y, z):
    """glRotate: angle in degrees about the axis (x, y, z), counter-clockwise looking down it."""
    n = math.sqrt(x * x + y * y + z * z)
    if n == 0.0 or not math.isfinite(n):
        return np.identity(4)          # as Mesa: a zero axis leaves the matrix alone
    x, y, z = x / n, y / n, z / n
    a = math.radians(angle_degrees)
    c, s = math.cos(a), math.sin(a)
    t = 1.0 - c
    return np.array([
        [x * x * t + c, x * y * t - z * s, x * z * t + y * s, 0.0],
        [y * x * t + z * s, y * y * t + c, y * z * t - x * s, 0.0],
        [x * z * t - y * s, y * z * t + x * s, z * z * t + c, 0.0],
        [0.0, 0.0, 0.0, 1.0]])


def ortho(left, right, bottom, top, near, far):
    m = np.identity(4)
    m[0, 0] = 2.0 / (right - left)
    m[1, 1] = 2.0 / (top - bottom)
    m[2, 2] = -2.0 / (far - near)
    m[0, 3] = -(right + left) / (right - left)
    m[1, 3] = -(top + bottom) / (top - bottom)
    m[2, 3] = -(far + near) / (far - near)
    return m


def frustum(left, right, bottom, top, near, far):
    m = np.zeros((4, 4))
    m[0, 0] = 2.0 * near / (right - left)
    m[1, 1] = 2.0 * near / (top - bottom)
    m[0, 2] = (right + left) / (right - left)
    m[1, 2] = (top + bottom) / (top - bottom)
    m[2, 2] = -(far + near) / (far - near)
    m[2, 3] = -2.0 * far * near / (far - near)
    m[3, 2] = -1.0
    return m
