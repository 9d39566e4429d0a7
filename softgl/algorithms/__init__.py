"""The course's raster and visible-surface algorithms (Computergraphik I, §3, §4.2, §7.5).

Modules: :mod:`.lines` (midpoint and double-step lines, intensity vs slope),
:mod:`.circles` (midpoint circle, float and integer forms; midpoint ellipse),
:mod:`.clipping` (Cohen–Sutherland, Liang–Barsky, pixel-exact clipped lines,
Sutherland–Hodgman), :mod:`.antialias` (unweighted and weighted area sampling),
:mod:`.polygons` (scanline fill with parity / non-zero rule, monotone polygons,
triangulation), :mod:`.visible_surface` (z-buffer, depth sort, scan line, Warnock) and
:mod:`.figures` (pictures of all this).  Every loop runs in a Numba kernel; ``trace=True``
returns the kernel's per-step record (:class:`Steps`) beside the result.
"""
from ._steps import Steps
from .lines import midpoint_line, double_step_line, line_density, slope_compensated_intensity
from .circles import midpoint_circle, circle_octant, midpoint_ellipse
from .clipping import (outcode, cohen_sutherland, cohen_sutherland_many, liang_barsky,
                       liang_barsky_many, clip_line_pixels, sutherland_hodgman,
                       clip_polygon_to_rect)
from .antialias import antialiased_line, area_coverage, line_rectangle
from .polygons import (fill_polygon, polygon_edges, point_in_polygon, is_convex, is_monotone,
                       ear_clipping, triangulate_monotone)
from .visible_surface import (prepare_scene, z_buffer, depth_sort, scan_line, warnock,
                              render_scene, random_scene, ALGORITHMS)

__all__ = ["Steps", "midpoint_line", "double_step_line", "line_density",
           "slope_compensated_intensity", "midpoint_circle", "circle_octant", "midpoint_ellipse",
           "outcode", "cohen_sutherland", "cohen_sutherland_many", "liang_barsky",
           "liang_barsky_many", "clip_line_pixels", "sutherland_hodgman", "clip_polygon_to_rect",
           "antialiased_line", "area_coverage", "line_rectangle", "fill_polygon",
           "polygon_edges", "point_in_polygon", "is_convex", "is_monotone", "ear_clipping",
           "triangulate_monotone", "prepare_scene", "z_buffer", "depth_sort", "scan_line",
           "warnock", "render_scene", "random_scene", "ALGORITHMS"]
