#!/usr/bin/env python3
"""Audit softgl.GL against the OpenGL 1.0-1.5 API as PyOpenGL exposes it.

    python tools/audit_gl_api.py            # what softgl.GL lacks, grouped, with counts
    python tools/audit_gl_api.py --all      # also list what is present
    python tools/audit_gl_api.py --json     # machine-readable

Three lists are compared with `dir(softgl.GL)` (a NullFunction counts as missing, see
softgl/GL/extensions.py):

  core        every entry point declared in /usr/include/GL/gl.h up to GL_ARB_multitexture
              (GL 1.0-1.3 and the ARB_imaging subset) and in the GL_VERSION_1_2..1_5 blocks
              of /usr/include/GL/glext.h;
  variants    every name of PyOpenGL's OpenGL.GL that is a PyOpenGL-only form of a core entry
              point: an untyped name (glColor, glVertex3, glGetDouble), a typed convenience
              form (glTexImage2Dub, glReadPixelsf, glVertexPointerd), an ARB/EXT alias --
              names that a GL 2.0+ header declares are not variants;
  extensions  the functions of the GL 1.x-era extensions that programs use (the ones
              promoted into GL 1.1-1.5, the imaging family, EXT_compiled_vertex_array and
              every extension softgl's GL_EXTENSIONS string advertises), looked up the way
              softgl.GL.<VENDOR>.<name> modules resolve them.

PyOpenGL's names come from the tools venv (.mesa-venv, see tools/mesa_common.py) or from this
interpreter if it has PyOpenGL; neither softgl nor its tests need PyOpenGL.  Exit status 1
when something is missing.
"""
import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tools"))

GL_H = Path("/usr/include/GL/gl.h")
GLEXT_H = Path("/usr/include/GL/glext.h")
GLCOREARB_H = Path("/usr/include/GL/glcorearb.h")

# GL 1.x-era extensions whose functions programs call (besides those softgl advertises)
EXTENSIONS = [
    "ARB_multitexture", "ARB_transpose_matrix", "ARB_multisample", "ARB_texture_compression",
    "ARB_point_parameters", "ARB_window_pos", "ARB_vertex_buffer_object",
    "ARB_occlusion_query", "ARB_imaging", "EXT_texture_object", "EXT_vertex_array",
    "EXT_polygon_offset", "EXT_blend_color", "EXT_blend_minmax", "EXT_blend_func_separate",
    "EXT_texture3D", "EXT_copy_texture", "EXT_subtexture", "EXT_draw_range_elements",
    "EXT_multi_draw_arrays", "EXT_fog_coord", "EXT_secondary_color", "EXT_point_parameters",
    "EXT_color_subtable", "EXT_convolution", "EXT_histogram", "SGI_color_table",
    "EXT_compiled_vertex_array",
]

# Another helper's area: reported, but marked so
TEXTURING = re.compile(r"^gl(Tex|GetTex|CopyTex|CompressedTex|GetCompressedTex|BindTexture|"
                       r"GenTextures|DeleteTextures|IsTexture|AreTexturesResident|"
                       r"PrioritizeTextures)")
TYPE_SUFFIX = r"(ub|us|ui|b|s|i|f|d|v)*"
VENDOR_SUFFIX = r"(ARB|EXT)?"


def header_functions(text):
    return re.findall(r"GLAPI\s[^;]*?\b(gl[A-Z]\w*)\s*\(", text)


def core_entry_points():
    """GL 1.0-1.5 entry points from the system headers (the GL 1.x part of gl.h, the
    GL_VERSION_1_x blocks of glext.h)."""
    gl_h = GL_H.read_text()
    core_part = gl_h[:gl_h.index("GL_ARB_multitexture")]
    names = set(header_functions(core_part))
    ext = GLEXT_H.read_text()
    for version in ("1_2", "1_3", "1_4", "1_5"):
        start = ext.index("#ifndef GL_VERSION_%s" % version)
        end = ext.index("#endif /* GL_VERSION_%s */" % version)
        names.update(header_functions(ext[start:end]))
    return names


