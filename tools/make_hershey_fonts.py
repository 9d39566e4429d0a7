"""Generate softgl/GLUT/stroke_fonts_data.npz: GLUT_STROKE_ROMAN and GLUT_STROKE_MONO_ROMAN.

GLUT's two stroke fonts are Dr. A. V. Hershey's "Roman Simplex" glyphs (public-domain data,
NBS 1967) placed in a font 152.381 units high: the Hershey cap line (y = -12) is at 100,
the base line (y = 9) at 0, so one Hershey unit is 100/21 units, the font reaching from
-33.333 (y = 16) to 119.048 (y = -16).  GLUT_STROKE_ROMAN is proportional,
GLUT_STROKE_MONO_ROMAN gives every character 104.762 units.

Sources:
  * strokes: Debian's hershey-fonts-data, /usr/share/hershey-fonts/rowmans.jhf (Roman
    Simplex in James Hurt's format, characters 32..127 in order);
  * GLUT's placement of each glyph: the x of its leftmost ink and its advance width, as
    GLUT's fonts have them (METRICS below; the mono advances are all 104.762);
  * eight characters for which GLUT's fonts show glyphs other than rowmans.jhf's
    (straight apostrophe, centred asterisk, short slash, small at-sign, wedge caret,
    bar underscore, grave accent, and a slashed circle at 127): GLUT_GLYPHS below, in
    Hershey units.
Coordinates are computed as GLUT's tables hold them: rounded to 4 decimals, then to 6
significant digits, then to float.

Also writes softgl/GLUT/LICENSE-stroke-fonts.txt (the Hershey data's conditions).

    apt-get install hershey-fonts-data
    python tools/make_hershey_fonts.py
"""
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "softgl" / "GLUT" / "stroke_fonts_data.npz"
LICENSE_OUT = ROOT / "softgl" / "GLUT" / "LICENSE-stroke-fonts.txt"
SOURCE = Path("/usr/share/hershey-fonts/rowmans.jhf")
COPYRIGHT = Path("/usr/share/doc/hershey-fonts-data/copyright")

UNIT = 100.0 / 21.0          # font units per Hershey unit
BASE_LINE = 9                # Hershey y of the base line (y grows downwards there)
FONT_HEIGHT = "152.381"
QUANTITY = 128
MONO_ADVANCE = "104.762"
SPACE_ADVANCE = "104.762"

# GLUT_STROKE_ROMAN: char -> (x of the leftmost ink, advance)
ROMAN_METRICS = {
    33: (8.62, 26.6238), 34: (4.02, 51.4352), 35: (3.2, 79.4886), 36: (4.82, 76.2067),
    37: (6.36, 96.5743), 38: (5.98, 101.758), 39: (4.44, 13.62), 40: (7.58, 47.1733),
    41: (5.28, 47.5333), 42: (6.96, 59.439), 43: (5.98, 97.2543), 44: (8.76, 26.0638),
    45: (7.38, 100.754), 46: (8.34, 26.4838), 47: (7.24, 82.1067), 48: (4.98, 77.0667),
    49: (11.82, 66.5295), 50: (5.42, 77.6467), 51: (5, 77.0467), 52: (3.88, 80.1686),
    53: (4.86, 77.6867), 54: (5.58, 73.8048), 55: (5.56, 77.2267), 56: (5.6, 77.6667),
    57: (6.6, 74.0648), 58: (9.32, 26.2238), 59: (8.2, 26.3038), 60: (3.06, 81.6105),
    61: (5.7, 97.2543), 62: (2.78, 81.6105), 63: (8.42, 73.9029), 64: (6.36, 74.3648),
    65: (2.5, 80.4905), 66: (11.42, 83.6267), 67: (6.66, 84.4886), 68: (11.96, 85.2867),
    69: (11.42, 78.1848), 70: (11.42, 78.7448), 71: (7.06, 89.7686), 72: (11.42, 89.0867),
    73: (10.86, 21.3), 74: (2.5, 59.999), 75: (11.28, 79.3267), 76: (11.68, 71.3229),
    77: (10.86, 97.2105), 78: (11.14, 88.8067), 79: (6.24, 88.8305), 80: (12.1, 85.6667),
    81: (5.3, 88.0905), 82: (11.68, 82.3667), 83: (8, 80.8267), 84: (2.36, 71.9467),
    85: (11.54, 89.4867), 86: (2.36, 81.6105), 87: (2.22, 100.518), 88: (2.5, 72.3667),
    89: (1.52, 79.6505), 90: (2.5, 73.7467), 91: (7.78, 46.1133), 92: (5.84, 78.2067),
    93: (4.44, 46.3933), 94: (5.98, 90.2305), 95: (-1.1, 104.062), 96: (28.26, 83.5714),
    97: (6.68, 66.6029), 98: (8.76, 70.4629), 99: (5.52, 68.9229), 100: (4.64, 70.2629),
    101: (5.72, 68.5229), 102: (0.68, 38.6552), 103: (5.36, 70.9829), 104: (9.6, 71.021),
    105: (10.02, 28.8638), 106: (-1.66, 36.2314), 107: (9.6, 62.521), 108: (10.02, 19.34),
    109: (9.6, 123.962), 110: (9.18, 70.881), 111: (4.98, 71.7448), 112: (9.46, 70.8029),
    113: (4.84, 70.7429), 114: (9.46, 49.4952), 115: (4.7, 62.321), 116: (0.54, 39.3152),
    117: (9.46, 71.161), 118: (1.8, 60.6029), 119: (2.5, 80.4905), 120: (1.66, 56.401),
    121: (1.8, 66.0648), 122: (4.44, 61.821), 123: (7.38, 41.6295), 124: (11.54, 23.78),
    125: (9.18, 41.4695), 126: (2.92, 91.2743), 127: (0, 66.6667),
}

