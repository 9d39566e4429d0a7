"""Figures of the raster algorithms: the pixels an algorithm picks on a magnified grid.

Each function returns a Pillow image; :mod:`softgl.figures` writes them all as PNGs.
In the line and circle figures the pixel (x, y) is the grid cell *centred* on the integer
point (x, y), as in the notes' figures; polygon and antialiasing figures use the GL/window
convention (pixel (x, y) spans [x, x+1] × [y, y+1]).  y grows upwards in every figure.
"""
from __future__ import annotations

import math

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from .antialias import antialiased_line
from .circles import circle_octant, midpoint_circle
from .lines import double_step_line, midpoint_line
from .polygons import fill_polygon
from .visible_surface import random_scene, warnock

__all__ = ["font", "pixel_grid_figure", "line_figure", "circle_figure", "antialias_figure",
           "polygon_fill_figure", "warnock_figure"]

GRID = (200, 200, 200)
CURVE = (220, 30, 30)
PIXEL = (40, 60, 160)
HIGHLIGHT = (240, 150, 30)
TEXT = (20, 20, 20)


def font(size=14):
    """Pillow's bundled font at ``size`` (the bitmap default where FreeType is missing)."""
    try:
        return ImageFont.load_default(size=size)
    except TypeError:          # Pillow < 10.1
        return ImageFont.load_default()


class _Canvas:
    """A magnified pixel grid with a window [x_lo, x_hi] × [y_lo, y_hi] of cells."""

    def __init__(self, x_lo, x_hi, y_lo, y_hi, scale, title=None, centred=True):
        self.x_lo, self.y_hi, self.scale, self.centred = x_lo, y_hi, scale, centred
        self.top = 28 if title else 6
        width = (x_hi - x_lo + 1) * scale + 12
        height = (y_hi - y_lo + 1) * scale + self.top + 6
        self.image = Image.new("RGB", (width, height), "white")
        self.draw = ImageDraw.Draw(self.image)
        if title:
            self.draw.text((6, 6), title, fill=TEXT, font=font(14))
        for gx in range(x_hi - x_lo + 2):
            x = 6 + gx * scale
            self.draw.line([(x, self.top), (x, height - 6)], fill=GRID)
        for gy in range(y_hi - y_lo + 2):
            y = self.top + gy * scale
            self.draw.line([(6, y), (width - 6, y)], fill=GRID)

    def to_image(self, x, y):
        """Image position of the real point (x, y) in pixel coordinates."""
        off = 0.5 if self.centred else 0.0
        return (6 + (x - self.x_lo + off) * self.scale,
                self.top + (self.y_hi - y + 1 - off) * self.scale)

    def cell(self, x, y, fill, inset=2):
        left = 6 + (x - self.x_lo) * self.scale + inset
        top = self.top + (self.y_hi - y) * self.scale + inset
        self.draw.rectangle([left, top, left + self.scale - 2 * inset, top + self.scale - 2 * inset],
                            fill=fill)

    def polyline(self, points, fill=CURVE, width=2, closed=False):
        pts = [self.to_image(x, y) for x, y in points]
        if closed:
            pts.append(pts[0])
        self.draw.line(pts, fill=fill, width=width)


def _shade(value, colour=PIXEL):
    value = float(np.clip(value, 0.0, 1.0))
    return tuple(int(round(255 - value * (255 - c))) for c in colour)


def pixel_grid_figure(pixels, curves=(), intensities=None, scale=24, title=None, highlight=None,
                      marks=()):
    """Generic figure: ``pixels`` (N, 2) as filled cells, ``curves`` as lists of points over
    them, ``marks`` as small circles (e.g. the midpoints a decision tested)."""
    pixels = np.asarray(pixels, np.int64).reshape(-1, 2)
    pts = [pixels] + [np.asarray(c, np.float64).reshape(-1, 2) for c in curves]
    allp = np.concatenate(pts)
    x_lo, y_lo = np.floor(allp.min(axis=0)).astype(int) - 1
    x_hi, y_hi = np.ceil(allp.max(axis=0)).astype(int) + 1
    canvas = _Canvas(x_lo, x_hi, y_lo, y_hi, scale, title)
    for k, (x, y) in enumerate(pixels):
        value = 1.0 if intensities is None else intensities[k]
        colour = HIGHLIGHT if highlight is not None and highlight[k] else PIXEL
        canvas.cell(x, y, _shade(value, colour))
    for c in curves:
        canvas.polyline(np.asarray(c, np.float64).reshape(-1, 2))
    for mx, my in marks:
        cx, cy = canvas.to_image(mx, my)
        canvas.draw.ellipse([cx - 3, cy - 3, cx + 3, cy + 3], outline=TEXT)
    return canvas.image


def line_figure(x0=0, y0=0, x1=13, y1=5, algorithm="midpoint", scale=28):
    """The pixels of a line algorithm (``"midpoint"``, ``"double-step"`` or
    ``"double-step-aa"``) with the ideal line and the midpoints the decisions tested."""
    if algorithm == "midpoint":
        pixels, steps = midpoint_line(x0, y0, x1, y1, trace=True)
        intensities = None
    elif algorithm == "double-step":
        pixels, steps = double_step_line(x0, y0, x1, y1, trace=True)
        intensities = None
    elif algorithm == "double-step-aa":
        pixels, intensities, steps = double_step_line(x0, y0, x1, y1, antialias=True, trace=True)
    else:
        raise ValueError("algorithm must be 'midpoint', 'double-step' or 'double-step-aa'")
    title = f"{algorithm} line ({x0},{y0})-({x1},{y1}), {len(steps)} decisions"
    marks = []
    if algorithm == "midpoint":
        # the midpoint M tested before each step, halfway between the two candidates
        major_x = abs(x1 - x0) >= abs(y1 - y0)
        sx = 1 if x1 >= x0 else -1
        sy = 1 if y1 >= y0 else -1
        marks = [(px + sx, py + 0.5 * sy) if major_x else (px + 0.5 * sx, py + sy)
                 for px, py in pixels[:-1]]
    return pixel_grid_figure(pixels, curves=[[(x0, y0), (x1, y1)]], intensities=intensities,
                             scale=scale, title=title, marks=marks)


