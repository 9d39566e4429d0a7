"""GLUT bitmap and stroke fonts (softgl.GLUT.fonts): tables against freeglut, GL calls.

The freeglut oracle is tests/data/glut_freeglut_reference.npz (tools/check_glut_shapes.py
--write-reference): every bitmap character as freeglut 3.4 draws it on Mesa (pixels around
the raster position), its widths and heights, and every stroke character's line segments
captured through GL feedback.  Nothing here draws with softgl.GL; a recording stand-in
checks the GL calls.
"""
from pathlib import Path

import numpy as np
import pytest

from softgl.GLUT import fonts as F

REFERENCE = Path(__file__).parent / "data" / "glut_freeglut_reference.npz"
CELL, ORIGIN = 32, 8

BITMAP = {"fixed8x13": F.GLUT_BITMAP_8_BY_13, "fixed9x15": F.GLUT_BITMAP_9_BY_15,
          "helvetica10": F.GLUT_BITMAP_HELVETICA_10, "helvetica12": F.GLUT_BITMAP_HELVETICA_12,
          "helvetica18": F.GLUT_BITMAP_HELVETICA_18, "times10": F.GLUT_BITMAP_TIMES_ROMAN_10,
          "times24": F.GLUT_BITMAP_TIMES_ROMAN_24}
STROKE = {"roman": F.GLUT_STROKE_ROMAN, "mono_roman": F.GLUT_STROKE_MONO_ROMAN}

# Characters whose glyph differs from freeglut's tables: freeglut's came from the XFree86
# 4.3 versions of these X11 fonts, Debian's are newer (misc-fixed redrawn; three Adobe
# glyphs moved by a pixel).  Widths, heights and origins agree for every character.
GLYPHS_NEWER_THAN_FREEGLUT = {
    "fixed8x13": [39, 42, 45, 66, 68, 96, 168, 207, 214, 217, 224, 225, 226, 227, 228, 232,
                  233, 234, 235, 236, 237, 238, 239, 241, 242, 243, 244, 245, 246, 249, 250,
                  251, 252, 253, 255],
    "fixed9x15": [36, 39, 42, 55, 66, 68, 69, 70, 96, 208],
    "helvetica10": [96], "helvetica12": [], "helvetica18": [], "times10": [96],
    "times24": [39, 47, 96],
}


@pytest.fixture(scope="module")
def reference():
    with np.load(REFERENCE) as data:
        return {k: data[k] for k in data.files}


def render_bitmap_char(font, code):
    """What glBitmap makes of the character at raster position (ORIGIN, ORIGIN)."""
    t = F.font_tables(font)
    out = np.zeros((CELL, CELL), bool)
    cell = t.cell(code)
    x0, y0 = ORIGIN - t.xorig, ORIGIN - t.yorig
    out[y0:y0 + cell.shape[0], x0:x0 + cell.shape[1]] = cell
    return out


@pytest.mark.parametrize("key", sorted(BITMAP))
def test_bitmap_font_matches_freeglut(reference, key):
    font = BITMAP[key]
    theirs = np.unpackbits(reference["bitmap:%s:masks" % key], axis=-1)[..., :CELL].astype(bool)
    differ = [c for c in range(1, 256)
              if not np.array_equal(render_bitmap_char(font, c), theirs[c])]
    assert differ == GLYPHS_NEWER_THAN_FREEGLUT[key]
    widths = reference["bitmap:%s:widths" % key]
    assert [F.glutBitmapWidth(font, c) for c in range(256)] == widths.tolist()
    assert F.glutBitmapHeight(font) == int(reference["bitmap:%s:height" % key])


def test_bitmap_font_layout():
    """Cells: advance wide, max ascent + max descent + 1 high, baseline at row descent+1."""
    t = F.font_tables(F.GLUT_BITMAP_8_BY_13)
    assert (t.height, t.xorig, t.yorig) == (14, 0, 3)
    assert t.xlfd == "-misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1"
    a = t.cell(ord("A"))
    assert a.shape == (14, 8)
    assert not a[:3].any() and a[3].any()                 # 'A' stands on the baseline
    g = t.cell(ord("g"))
    assert g[1].any() and not g[0].any()                  # descender to row 1
    assert F.font_tables(F.GLUT_BITMAP_HELVETICA_18).xlfd == \
        "-adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1"
    assert F.font_tables(F.GLUT_BITMAP_TIMES_ROMAN_24).xlfd == \
        "-adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1"


def feedback_segments(fb):
    segs, i = [], 0
    while i < len(fb):
        assert int(fb[i]) in (0x0702, 0x0707)
        segs.append(fb[i + 1:i + 7].reshape(2, 3)[:, :2])
        i += 7
    return np.array(segs).reshape(-1, 2, 2)