# GLUT_STROKE_MONO_ROMAN: char -> x of the leftmost ink (the glyph is centred in its cell)
MONO_LEFT = {
    33: 47.6191, 34: 33.3334, 35: 16.6667, 36: 19.0476, 37: 9.5238, 38: 4.7619,
    39: 52.381, 40: 35.7143, 41: 35.7143, 42: 28.5715, 43: 9.5238, 44: 47.6191,
    45: 9.5238, 46: 47.6191, 47: 19.0476, 48: 19.0476, 49: 40.4762, 50: 19.0476,
    51: 19.0476, 52: 16.6667, 53: 19.0476, 54: 21.4286, 55: 19.0476, 56: 19.0476,
    57: 21.4286, 58: 47.6191, 59: 47.6191, 60: 14.2857, 61: 9.5238, 62: 14.2857,
    63: 23.8095, 64: 21.4286, 65: 14.2857, 66: 19.0476, 67: 16.6667, 68: 19.0476,
    69: 21.4286, 70: 21.4286, 71: 16.6667, 72: 19.0476, 73: 52.381, 74: 28.5715,
    75: 19.0476, 76: 23.8095, 77: 14.2857, 78: 19.0476, 79: 14.2857, 80: 19.0476,
    81: 14.2857, 82: 19.0476, 83: 19.0476, 84: 19.0476, 85: 19.0476, 86: 14.2857,
    87: 4.7619, 88: 19.0476, 89: 14.2857, 90: 19.0476, 91: 35.7143, 92: 19.0476,
    93: 35.7143, 94: 14.2857, 95: 0, 96: 38.0953, 97: 23.8095, 98: 23.8095,
    99: 23.8095, 100: 23.8095, 101: 23.8095, 102: 33.3334, 103: 23.8095, 104: 26.1905,
    105: 47.6191, 106: 38.0953, 107: 26.1905, 108: 52.381, 109: 0, 110: 26.1905,
    111: 21.4286, 112: 23.8095, 113: 23.8095, 114: 33.3334, 115: 26.1905, 116: 33.3334,
    117: 26.1905, 118: 23.8095, 119: 14.2857, 120: 26.1905, 121: 21.4286, 122: 26.1905,
    123: 40.4762, 124: 52.381, 125: 40.4762, 126: 9.5238, 127: 19.0476,
}

# Glyphs GLUT has where rowmans.jhf has others: strokes in Hershey units (y down).
GLUT_GLYPHS = {
    39: [[(0, -12), (0, -5)]],
    42: [[(5, -6), (5, 6)], [(0, -3), (10, 3)], [(10, -3), (0, 3)]],
    47: [[(0, 12), (14, -12)]],
    64: [[(9, -2), (7, -3), (5, -3), (4, -1), (4, 0), (5, 2), (7, 2), (9, 1)],
         [(9, -3), (9, 1), (10, 2), (12, 2), (13, 0), (13, -1), (12, -4), (10, -6), (7, -7),
          (6, -7), (3, -6), (1, -4), (0, -1), (0, 0), (1, 3), (3, 5), (6, 6), (7, 6),
          (10, 5)]],
    94: [[(8, -14), (0, 0)], [(8, -14), (16, 0)]],
    95: [[(0, 16), (22, 16), (22, 15), (0, 15), (0, 16)]],
    96: [[(1, -12), (6, -6)], [(1, -12), (0, -11), (6, -6)]],
    127: [[(11, -12), (3, 16)],
          [(6, -5), (3, -4), (1, -2), (0, 1), (0, 4), (1, 6), (3, 8), (6, 9), (8, 9), (11, 8),
           (13, 6), (14, 3), (14, 0), (13, -2), (11, -4), (8, -5), (6, -5)]],
}