def later_entry_points():
    """Names declared for GL 2.0 and later (they are never variants of GL 1.x names)."""
    names = set()
    ext = GLEXT_H.read_text()
    for m in re.finditer(r"#ifndef GL_VERSION_([2-9]_\d)\n(.*?)#endif /\* GL_VERSION_\1 \*/",
                         ext, re.S):
        names.update(header_functions(m.group(2)))
    if GLCOREARB_H.exists():
        names.update(header_functions(GLCOREARB_H.read_text()))
    return names - core_entry_points()


_PYOPENGL_LISTER = r"""
import json, importlib
import OpenGL
OpenGL.ERROR_CHECKING = False
import OpenGL.GL as G
out = {"GL": sorted(n for n in dir(G) if n.startswith("gl") and callable(getattr(G, n)))}
for ext in %r:
    vendor, name = ext.split("_", 1)
    try:
        mod = importlib.import_module("OpenGL.GL.%%s.%%s" %% (vendor, name))
    except Exception:          # absent, or a module PyOpenGL cannot import
        continue
    out[ext] = sorted(n for n in dir(mod) if n.startswith("gl") and not n.startswith("glInit")
                      and callable(getattr(mod, n)))
print(json.dumps(out))
"""


def pyopengl_names(extensions):
    import mesa_common
    python = mesa_common.mesa_python()
    done = subprocess.run([python, "-c", _PYOPENGL_LISTER % (list(extensions),)],
                          capture_output=True, text=True, timeout=120,
                          env=mesa_common.mesa_env("llvmpipe"))
    if done.returncode != 0:
        raise SystemExit("listing PyOpenGL's names failed:\n" + done.stderr[-2000:])
    return json.loads(done.stdout)


def variants_of(core, pyopengl, later):
    """PyOpenGL-only forms of core entry points among PyOpenGL's names."""
    found = set()
    for name in pyopengl:
        if name in core or name in later:
            continue
        untyped = any(c.startswith(name) and re.fullmatch("[1-4]?" + TYPE_SUFFIX, c[len(name):])
                      for c in core)
        typed = any(name.startswith(c) and re.fullmatch(TYPE_SUFFIX + VENDOR_SUFFIX,
                                                        name[len(c):]) for c in core)
        if untyped or typed:
            found.add(name)
    return found


def softgl_state():
    import softgl.GL as GL
    from softgl.GL import extensions as X
    from softgl.GL.state_queries import EXTENSIONS as advertised

    def present(name):
        f = getattr(GL, name, None)
        return f is not None and callable(f) and not isinstance(f, X.NullFunction)

    def ext_present(name):
        f = X.core_function(name)
        return f is not None and not isinstance(f, X.NullFunction)
    return present, ext_present, [e.decode()[3:] for e in advertised.split()]


def audit():
    present, ext_present, advertised = softgl_state()
    extensions = list(dict.fromkeys(EXTENSIONS + advertised))
    py = pyopengl_names(extensions)
    core = core_entry_points()
    later = later_entry_points()
    variants = variants_of(core, set(py["GL"]), later)
    report = {"core": {}, "variants": {}, "extensions": {}}
    for name in sorted(core):
        report["core"][name] = present(name)
    for name in sorted(variants):
        report["variants"][name] = present(name)
    for ext in extensions:
        for name in py.get(ext, []):
            report["extensions"]["%s:%s" % (ext, name)] = ext_present(name)
    return report


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--all", action="store_true", help="list present names too")
    parser.add_argument("--json", action="store_true", help="print the report as JSON")
    args = parser.parse_args(argv)
    report = audit()
    if args.json:
        print(json.dumps(report, indent=1))
    else:
        for group, entries in report.items():
            missing = [n for n, ok in entries.items() if not ok]
            print("%-10s %4d names, %4d present, %4d missing" % (
                group, len(entries), len(entries) - len(missing), len(missing)))
            for name in missing:
                tag = "  (texturing: softgl/GL/texturing.py)" if TEXTURING.match(
                    name.split(":")[-1]) else ""
                print("    missing  %s%s" % (name, tag))
            if args.all:
                for name, ok in entries.items():
                    if ok:
                        print("    present  %s" % name)
    return 1 if any(not ok for e in report.values() for ok in e.values()) else 0


if __name__ == "__main__":
    sys.exit(main())