@pytest.mark.parametrize("key", sorted(STROKE))
def test_stroke_font_matches_freeglut(reference, key):
    font = STROKE[key]
    t = F.font_tables(font)
    fb, offsets = reference["stroke:%s:feedback" % key], reference["stroke:%s:offsets" % key]
    advance = reference["stroke:%s:advance" % key]
    worst = np.zeros(2)
    for c in range(128):
        theirs = feedback_segments(fb[offsets[c]:offsets[c + 1]])
        mine = np.array([[strip[k], strip[k + 1]] for strip in t.strips[c]
                         for k in range(len(strip) - 1)]).reshape(-1, 2, 2)
        assert mine.shape == theirs.shape, c
        if len(mine):
            worst = np.maximum(worst, np.abs(mine - theirs).reshape(-1, 2).max(axis=0))
        assert np.float32(F.glutStrokeWidthf(font, c)) == advance[c]
    # x exact but for rounding in the 4th decimal of a few mono glyphs (GLUT's tables were
    # rounded differently there); y to the feedback's window-height rounding
    assert worst[0] < (1e-5 if key == "roman" else 1.1e-4) and worst[1] < 4e-5
    assert np.float32(F.glutStrokeHeight(font)) == reference["stroke:%s:height" % key]


def test_stroke_font_metrics():
    roman, mono = F.GLUT_STROKE_ROMAN, F.GLUT_STROKE_MONO_ROMAN
    assert F.glutStrokeHeight(roman) == float(np.float32(152.381))
    assert F.glutStrokeWidthf(roman, "!") == float(np.float32(26.6238))
    assert F.glutStrokeWidth(roman, "!") == 27                      # rounded, as freeglut
    assert {F.glutStrokeWidthf(mono, c) for c in range(32, 128)} == {float(np.float32(104.762))}
    # the cap line is at 100 units, the font spans -33.333 .. 119.048
    ys = [y for c in range(128) for s in F.font_tables(roman).strips[c] for _, y in s]
    assert np.isclose(min(ys), -33.3333, atol=1e-4) and np.isclose(max(ys), 119.048, atol=1e-4)
    top_of_H = max(y for s in F.font_tables(roman).strips[ord("H")] for _, y in s)
    assert top_of_H == 100.0
    assert F.glutStrokeWidthf(roman, 0) == 0.0 and F.glutStrokeWidthf(roman, 200) == 0.0
    assert F.glutStrokeLengthf(roman, "!!\n!") == float(np.float32(2 * np.float32(26.6238)))
    assert F.glutStrokeLength(mono, "abc") == 314


# --------------------------------------------------------------------------- GL calls
class RecordingGL:
    """A GL stand-in that records calls; glGetIntegerv returns a fixed unpack state."""

    STATE = {0x0CF0: 1, 0x0CF1: 1, 0x0CF2: 7, 0x0CF3: 2, 0x0CF4: 3, 0x0CF5: 4}

    def __init__(self):
        self.calls = []

    def glGetIntegerv(self, pname):
        self.calls.append(("glGetIntegerv", (pname,)))
        return np.array([self.STATE[pname]], np.int32)

    def __getattr__(self, name):
        def call(*args):
            self.calls.append((name, args))
        return call


@pytest.fixture
def gl(monkeypatch):
    rec = RecordingGL()
    monkeypatch.setattr(F, "_gl_module", rec)
    return rec


