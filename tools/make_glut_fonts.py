"""Generate softgl/GLUT/bitmap_fonts_data.npz: GLUT's seven bitmap fonts from the X11 fonts.

GLUT's bitmap fonts are the X11 fonts named by these XLFDs (as in freeglut's font tables):

    GLUT_BITMAP_8_BY_13         -misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1
    GLUT_BITMAP_9_BY_15         -misc-fixed-medium-r-normal--15-140-75-75-C-90-iso8859-1
    GLUT_BITMAP_HELVETICA_10    -adobe-helvetica-medium-r-normal--10-100-75-75-p-56-iso8859-1
    GLUT_BITMAP_HELVETICA_12    -adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1
    GLUT_BITMAP_HELVETICA_18    -adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1
    GLUT_BITMAP_TIMES_ROMAN_10  -adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1
    GLUT_BITMAP_TIMES_ROMAN_24  -adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1

This script reads them from Debian's xfonts-base (misc) and xfonts-75dpi (adobe) PCF files
and lays every character out as GLUT does, so that glBitmap puts text on the same pixels:

  * each character is a cell `advance` pixels wide and `height` = max ascent + max
    descent + 1 rows high (over all glyphs of the font), drawn with
    glBitmap(advance, height, 0, descent + 1, advance, 0, bits): the baseline is row
    descent + 1, and ink left of the origin or right of the advance is clipped;
  * rows are stored bottom row first, each row padded to whole bytes, most significant
    bit leftmost (GL_UNPACK_LSB_FIRST false, alignment 1);
  * codes the font has no glyph for are empty cells as wide as the space;
  * the Adobe fonts show, as the X11 fonts GLUT was made from did, the right single quote
    at 0x27, the minus sign at 0x2D and the left single quote at 0x60 (U+2019, U+2212,
    U+2018, taken from the same font's ISO 10646 file).

It also writes softgl/GLUT/LICENSE-bitmap-fonts.txt from the packages' copyright files.

    apt-get install xfonts-base xfonts-75dpi
    python tools/make_glut_fonts.py
"""
import gzip
import struct
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "softgl" / "GLUT" / "bitmap_fonts_data.npz"
LICENSE_OUT = ROOT / "softgl" / "GLUT" / "LICENSE-bitmap-fonts.txt"
X11 = Path("/usr/share/fonts/X11")
COPYRIGHTS = [("xfonts-base", Path("/usr/share/doc/xfonts-base/copyright")),
              ("xfonts-75dpi", Path("/usr/share/doc/xfonts-75dpi/copyright"))]

# key: (XLFD, PCF file, ISO 10646 file for the remapped codes or None)
FONTS = {
    "fixed8x13": ("-misc-fixed-medium-r-normal--13-120-75-75-C-80-iso8859-1",
                  "misc/8x13-ISO8859-1.pcf.gz", None),
    "fixed9x15": ("-misc-fixed-medium-r-normal--15-140-75-75-C-90-iso8859-1",
                  "misc/9x15-ISO8859-1.pcf.gz", None),
    "helvetica10": ("-adobe-helvetica-medium-r-normal--10-100-75-75-p-56-iso8859-1",
                    "75dpi/helvR10-ISO8859-1.pcf.gz", "75dpi/helvR10.pcf.gz"),
    "helvetica12": ("-adobe-helvetica-medium-r-normal--12-120-75-75-p-67-iso8859-1",
                    "75dpi/helvR12-ISO8859-1.pcf.gz", "75dpi/helvR12.pcf.gz"),
    "helvetica18": ("-adobe-helvetica-medium-r-normal--18-180-75-75-p-98-iso8859-1",
                    "75dpi/helvR18-ISO8859-1.pcf.gz", "75dpi/helvR18.pcf.gz"),
    "times10": ("-adobe-times-medium-r-normal--10-100-75-75-p-54-iso8859-1",
                "75dpi/timR10-ISO8859-1.pcf.gz", "75dpi/timR10.pcf.gz"),
    "times24": ("-adobe-times-medium-r-normal--24-240-75-75-p-124-iso8859-1",
                "75dpi/timR24-ISO8859-1.pcf.gz", "75dpi/timR24.pcf.gz"),
}
ADOBE_REMAP = {0x27: 0x2019, 0x2D: 0x2212, 0x60: 0x2018}

