"""The figure functions and the ``softgl figures`` command (softgl.figures)."""
import numpy as np
from PIL import Image

from softgl import figures
from softgl.algorithms import figures as af
from softgl.algorithms import midpoint_circle, midpoint_line
from softgl.color import figures as cf


def filled_cells(image, pixels, scale, top):
    """Which grid cells of a pixel figure are mostly the pixel colour."""
    a = np.asarray(image).astype(int)
    allp = np.asarray(pixels)
    x_lo = allp[:, 0].min() - 1
    y_hi = allp[:, 1].max() + 1
    found = set()
    for x in range(x_lo, allp[:, 0].max() + 2):
        for y in range(allp[:, 1].min() - 1, y_hi + 1):
            left = 6 + (x - x_lo) * scale
            up = top + (y_hi - y) * scale
            cell = a[up + 3: up + scale - 3, left + 3: left + scale - 3]
            if (np.abs(cell - af.PIXEL).sum(axis=2) < 30).mean() > 0.5:
                found.add((x, y))
    return found


def test_line_figure_shows_exactly_the_algorithms_pixels():
    img = af.line_figure(0, 0, 9, 4, scale=20)
    pixels = midpoint_line(0, 0, 9, 4)
    assert filled_cells(img, pixels, 20, 28) == {tuple(p) for p in pixels}


def test_circle_figure_shows_the_circle_pixels():
    img = af.circle_figure(6, scale=16)
    pixels = midpoint_circle(6)
    a = np.asarray(img).astype(int)
    # octant cells are highlighted, the rest drawn in the pixel colour
    x_lo, y_hi = pixels[:, 0].min() - 1, pixels[:, 1].max() + 1
    for x, y in pixels:
        left, up = 6 + (x - x_lo) * 16, 28 + (y_hi - y) * 16
        cell = a[up + 3: up + 13, left + 3: left + 13]
        colour = af.HIGHLIGHT if (x >= 0 and y >= x) else af.PIXEL
        assert (np.abs(cell - colour).sum(axis=2) < 30).mean() > 0.4, (x, y)


def test_cmy_cube_is_the_complement_of_the_rgb_cube():
    rgb = np.asarray(cf.rgb_cube_figure(120)).astype(int)[34:]
    cmy = np.asarray(cf.cmy_cube_figure(120)).astype(int)[34:]
    solid = np.any(rgb != 255, axis=2) & np.any(cmy != 255, axis=2)
    assert solid.sum() > 3000
    assert np.abs(cmy[solid] - (255 - rgb[solid])).max() <= 1


def test_hexcone_and_cie_diagram_colours():
    hexcone = np.asarray(cf.hsv_hexcone_figure(160)).astype(int)
    for channel in range(3):
        others = [c for c in range(3) if c != channel]
        pure = (hexcone[..., channel] >= 245) & (hexcone[..., others].max(axis=2) <= 25)
        assert pure.any(), channel                       # every primary hue appears
    cie = np.asarray(cf.cie_diagram_figure(300)).astype(int)
    margin, scale = 40, 300 / 0.9
    def at(x, y):
        return cie[int(margin + 300 - y * scale), int(margin + x * scale)]
    g = at(0.2, 0.65)
    assert g[1] > g[0] + 60 and g[1] > g[2] + 60          # green corner is green
    b = at(0.17, 0.05)
    assert b[2] > b[1] + 60                                # blue corner is blue


def test_command_writes_pngs(tmp_path, capsys):
    assert figures.main(["--list"]) == 0
    assert "cie_xy" in capsys.readouterr().out
    assert figures.main([str(tmp_path), "--only", "line_midpoint", "halftone_levels", "warnock"]) == 0
    for name in ("line_midpoint", "halftone_levels", "warnock"):
        with Image.open(tmp_path / f"{name}.png") as im:
            assert im.size[0] > 100 and im.mode == "RGB"
    assert figures.main([str(tmp_path), "--only", "no_such_figure"]) == 2
    assert not (tmp_path / "no_such_figure.png").exists()


def test_all_figures_render(tmp_path):
    paths = figures.write_figures(tmp_path)
    assert [p.stem for p in paths] == list(figures.FIGURES)
