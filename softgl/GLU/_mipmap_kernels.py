"""Compiled inner loops of GLU's image scaling, in libGLU's single-precision arithmetic.

Both box filters accumulate in float32 in the same order as libGLU (mipmap.c), so the
rounding of every partial sum is the same: every variable below that C declares `float` is
kept a float32 here (Numba would otherwise widen mixed int/float32 expressions to float64).
"""
import math

import numpy as np
from numba import njit

f32 = np.float32


@njit(cache=True)
def scale_box(vals, width_in, height_in, cmpts, gstride, ystride, width_out, height_out,
              clamp_rows):
    """libGLU's area-weighted box filter (scale_internal_<type> / scaleInternalPackedPixel).

    vals: the source as float32 components; pixel (x, y) component k is at
    y*ystride + x*gstride + k. Returns totals/area per output component (float32), before
    the conversion to the destination type. clamp_rows: the integer types clamp the last
    source row (packed-pixel types do not). Reads past the end of `vals` count as 0.
    """
    out = np.zeros(height_out * width_out * cmpts, dtype=np.float32)
    n = vals.shape[0]
    one = f32(1.0)
    convy = f32(height_in) / f32(height_out)
    convx = f32(width_in) / f32(width_out)
    convy_int = int(math.floor(convy))
    convy_float = f32(convy - f32(convy_int))
    convx_int = int(math.floor(convx))
    convx_float = f32(convx - f32(convx_int))
    area = f32(convx * convy)
    totals = np.zeros(4, dtype=np.float32)

    lowy_int = 0
    lowy_float = f32(0.0)
    highy_int = convy_int
    highy_float = convy_float
    for i in range(height_out):
        if clamp_rows and highy_int >= height_in:
            highy_int = height_in - 1
        lowx_int = 0
        lowx_float = f32(0.0)
        highx_int = convx_int
        highx_float = convx_float
        for j in range(width_out):
            for k in range(4):
                totals[k] = f32(0.0)
            xindex = lowx_int * gstride
            if highy_int > lowy_int and highx_int > lowx_int:
                y_percent = f32(one - lowy_float)
                temp = xindex + lowy_int * ystride
                percent = f32(y_percent * f32(one - lowx_float))
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
                left = temp
                for l in range(lowx_int + 1, highx_int):
                    temp += gstride
                    for k in range(cmpts):
                        totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * y_percent))
                temp += gstride
                right = temp
                percent = f32(y_percent * highx_float)
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
                # last row
                y_percent = highy_float
                percent = f32(y_percent * f32(one - lowx_float))
                temp = xindex + highy_int * ystride
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
                for l in range(lowx_int + 1, highx_int):
                    temp += gstride
                    for k in range(cmpts):
                        totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * y_percent))
                temp += gstride
                percent = f32(y_percent * highx_float)
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
                # first and last column
                wl = f32(one - lowx_float)
                for m in range(lowy_int + 1, highy_int):
                    left += ystride
                    right += ystride
                    for k in range(cmpts):
                        both = f32(f32(_get(vals, n, left + k) * wl)
                                   + f32(_get(vals, n, right + k) * highx_float))
                        totals[k] = f32(totals[k] + both)
            elif highy_int > lowy_int:
                x_percent = f32(highx_float - lowx_float)
                percent = f32(f32(one - lowy_float) * x_percent)
                temp = xindex + lowy_int * ystride
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
                for m in range(lowy_int + 1, highy_int):
                    temp += ystride
                    for k in range(cmpts):
                        totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * x_percent))
                percent = f32(x_percent * highy_float)
                temp += ystride
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
            elif highx_int > lowx_int:
                y_percent = f32(highy_float - lowy_float)
                percent = f32(f32(one - lowx_float) * y_percent)
                temp = xindex + lowy_int * ystride
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
                for l in range(lowx_int + 1, highx_int):
                    temp += gstride
                    for k in range(cmpts):
                        totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * y_percent))
                temp += gstride
                percent = f32(y_percent * highx_float)
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
            else:
                percent = f32(f32(highy_float - lowy_float) * f32(highx_float - lowx_float))
                temp = xindex + lowy_int * ystride
                for k in range(cmpts):
                    totals[k] = f32(totals[k] + f32(_get(vals, n, temp + k) * percent))
            # the body
            temp0 = xindex + gstride + (lowy_int + 1) * ystride
            for m in range(lowy_int + 1, highy_int):
                temp = temp0
                for l in range(lowx_int + 1, highx_int):
                    for k in range(cmpts):
                        totals[k] = f32(totals[k] + _get(vals, n, temp + k))
                    temp += gstride
                temp0 += ystride
            outindex = (j + i * width_out) * cmpts
            for k in range(cmpts):
                out[outindex + k] = f32(totals[k] / area)
            lowx_int = highx_int
            lowx_float = highx_float
            highx_int += convx_int
            highx_float = f32(highx_float + convx_float)
            if highx_float > one:
                highx_float = f32(highx_float - one)
                highx_int += 1
        lowy_int = highy_int
        lowy_float = highy_float
        highy_int += convy_int
        highy_float = f32(highy_float + convy_float)
        if highy_float > one:
            highy_float = f32(highy_float - one)
            highy_int += 1
    return out


