"""Rasterizers: points, lines, polygons."""
