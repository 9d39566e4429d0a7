"""Figures of the colour chapter: halftone levels, the CIE xy diagram, HSV hexcone, RGB/CMY cubes.

The solids are drawn with the course's own raster functions (orthographic projection, the
visible faces scan-converted by :func:`softgl.algorithms.fill_polygon`, colours from the
position on each face), not with a plotting library.
"""
from __future__ import annotations

import numpy as np
from PIL import Image, ImageDraw

from ..algorithms.figures import TEXT, _magnify, _panel_row, font
from ..algorithms.polygons import fill_polygon
from .cie import ILLUMINANTS, SRGB_PRIMARIES, rgb_to_xyz_matrix, spectral_locus
from .gamma import srgb_encode
from .halftone import floyd_steinberg, halftone_image, ordered_dither, pattern_cells
from .models import hsv_to_rgb

__all__ = ["halftone_levels_figure", "cie_diagram_figure", "rgb_cube_figure",
           "cmy_cube_figure", "hsv_hexcone_figure"]


def halftone_levels_figure(scale=8):
    """Fig. 5.1's five 2×2 levels, and a grey ramp halftoned, Bayer- and clustered-dithered
    and error-diffused."""
    cells = pattern_cells(2)
    level_panels = [_magnify(c[::-1].astype(float), scale * 4) for c in cells]
    levels = _panel_row(level_panels, [f"{k}/4" for k in range(5)])
    ramp = np.tile(np.linspace(0, 1, 96), (24, 1))
    panels = [levels]
    titles = ["Fig. 5.1: five levels of a 2x2 cell"]
    half_ramp = np.tile(np.linspace(0, 1, 48), (12, 1))      # halftone doubles the size
    ramp_panels = [(halftone_image(half_ramp, 2).astype(float), "halftone 2x2 cells"),
                   (ordered_dither(ramp, 4, "bayer"), "ordered dither, Bayer 4x4"),
                   (ordered_dither(ramp, 4, "clustered"), "clustered dot 4x4"),
                   (floyd_steinberg(ramp), "Floyd-Steinberg")]
    top = _panel_row(panels, titles)
    rows = [_panel_row([_magnify(img, 3)], [t]) for img, t in ramp_panels]
    width = max([top.width] + [r.width for r in rows])
    out = Image.new("RGB", (width, top.height + sum(r.height for r in rows)), "white")
    y = 0
    for part in [top] + rows:
        out.paste(part, (0, y))
        y += part.height
    return out


def _xy_to_display(xy):
    """Display sRGB for chromaticities: brightest in-gamut-ish colour of that chromaticity."""
    x, y = xy[..., 0], xy[..., 1]
    xyz = np.stack([x / y, np.ones_like(x), (1 - x - y) / y], axis=-1)
    rgb = xyz @ np.linalg.inv(rgb_to_xyz_matrix("D65")).T
    rgb = np.clip(rgb, 0.0, None)             # outside the sRGB gamut: desaturate
    rgb = rgb / np.maximum(rgb.max(axis=-1, keepdims=True), 1e-12)
    return np.clip(srgb_encode(rgb), 0.0, 1.0)


def cie_diagram_figure(size=440):
    """CIE 1931 xy chromaticity diagram: the horseshoe in colour, the sRGB gamut, C and D65."""
    margin = 40
    scale = size / 0.9
    wl, locus = spectral_locus()
    keep = wl <= 700
    px = locus[keep] * scale
    mask = fill_polygon(px, size, size)
    yy, xx = np.mgrid[0:size, 0:size]
    xy = np.stack([(xx + 0.5) / scale, (yy + 0.5) / scale], axis=-1)
    colours = np.ones((size, size, 3))
    colours[mask] = _xy_to_display(xy[mask])
    img = Image.fromarray((colours[::-1] * 255).astype(np.uint8))
    canvas = Image.new("RGB", (size + 2 * margin, size + 2 * margin), "white")
    canvas.paste(img, (margin, margin))
    draw = ImageDraw.Draw(canvas)
    f = font(12)

    def at(x, y):
        return margin + x * scale, margin + size - y * scale

    draw.line([at(*p) for p in locus[keep]] + [at(*locus[keep][0])], fill=(60, 60, 60), width=1)
    tri = [at(*p) for p in SRGB_PRIMARIES]
    draw.line(tri + [tri[0]], fill=(0, 0, 0), width=2)
    for name, (x, y) in ILLUMINANTS.items():
        if name == "E":
            continue
        cx, cy = at(x, y)
        draw.ellipse([cx - 3, cy - 3, cx + 3, cy + 3], outline=(0, 0, 0))
        draw.text((cx + 5, cy - 14 if name == "C" else cy + 2), name, fill=TEXT, font=f)
    for lam in (450, 470, 480, 490, 500, 510, 520, 540, 560, 580, 600, 620, 700):
        x, y = locus[int(np.searchsorted(wl, lam))]
        cx, cy = at(x, y)
        draw.ellipse([cx - 2, cy - 2, cx + 2, cy + 2], fill=(0, 0, 0))
        dx = -34 if lam < 520 else 6
        draw.text((cx + dx, cy - 6), str(lam), fill=TEXT, font=f)
    for t in np.arange(0, 0.81, 0.1):
        draw.text(at(t - 0.01, -0.035), f"{t:.1f}", fill=TEXT, font=f)
        draw.text(at(-0.07, t - 0.01), f"{t:.1f}", fill=TEXT, font=f)
    draw.text((margin, 8), "CIE 1931 xy chromaticity diagram, sRGB gamut", fill=TEXT, font=font(14))
    return canvas