def circle_figure(radius=10, integer=False, scale=18):
    """All pixels of the midpoint circle, the computed second octant highlighted, with the circle."""
    pixels = midpoint_circle(radius, integer=integer)
    octant = {tuple(p) for p in circle_octant(radius, integer=integer)}
    highlight = [tuple(p) in octant for p in pixels]
    t = np.linspace(0, 2 * math.pi, 361)
    curve = np.stack([radius * np.cos(t), radius * np.sin(t)], axis=1)
    form = "integer" if integer else "float"
    return pixel_grid_figure(pixels, curves=[curve], scale=scale, highlight=highlight,
                             title=f"midpoint circle R={radius} ({form} form), octant 2 computed")


def _magnify(values, scale, colour=(0, 0, 0)):
    """A coverage image (H, W), y up, as a magnified RGB picture with a pixel grid."""
    v = np.clip(np.asarray(values, np.float64), 0.0, 1.0)[::-1]
    rgb = 255.0 - v[..., None] * (255.0 - np.asarray(colour, np.float64))
    big = np.repeat(np.repeat(rgb, scale, axis=0), scale, axis=1)
    big[::scale, :] = np.minimum(big[::scale, :], 215)
    big[:, ::scale] = np.minimum(big[:, ::scale], 215)
    return Image.fromarray(big.astype(np.uint8))


def _panel_row(panels, titles, gap=10):
    f = font(14)
    width = sum(p.width for p in panels) + gap * (len(panels) + 1)
    height = max(p.height for p in panels) + 34
    out = Image.new("RGB", (width, height), "white")
    draw = ImageDraw.Draw(out)
    x = gap
    for p, t in zip(panels, titles):
        out.paste(p, (x, 28))
        draw.text((x, 6), t, fill=TEXT, font=f)
        x += p.width + gap
    return out


def antialias_figure(x0=1.5, y0=2.5, x1=18.5, y1=9.5, width=20, height=12, scale=14):
    """Aliased (midpoint) vs unweighted (box) vs weighted (cone, Gaussian) area sampling."""
    mask = np.zeros((height, width))
    for x, y in midpoint_line(int(math.floor(x0)), int(math.floor(y0)),
                              int(math.floor(x1)), int(math.floor(y1))):
        if 0 <= x < width and 0 <= y < height:
            mask[y, x] = 1.0
    panels = [_magnify(mask, scale)]
    titles = ["aliased (midpoint)"]
    for f, t in (("box", "unweighted (box)"), ("cone", "weighted: cone r=1"),
                 ("gaussian", "weighted: Gaussian s=0.5")):
        img = antialiased_line(x0, y0, x1, y1, width, height, filter=f)
        if f != "box":
            img = img / img.max()         # display: peak at full intensity
        panels.append(_magnify(img, scale))
        titles.append(t)
    return _panel_row(panels, titles)


def polygon_fill_figure(vertices=None, width=24, height=18, scale=18):
    """A self-intersecting star filled by the parity and by the non-zero rule, outline on top."""
    if vertices is None:
        t = np.pi / 2 + np.arange(5) * 4 * np.pi / 5
        vertices = np.stack([12 + 8.5 * np.cos(t), 9 + 8.5 * np.sin(t)], axis=1)
    vertices = np.asarray(vertices, np.float64)
    panels = []
    for rule in ("evenodd", "nonzero"):
        img = _magnify(fill_polygon(vertices, width, height, rule).astype(float), scale, PIXEL)
        draw = ImageDraw.Draw(img)
        pts = [(x * scale, (height - y) * scale) for x, y in vertices]
        draw.line(pts + [pts[0]], fill=CURVE, width=2)
        panels.append(img)
    return _panel_row(panels, ["parity rule (evenodd)", "non-zero winding rule"])


def warnock_figure(n=12, width=64, height=48, scale=6, seed=4):
    """Warnock's subdivision of a random scene (Fig. 7.16): areas outlined, coloured by case."""
    scene = random_scene(n, width, height, depth_complexity=1.5, seed=seed)
    ids, steps = warnock(scene, width, height, trace=True)
    rng = np.random.default_rng(seed)
    colours = rng.uniform(0.35, 0.95, (n, 3)) * 255
    rgb = np.where(ids[..., None] >= 0, colours[np.maximum(ids, 0)], 255.0)[::-1]
    big = np.repeat(np.repeat(rgb, scale, axis=0), scale, axis=1).astype(np.uint8)
    img = Image.fromarray(big)
    draw = ImageDraw.Draw(img)
    case_colour = {"a": (120, 120, 120), "b": (0, 90, 200), "c": (0, 150, 0), "d": (200, 0, 0),
                   "pixel": None}
    for x0, y0, x1, y1, case in zip(steps["x0"], steps["y0"], steps["x1"], steps["y1"],
                                    steps["case"]):
        c = case_colour[str(case)]
        if c is not None:
            draw.rectangle([x0 * scale, (height - y1) * scale, x1 * scale - 1,
                            (height - y0) * scale - 1], outline=c)
    return _panel_row([img], ["Warnock: a grey, b blue, c green, d red, unmarked = single pixels"])