@njit(cache=True)
def _get(vals, n, idx):
    if 0 <= idx < n:
        return vals[idx]
    return f32(0.0)


@njit(cache=True)
def scale_ushort(datain, cmpts, width_in, height_in, width_out, height_out):
    """libGLU's scale_internal on the 16-bit working image of gluScaleImage/gluBuild1DMipmaps:
    a box of the output pixel's footprint, wrapping around the edges, (total + 0.5) / area."""
    out = np.zeros(height_out * width_out * cmpts, dtype=np.uint16)
    half = f32(0.5)
    convy = f32(height_in) / f32(height_out)
    convx = f32(width_in) / f32(width_out)
    halfconvx = f32(convx / f32(2.0))
    halfconvy = f32(convy / f32(2.0))
    totals = np.zeros(4, dtype=np.float32)
    for i in range(height_out):
        y = f32(float(convy) * (i + 0.5))
        if height_in > height_out:
            highy = f32(y + halfconvy)
            lowy = f32(y - halfconvy)
        else:
            highy = f32(float(y) + 0.5)
            lowy = f32(float(y) - 0.5)
        for j in range(width_out):
            x = f32(float(convx) * (j + 0.5))
            if width_in > width_out:
                highx = f32(x + halfconvx)
                lowx = f32(x - halfconvx)
            else:
                highx = f32(float(x) + 0.5)
                lowx = f32(float(x) - 0.5)
            for k in range(4):
                totals[k] = f32(0.0)
            area = f32(0.0)
            y = lowy
            yint = int(math.floor(y))
            while y < highy:
                yindex = (yint + height_in) % height_in
                if highy < f32(yint + 1):
                    ypercent = f32(highy - y)
                else:
                    ypercent = f32(f32(yint + 1) - y)
                x = lowx
                xint = int(math.floor(x))
                while x < highx:
                    xindex = (xint + width_in) % width_in
                    if highx < f32(xint + 1):
                        xpercent = f32(highx - x)
                    else:
                        xpercent = f32(f32(xint + 1) - x)
                    percent = f32(xpercent * ypercent)
                    area = f32(area + percent)
                    temp = (xindex + yindex * width_in) * cmpts
                    for k in range(cmpts):
                        totals[k] = f32(totals[k] + f32(f32(datain[temp + k]) * percent))
                    xint += 1
                    x = f32(xint)
                yint += 1
                y = f32(yint)
            temp = (j + i * width_out) * cmpts
            for k in range(cmpts):
                v = (float(totals[k]) + 0.5) / float(area)
                out[temp + k] = _to_u16(v)
    return out


@njit(cache=True)
def _to_u16(v):
    """C's double -> GLushort as x86-64 gcc does it (via a 32-bit int, low 16 bits)."""
    if not (v > -2147483649.0 and v < 2147483648.0):
        return np.uint16(0)
    return np.uint16(int(v) & 0xFFFF)
