"""Per-fragment tests of §4.1 on one span: alpha test, stencil test, depth test.

A span is a run of n fragments on row y starting at column x0; `mask[i]` is 1 while
fragment i is alive.  Each test clears mask entries of fragments it rejects and, for
stencil and depth, updates the buffers as the spec's order demands (stencil ops depend on
the depth result, so the stencil and depth tests are one step).
"""
from numba import njit

from softgl.engine import fragment_state as F

_JIT = dict(cache=True, error_model="numpy", nogil=True)


@njit(inline="always", **_JIT)
def compare(func, a, b):
    """GL comparison `a func b` for NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL,
    GEQUAL, ALWAYS (func 0..7, in token order)."""
    if func == F.FUNC_LESS:
        return a < b
    if func == F.FUNC_LEQUAL:
        return a <= b
    if func == F.FUNC_GREATER:
        return a > b
    if func == F.FUNC_GEQUAL:
        return a >= b
    if func == F.FUNC_EQUAL:
        return a == b
    if func == F.FUNC_NOTEQUAL:
        return a != b
    return func == F.FUNC_ALWAYS


@njit(**_JIT)
def alpha_test(n, alpha, mask, func, ref):
    """Discard fragments whose alpha fails `alpha func ref` (§4.1.4); alpha is float32."""
    for i in range(n):
        if mask[i] and not compare(func, alpha[i], ref):
            mask[i] = 0


@njit(inline="always", **_JIT)
def stencil_op(op, value, ref):
    """New stencil value by KEEP, ZERO, REPLACE, INCR, DECR, INVERT, INCR_WRAP, DECR_WRAP."""
    if op == 0:
        return value
    if op == 1:
        return 0
    if op == 2:
        return ref
    if op == 3:
        return value + 1 if value < 255 else 255
    if op == 4:
        return value - 1 if value > 0 else 0
    if op == 5:
        return (~value) & 0xFF
    if op == 6:
        return (value + 1) & 0xFF
    return (value - 1) & 0xFF


@njit(inline="always", **_JIT)
def _stencil_write(row, x, old, new, writemask):
    row[x] = (old & ~writemask & 0xFF) | (new & writemask)


@njit(**_JIT)
def depth_test(depth_row, x0, n, z, mask, func, write):
    """Depth test of §4.1.6 with glDepthMask; z is the fragments' 24-bit depth."""
    if func == F.FUNC_ALWAYS:
        if write:
            for i in range(n):
                if mask[i]:
                    depth_row[x0 + i] = z[i]
        return
    if func == F.FUNC_LESS:            # the common case, kept as a tight vectorisable loop
        run = depth_row[x0:x0 + n]
        for i in range(n):
            zb = run[i]
            ok = mask[i] != 0 and z[i] < zb
            mask[i] = ok
            if write:                  # an unconditional store (no masked store)
                run[i] = z[i] if ok else zb
        return
    for i in range(n):
        if mask[i]:
            zb = depth_row[x0 + i]
            if compare(func, z[i], zb):
                if write:
                    depth_row[x0 + i] = z[i]
            else:
                mask[i] = 0


@njit(**_JIT)
def stencil_depth_test(stencil_row, depth_row, x0, n, z, mask, fsi):
    """Stencil test, then depth test, with the three stencil ops (§4.1.5, §4.1.6)."""
    func = fsi[F.STENCIL_FUNC]
    ref = fsi[F.STENCIL_REF]
    vmask = fsi[F.STENCIL_VALUE_MASK]
    wmask = fsi[F.STENCIL_WRITE_MASK]
    sfail = fsi[F.STENCIL_FAIL]
    zfail = fsi[F.STENCIL_ZFAIL]
    zpass = fsi[F.STENCIL_ZPASS]
    depth_on = fsi[F.DEPTH_TEST] != 0
    dfunc = fsi[F.DEPTH_FUNC]
    dwrite = fsi[F.DEPTH_WRITE] != 0
    for i in range(n):
        if not mask[i]:
            continue
        x = x0 + i
        s = stencil_row[x]
        if not compare(func, ref & vmask, s & vmask):
            _stencil_write(stencil_row, x, s, stencil_op(sfail, s, ref), wmask)
            mask[i] = 0
            continue
        if depth_on:
            zb = depth_row[x]
            if not compare(dfunc, z[i], zb):
                _stencil_write(stencil_row, x, s, stencil_op(zfail, s, ref), wmask)
                mask[i] = 0
                continue
            if dwrite:
                depth_row[x] = z[i]
        _stencil_write(stencil_row, x, s, stencil_op(zpass, s, ref), wmask)