# PCF table types and format bits (X11 pcf.h)
PCF_PROPERTIES, PCF_METRICS, PCF_BITMAPS, PCF_BDF_ENCODINGS = 1 << 0, 1 << 2, 1 << 3, 1 << 5
PCF_COMPRESSED_METRICS = 0x100
PCF_BYTE_MSB, PCF_BIT_MSB = 1 << 2, 1 << 3


def read_pcf(path):
    """Parse a (gzipped) PCF font: (properties, glyphs, encoding {code: glyph index}).

    Each glyph is a dict of lsb, rsb, advance, ascent, descent (X metrics) and `bits`, a
    bool array of (ascent + descent) rows, top row first, (rsb - lsb) columns."""
    raw = gzip.open(path).read() if str(path).endswith(".gz") else Path(path).read_bytes()
    if raw[:4] != b"\x01fcp":
        raise ValueError("%s is not a PCF font" % path)
    (count,) = struct.unpack_from("<i", raw, 4)
    toc = {}
    for i in range(count):
        kind, fmt, size, offset = struct.unpack_from("<iiii", raw, 8 + 16 * i)
        toc[kind] = offset

    def table(kind):
        offset = toc[kind]
        (fmt,) = struct.unpack_from("<i", raw, offset)
        return fmt, (">" if fmt & PCF_BYTE_MSB else "<"), offset + 4

    fmt, e, p = table(PCF_PROPERTIES)
    (nprops,) = struct.unpack_from(e + "i", raw, p)
    p += 4
    entries = [struct.unpack_from(e + "ibi", raw, p + 9 * i) for i in range(nprops)]
    p += 9 * nprops + ((4 - nprops % 4) % 4)
    (string_size,) = struct.unpack_from(e + "i", raw, p)
    strings = raw[p + 4:p + 4 + string_size]

    def cstr(o):
        return strings[o:strings.index(b"\0", o)].decode("latin-1")
    props = {cstr(name): (cstr(value) if is_str else value) for name, is_str, value in entries}

    fmt, e, p = table(PCF_METRICS)
    if fmt & PCF_COMPRESSED_METRICS:
        (n,) = struct.unpack_from(e + "h", raw, p)
        metrics = np.frombuffer(raw, np.uint8, 5 * n, p + 2).reshape(n, 5).astype(int) - 0x80
    else:
        (n,) = struct.unpack_from(e + "i", raw, p)
        metrics = np.frombuffer(raw, np.dtype(e + "i2"), 6 * n, p + 4).reshape(n, 6)[:, :5]

    fmt, e, p = table(PCF_BITMAPS)
    (n_bitmaps,) = struct.unpack_from(e + "i", raw, p)
    offsets = np.frombuffer(raw, np.dtype(e + "i4"), n_bitmaps, p + 4)
    p += 4 + 4 * n_bitmaps + 16
    pad = 1 << (fmt & 3)
    unit = 1 << ((fmt >> 4) & 3)
    msbit, msbyte = bool(fmt & PCF_BIT_MSB), bool(fmt & PCF_BYTE_MSB)
    glyphs = []
    for i, (lsb, rsb, advance, ascent, descent) in enumerate(metrics.tolist()):
        width, height = rsb - lsb, ascent + descent
        stride = -(-(-(-width // 8)) // pad) * pad
        rows = np.frombuffer(raw, np.uint8, stride * height, p + int(offsets[i]))
        rows = rows.reshape(height, stride)
        if unit > 1 and msbit != msbyte:          # bytes of a scan unit in the other order
            rows = rows.reshape(height, -1, unit)[:, :, ::-1].reshape(height, stride)
        bits = np.unpackbits(rows, axis=1, bitorder="big" if msbit else "little")[:, :width]
        glyphs.append(dict(lsb=lsb, rsb=rsb, advance=advance, ascent=ascent,
                           descent=descent, bits=bits.astype(bool)))

    fmt, e, p = table(PCF_BDF_ENCODINGS)
    min2, max2, min1, max1, _default = struct.unpack_from(e + "5h", raw, p)
    n2 = max2 - min2 + 1
    index = np.frombuffer(raw, np.dtype(e + "u2"), n2 * (max1 - min1 + 1), p + 10)
    encoding = {(min1 + k // n2) * 256 + min2 + k % n2: int(g)
                for k, g in enumerate(index.tolist()) if g != 0xFFFF}
    return props, glyphs, encoding


def glut_cell(glyph, max_descent, height):
    """The glyph as a GLUT cell: (advance, height) bits, row 0 = bottom row."""
    width = glyph["advance"]
    cell = np.zeros((height, max(width, 0)), bool)
    bits = glyph["bits"]
    for r, c in zip(*np.nonzero(bits)):
        x = glyph["lsb"] + c
        row = glyph["ascent"] - 1 - r + max_descent + 1      # row above the cell bottom
        if 0 <= x < width and 0 <= row < height:
            cell[row, x] = True
    return cell


def pack_rows(cell):
    """Rows bottom first, MSB leftmost, each padded to whole bytes."""
    if cell.shape[1] == 0:
        return b""
    return np.packbits(cell, axis=1, bitorder="big").tobytes()


def build_font(key):
    xlfd, path, unicode_path = FONTS[key]
    props, glyphs, encoding = read_pcf(X11 / path)
    if props.get("FONT", "").lower() != xlfd.lower():
        raise SystemExit("%s: expected %s, found %s" % (path, xlfd, props.get("FONT")))
    max_ascent = max(g["ascent"] for g in glyphs)
    max_descent = max(g["descent"] for g in glyphs)
    height = max_ascent + max_descent + 1
    chars = {code: glyphs[i] for code, i in encoding.items() if code < 256}
    if unicode_path:
        _, uglyphs, uencoding = read_pcf(X11 / unicode_path)
        for code, uni in ADOBE_REMAP.items():
            chars[code] = uglyphs[uencoding[uni]]
    space = chars[0x20]["advance"]
    widths = np.zeros(256, np.uint8)
    blobs = []
    for code in range(256):
        if code in chars:
            cell = glut_cell(chars[code], max_descent, height)
        else:
            cell = np.zeros((height, space), bool)
        widths[code] = cell.shape[1]
        blobs.append(pack_rows(cell))
    offsets = np.cumsum([0] + [len(b) for b in blobs]).astype(np.int32)
    return {
        key + "_meta": np.array([height, 0, max_descent + 1], np.int32),
        key + "_width": widths,
        key + "_offset": offsets,
        key + "_bits": np.frombuffer(b"".join(blobs), np.uint8),
        key + "_xlfd": np.array(xlfd),
    }


def write_license():
    parts = ["Licence notices of the X11 bitmap fonts in bitmap_fonts_data.npz",
             "=" * 64, "",
             "bitmap_fonts_data.npz is generated by tools/make_glut_fonts.py from the fonts",
             "" + ", ".join(v[0] for v in FONTS.values()),
             "as shipped by Debian's xfonts-base (misc-fixed, public domain) and xfonts-75dpi",
             "(font-adobe-75dpi).  The packages' copyright files follow in full.", ""]
    for package, path in COPYRIGHTS:
        parts += ["-" * 72, "Debian package %s: %s" % (package, path), "-" * 72,
                  path.read_text(encoding="utf-8", errors="replace"), ""]
    LICENSE_OUT.write_text("\n".join(parts), encoding="utf-8")


def main():
    missing = [str(X11 / p) for _, p, u in FONTS.values() for p in (p, u) if p and
               not (X11 / p).exists()]
    if missing:
        raise SystemExit("missing fonts (apt-get install xfonts-base xfonts-75dpi):\n  "
                         + "\n  ".join(missing))
    data = {}
    for key in FONTS:
        data.update(build_font(key))
        meta = data[key + "_meta"]
        print("%-12s height %2d  yorig %d  %5d bytes" % (key, meta[0], meta[2],
                                                       len(data[key + "_bits"])))
    np.savez_compressed(OUT, **data)
    write_license()
    print("wrote", OUT.relative_to(ROOT), "and", LICENSE_OUT.relative_to(ROOT))


if __name__ == "__main__":
    sys.exit(main())