def _project(points, view, up=(0.0, 0.0, 1.0)):
    """Orthographic screen coordinates (x right, y up) of 3D points seen along -view."""
    d = np.asarray(view, float) / np.linalg.norm(view)
    ex = np.cross(up, d)
    ex /= np.linalg.norm(ex)
    ey = np.cross(d, ex)
    p = np.asarray(points, float)
    return np.stack([p @ ex, p @ ey], axis=-1)


def _draw_faces(faces, colour_of, view, size, pad=0.12):
    """Rasterize planar faces (each (k, 3) corners) seen along ``view``; colour per pixel.

    ``colour_of(face_index, points3d)`` gives RGB in [0, 1] for 3D points on that face.
    Only faces turned towards the viewer are drawn (back-face culling), so for a convex
    solid no depth test is needed.
    """
    view = np.asarray(view, float)
    all_pts = np.concatenate([np.asarray(f, float) for f in faces])
    scr = _project(all_pts, view)
    lo, hi = scr.min(axis=0), scr.max(axis=0)
    s = (1 - 2 * pad) * size / (hi - lo).max()
    off = (size - s * (hi - lo)) / 2 - s * lo
    image = np.ones((size, size, 3))
    yy, xx = np.mgrid[0:size, 0:size]
    centres = np.stack([xx + 0.5, yy + 0.5], axis=-1)
    for k, face in enumerate(faces):
        face = np.asarray(face, float)
        normal = np.cross(face[1] - face[0], face[2] - face[0])
        if normal @ view <= 0:
            continue
        sp = _project(face, view) * s + off
        mask = fill_polygon(sp, size, size)
        if not mask.any():
            continue
        # invert the affine map (u, v) -> screen of the face's first corner and two edges
        a = np.stack([sp[1] - sp[0], sp[-1] - sp[0]], axis=1)
        uv = (centres[mask] - sp[0]) @ np.linalg.inv(a).T
        pts = face[0] + uv[:, :1] * (face[1] - face[0]) + uv[:, 1:] * (face[-1] - face[0])
        image[mask] = np.clip(colour_of(k, pts), 0.0, 1.0)
    return image[::-1]


def _cube_faces():
    c = np.array
    return [c([[1, 0, 0], [1, 1, 0], [1, 1, 1], [1, 0, 1]]),   # x = 1
            c([[0, 1, 0], [0, 1, 1], [1, 1, 1], [1, 1, 0]]),   # y = 1
            c([[0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]]),   # z = 1
            c([[0, 0, 0], [0, 0, 1], [0, 1, 1], [0, 1, 0]]),   # x = 0
            c([[0, 0, 0], [1, 0, 0], [1, 0, 1], [0, 0, 1]]),   # y = 0
            c([[0, 0, 0], [0, 1, 0], [1, 1, 0], [1, 0, 0]])]   # z = 0


def _titled(image, title):
    img = Image.fromarray((image * 255).astype(np.uint8))
    return _panel_row([img], [title])


def rgb_cube_figure(size=320, view=(1.0, 0.55, 0.8)):
    """The RGB cube (Fig. 5.12/5.13): R, G, B on the axes, black at the origin, white opposite."""
    image = _draw_faces(_cube_faces(), lambda k, p: p, view, size)
    return _titled(image, "RGB cube (white corner in front)")


def cmy_cube_figure(size=320, view=(1.0, 0.55, 0.8)):
    """The CMY cube: C, M, Y on the axes, white at the origin, black opposite (RGB = 1 - CMY)."""
    image = _draw_faces(_cube_faces(), lambda k, p: 1.0 - p, view, size)
    return _titled(image, "CMY cube (black corner in front)")


def hsv_hexcone_figure(size=320, elevation=0.8):
    """The HSV hexcone (Fig. 5.10): hue around, saturation outwards, value from the apex up."""
    ang = np.arange(6) * np.pi / 3
    rim = np.stack([np.cos(ang), np.sin(ang), np.ones(6)], axis=1)      # V = 1, S = 1
    apex = np.array([0.0, 0.0, 0.0])
    centre = np.array([0.0, 0.0, 1.0])
    faces = []
    kinds = []
    for k in range(6):
        faces.append(np.array([centre, rim[k], rim[(k + 1) % 6]]))      # top, one sector
        kinds.append(("top", k))
        faces.append(np.array([apex, rim[(k + 1) % 6], rim[k]]))        # side, outward normal
        kinds.append(("side", k))

    def colour_of(index, pts):
        kind, k = kinds[index]
        a, b = rim[k][:2], rim[(k + 1) % 6][:2]
        # barycentric weights of the point's xy in the sector (origin, a, b)
        m = np.linalg.inv(np.stack([a, b], axis=1))
        w = pts[:, :2] @ m.T
        s_plus = w.sum(axis=1)
        t = np.where(s_plus > 0, w[:, 1] / np.where(s_plus > 0, s_plus, 1), 0.0)
        hue = (k + t) / 6.0
        if kind == "top":
            hsv = np.stack([hue, s_plus, np.ones(len(pts))], axis=1)
        else:
            hsv = np.stack([hue, np.ones(len(pts)), pts[:, 2]], axis=1)
        return hsv_to_rgb(hsv)

    view = np.array([1.0, -0.25, elevation])
    image = _draw_faces(faces, colour_of, view, size)
    return _titled(image, "HSV hexcone (value up, hue around)")