def read_jhf(path):
    """Glyphs of a Hershey .jhf file in order: list of stroke lists of (x, y) ints."""
    glyphs = []
    pending = ""
    for line in Path(path).read_text(encoding="ascii").splitlines():
        pending += line
        if len(pending) < 8:
            continue
        count = int(pending[5:8])
        body = pending[8:]
        if len(body) < 2 * count:                 # glyph continues on the next line
            continue
        pairs = [body[i:i + 2] for i in range(0, 2 * count, 2)]
        strokes = [[]]
        for pair in pairs[1:]:                    # the first pair is the left/right bound
            if pair == " R":
                strokes.append([])
            else:
                strokes[-1].append((ord(pair[0]) - ord("R"), ord(pair[1]) - ord("R")))
        glyphs.append([s for s in strokes if s])
        pending = ""
    return glyphs


def glut_value(v):
    """A coordinate as GLUT's tables hold it: 4 decimals, then 6 significant digits."""
    return float("%.6g" % round(v, 4))


def place(strokes, left):
    """Hershey strokes -> font coordinates with the leftmost ink at x = left."""
    x_min = min(x for s in strokes for x, _ in s)
    return [[(glut_value(left + (x - x_min) * UNIT), glut_value((BASE_LINE - y) * UNIT))
             for x, y in s] for s in strokes]


def build(glyphs, key, metrics):
    """Flat arrays of one font: per char its strips, per strip its vertices."""
    advance = np.zeros(QUANTITY, np.float32)
    present = np.zeros(QUANTITY, bool)
    char_strips, strip_verts, verts = [0], [0], []
    for code in range(QUANTITY):
        strips = []
        if code == 32:
            present[code], advance[code] = True, float(SPACE_ADVANCE)
        elif code in metrics:
            left, adv = metrics[code]
            source = GLUT_GLYPHS.get(code) or glyphs[code - 32]
            strips = place(source, left)
            present[code], advance[code] = True, adv
        for s in strips:
            verts += s
            strip_verts.append(len(verts))
        char_strips.append(len(strip_verts) - 1)
    return {
        key + "_advance": advance, key + "_present": present,
        key + "_char_strips": np.array(char_strips, np.int32),
        key + "_strip_vertices": np.array(strip_verts, np.int32),
        key + "_vertices": np.array(verts, np.float32).reshape(-1, 2),
        key + "_height": np.float32(FONT_HEIGHT),
    }


def write_license():
    text = COPYRIGHT.read_text(encoding="utf-8")
    start = text.index("Files: hershey-fonts/*.jhf")
    end = text.index("License: GPL-2+", start + 30)
    LICENSE_OUT.write_text(
        "Stroke fonts in stroke_fonts_data.npz\n=====================================\n\n"
        "stroke_fonts_data.npz is generated by tools/make_hershey_fonts.py from rowmans.jhf\n"
        "of Debian's hershey-fonts-data package, whose copyright file says of that data:\n\n"
        + text[start:end].rstrip() + "\n\n"
        "Acknowledgements, as the conditions above require:\n"
        "  - The Hershey Fonts were originally created by Dr. A. V. Hershey while working\n"
        "    at the U. S. National Bureau of Standards.\n"
        "  - The format of the Font data in this distribution was originally created by\n"
        "    James Hurt, Cognition, Inc., 900 Technology Park Drive, Billerica, MA 01821.\n\n"
        "The placement of the glyphs (left edge and advance of each character) and the eight\n"
        "glyphs listed in the generator follow GLUT's stroke fonts (freeglut, MIT licence).\n",
        encoding="utf-8")


def main():
    if not SOURCE.exists():
        raise SystemExit("missing %s (apt-get install hershey-fonts-data)" % SOURCE)
    glyphs = read_jhf(SOURCE)
    if len(glyphs) != 96:
        raise SystemExit("%s: expected 96 glyphs (32..127), found %d" % (SOURCE, len(glyphs)))
    mono = {c: (left, float(MONO_ADVANCE)) for c, left in MONO_LEFT.items()}
    data = {}
    data.update(build(glyphs, "roman", ROMAN_METRICS))
    data.update(build(glyphs, "mono_roman", mono))
    np.savez_compressed(OUT, **data)
    write_license()
    for key in ("roman", "mono_roman"):
        print("%-10s %3d chars  %4d strips  %5d vertices"
              % (key, data[key + "_present"].sum(), len(data[key + "_strip_vertices"]) - 1,
                 len(data[key + "_vertices"])))
    print("wrote", OUT.relative_to(ROOT), "and", LICENSE_OUT.relative_to(ROOT))


if __name__ == "__main__":
    sys.exit(main())