def test_bitmap_character_saves_sets_and_restores_unpack_state(gl):
    F.glutBitmapCharacter(F.GLUT_BITMAP_HELVETICA_12, "A")
    stores = [c[1] for c in gl.calls if c[0] == "glPixelStorei"]
    assert stores[:6] == [(0x0CF0, 0), (0x0CF1, 0), (0x0CF2, 0), (0x0CF3, 0), (0x0CF4, 0),
                          (0x0CF5, 1)]
    assert stores[6:] == sorted(RecordingGL.STATE.items())
    bitmaps = [c[1] for c in gl.calls if c[0] == "glBitmap"]
    t = F.font_tables(F.GLUT_BITMAP_HELVETICA_12)
    w = t.widths[65]
    assert bitmaps == [(w, 16, 0, 4, float(w), 0.0, t.bits[65])]
    assert len(t.bits[65]) == 16 * ((w + 7) // 8)


def test_bitmap_character_forms_and_range(gl):
    for ch in (65, "A", b"A", np.int32(65)):
        F.glutBitmapCharacter(F.GLUT_BITMAP_8_BY_13, ch)
    assert len([c for c in gl.calls if c[0] == "glBitmap"]) == 4
    gl.calls.clear()
    for ch in (0, 256, -5):
        F.glutBitmapCharacter(F.GLUT_BITMAP_8_BY_13, ch)         # skipped, as in freeglut
    assert gl.calls == []
    with pytest.raises(ValueError):
        F.glutBitmapCharacter(F.GLUT_BITMAP_8_BY_13, "AB")
    with pytest.raises(TypeError):
        F.glutBitmapCharacter(F.GLUT_BITMAP_8_BY_13, 65.0)
    with pytest.raises(ValueError):
        F.glutBitmapCharacter(F.GLUT_STROKE_ROMAN, 65)           # wrong kind of font
    with pytest.raises(ValueError):
        F.glutBitmapCharacter(42, 65)


def test_bitmap_string_newline_and_nul(gl):
    font = F.GLUT_BITMAP_9_BY_15
    F.glutBitmapString(font, "ab\ncd\0ignored")
    bitmaps = [c[1] for c in gl.calls if c[0] == "glBitmap"]
    assert len(bitmaps) == 5
    assert bitmaps[2] == (0, 0, 0.0, 0.0, -18.0, -16.0, None)     # back 2 chars, down a line
    assert [b[4] for b in bitmaps] == [9.0, 9.0, -18.0, 9.0, 9.0]
    gl.calls.clear()
    F.glutBitmapString(font, "")
    F.glutBitmapString(font, b"")
    assert gl.calls == []
    with pytest.raises(ValueError):
        F.glutBitmapString(font, "\u20ac")                        # not Latin-1
    with pytest.raises(TypeError):
        F.glutBitmapString(font, 12)


def test_bitmap_length_and_width():
    font = F.GLUT_BITMAP_HELVETICA_18
    w = {c: F.glutBitmapWidth(font, c) for c in "abcW"}
    assert F.glutBitmapLength(font, "ab\nabc\nW") == max(w["a"] + w["b"],
                                                         w["a"] + w["b"] + w["c"], w["W"])
    assert F.glutBitmapLength(font, b"") == 0
    assert F.glutBitmapWidth(font, 0) == 0 and F.glutBitmapWidth(font, 300) == 0
    assert F.glutBitmapLength(F.GLUT_BITMAP_8_BY_13, "\xe9\xe9") == 16    # Latin-1


def test_stroke_character_draws_line_strips_then_translates(gl):
    F.glutStrokeCharacter(F.GLUT_STROKE_ROMAN, "!")
    t = F.font_tables(F.GLUT_STROKE_ROMAN)
    names = [c[0] for c in gl.calls]
    assert names == (["glBegin", "glVertex2f", "glVertex2f", "glEnd", "glBegin"]
                     + ["glVertex2f"] * 5 + ["glEnd", "glTranslatef"])
    assert gl.calls[0] == ("glBegin", (3,))
    assert gl.calls[1] == ("glVertex2f", t.strips[33][0][0])
    assert gl.calls[-1] == ("glTranslatef", (float(np.float32(26.6238)), 0.0, 0.0))
    gl.calls.clear()
    for ch in (" ", 31, 128, -1):
        F.glutStrokeCharacter(F.GLUT_STROKE_ROMAN, ch)
    assert gl.calls == [("glTranslatef", (float(np.float32(104.762)), 0.0, 0.0))]


def test_stroke_join_dots_option(gl, monkeypatch):
    from softgl.GLUT import window
    monkeypatch.setitem(window._options, 518, 1)          # GLUT_STROKE_FONT_DRAW_JOIN_DOTS
    F.glutStrokeCharacter(F.GLUT_STROKE_ROMAN, "!")
    begins = [c[1][0] for c in gl.calls if c[0] == "glBegin"]
    assert begins == [3, 0, 3, 0]                          # strip, its points, strip, points
    assert len([c for c in gl.calls if c[0] == "glVertex2f"]) == 2 * (2 + 5)
    gl.calls.clear()
    F.glutStrokeString(F.GLUT_STROKE_ROMAN, "!")           # glutStrokeString draws no dots
    assert [c[1][0] for c in gl.calls if c[0] == "glBegin"] == [3, 3]


def test_stroke_string_newline(gl):
    F.glutStrokeString(F.GLUT_STROKE_MONO_ROMAN, "ab\nc\xff")
    moves = [c[1] for c in gl.calls if c[0] == "glTranslatef"]
    adv = float(np.float32(104.762))
    length = float(np.float32(np.float32(adv) + np.float32(adv)))
    assert moves == [(adv, 0.0, 0.0), (adv, 0.0, 0.0),
                     (-length, -float(np.float32(152.381)), 0.0), (adv, 0.0, 0.0)]


def test_font_handles_are_distinct_and_named():
    handles = list(BITMAP.values()) + list(STROKE.values())
    assert len(set(map(id, handles))) == 9
    assert repr(F.GLUT_STROKE_ROMAN) == "GLUT_STROKE_ROMAN"
    import pickle
    assert pickle.loads(pickle.dumps(F.GLUT_BITMAP_8_BY_13)) is F.GLUT_BITMAP_8_BY_13
