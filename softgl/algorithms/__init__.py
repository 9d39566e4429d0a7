"""The course's raster and visible-surface algorithms (Computergraphik I, §3, §4.2, §7.5)."""
from .lines import midpoint_line, double_step_line, line_density, slope_compensated_intensity
from .circles import midpoint_circle, circle_octant, midpoint_ellipse
from .clipping import (outcode, cohen_sutherland, cohen_sutherland_many, liang_barsky,
                       liang_barsky_many, clip_line_pixels, sutherland_hodgman,
                       clip_polygon_to_rect)
from ._steps import Steps
from .antialias import antialiased_line, area_coverage, line_rectangle
from .polygons import (fill_polygon, polygon_edges, point_in_polygon, is_convex, is_monotone,
                       ear_clipping, triangulate_monotone)
from .visible_surface import (prepare_scene, z_buffer, depth_sort, scan_line, warnock,
                              render_scene, random_scene, ALGORITHMS)
