"""A small record of an algorithm's steps, returned by ``trace=True`` (for teaching).

The kernels always write their per-step values (decision variable, choice) into output
arrays -- it costs next to nothing -- and the public wrappers hand those arrays back
wrapped in :class:`Steps` only when asked.  So the traced run *is* the normal run.
"""
from __future__ import annotations

import numbers

import numpy as np


class Steps:
    """Per-step columns of an algorithm run, e.g. ``steps["d"]`` the decision variable.

    ``len(steps)`` is the number of steps; ``steps.table()`` formats them as text, one
    row per step, the way a worked example in the course notes lists them.
    """

    def __init__(self, algorithm: str, **columns):
        self.algorithm = algorithm
        lengths = {len(v) for v in columns.values()}
        if len(lengths) > 1:
            raise ValueError("all step columns must have the same length")
        self.columns = {k: np.asarray(v) for k, v in columns.items()}

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    def __len__(self) -> int:
        return len(next(iter(self.columns.values()))) if self.columns else 0

    def keys(self):
        return self.columns.keys()

    def table(self, limit: int | None = None) -> str:
        """The steps as an aligned text table (at most ``limit`` rows)."""
        names = list(self.columns)
        n = len(self) if limit is None else min(limit, len(self))
        cells = [[_fmt(self.columns[k][i]) for k in names] for i in range(n)]
        widths = [max([len(k)] + [len(row[j]) for row in cells]) for j, k in enumerate(names)]
        lines = [self.algorithm,
                 "  ".join(k.rjust(w) for k, w in zip(names, widths))]
        lines += ["  ".join(c.rjust(w) for c, w in zip(row, widths)) for row in cells]
        if n < len(self):
            lines.append(f"... ({len(self) - n} more steps)")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return f"Steps({self.algorithm!r}, {len(self)} steps, columns={list(self.columns)})"


def _fmt(value) -> str:
    if isinstance(value, (bytes, np.bytes_)):
        return value.decode()
    if isinstance(value, (float, np.floating)):
        return f"{float(value):.4g}"
    return str(value)


def as_int(value, name: str, limit: int = 1 << 30) -> int:
    """``value`` as a Python int, or a clear error for NaN/inf/non-integral/huge input."""
    if isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be an integer, not a bool")
    if isinstance(value, numbers.Integral):
        result = int(value)
    elif isinstance(value, numbers.Real):
        f = float(value)
        if not np.isfinite(f) or f != int(f):
            raise ValueError(f"{name} must be an integer pixel coordinate, got {value!r}")
        result = int(f)
    else:
        raise TypeError(f"{name} must be an integer, got {type(value).__name__}")
    if abs(result) > limit:
        raise ValueError(f"{name}={result} is out of range (|{name}| <= {limit})")
    return result


def as_float(value, name: str, limit: float = 1e9) -> float:
    """``value`` as a finite float of sane size, or a clear error."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number, got {type(value).__name__}")
    f = float(value)
    if not np.isfinite(f):
        raise ValueError(f"{name} must be finite, got {value!r}")
    if abs(f) > limit:
        raise ValueError(f"{name}={f} is out of range (|{name}| <= {limit:g})")
    return f


MAX_PIXELS = 1 << 24  # longest line/circle we agree to rasterize into one array
