"""Parser for the POV-Ray 3.7 SDL subset: directives, expressions, scene items.

A recursive-descent parser over the token list of lexer.py.  Directives (#declare,
#if, #while, #include, ...) are handled where they appear in the token stream, as
POV-Ray does; expressions are evaluated while parsing (floats, vectors, colours),
nothing is ever passed to Python's eval.  Every error carries file:line:column.
"""
from __future__ import annotations

import math
import os

import numpy as np

from . import model as M
from .lexer import DIRECTIVE, EOF, IDENT, NUM, STR, SYM, SceneError, Source, tokenize

INCLUDE_DIR = os.path.join(os.path.dirname(os.path.abspath(__file__)), "include")

MAX_NESTING = 200          # braces / parentheses / vectors nested inside each other
MAX_INCLUDE_DEPTH = 32
MAX_LOOP_ITERATIONS = 1_000_000
MAX_OBJECTS = 5_000_000    # primitives (incl. mesh triangles) in one scene

OBJECT_KEYWORDS = {
    "sphere", "plane", "box", "cylinder", "cone", "torus", "disc", "triangle",
    "smooth_triangle", "mesh", "mesh2", "union", "intersection", "difference", "merge",
    "object", "light_source",
}

UNSUPPORTED_HINT = {
    "macro": "#macro is not supported by softgl's SDL subset",
    "switch": "#switch is not supported by softgl's SDL subset",
    "fopen": "file I/O directives are not supported",
    "read": "file I/O directives are not supported",
    "write": "file I/O directives are not supported",
}


class _Frame:
    """Token list of one file being read, with the read position."""
    __slots__ = ("tokens", "pos", "source", "cond_depth")

    def __init__(self, tokens, source, cond_depth):
        self.tokens = tokens
        self.pos = 0
        self.source = source
        self.cond_depth = cond_depth


class _Rand:
    """POV-Ray-style seeded stream for rand(seed(n)) (own LCG, values in [0, 1))."""

    def __init__(self, seed):
        self.state = int(seed) & 0xFFFFFFFF

    def next(self):
        self.state = (self.state * 1812433253 + 12345) & 0xFFFFFFFF
        return (self.state >> 8) / float(1 << 24)


class Parser:
    def __init__(self, source: Source, scene_dir: str, library_paths=(), clock: float = 0.0):
        self.scene = M.SceneDescription(filename=source.filename)
        self.scene_dir = os.path.realpath(scene_dir)
        self.allowed_dirs = [self.scene_dir, os.path.realpath(INCLUDE_DIR)] + [
            os.path.realpath(p) for p in library_paths]
        self.symbols: dict[str, tuple[str, object]] = {}
        self.frames = [_Frame(tokenize(source), source, 0)]
        self.cond_stack: list = []
        self.clock = clock
        self.depth = 0
        self.primitive_count = 0
        self.seeds: list[_Rand] = []
        self.last_pos = 0

    # ---------------------------------------------------------------- errors
    def error(self, message, tok=None):
        frame = self.frames[-1]
        if tok is None:
            tok = frame.tokens[min(frame.pos, len(frame.tokens) - 1)]
        return frame.source.error(message, tok[2])

    def _enter(self, tok=None):
        self.depth += 1
        if self.depth > MAX_NESTING:
            raise self.error(f"nesting too deep (more than {MAX_NESTING} levels)", tok)

    def _leave(self):
        self.depth -= 1

    # ---------------------------------------------------------------- token stream
    def peek(self):
        """Current token, after carrying out any directives in front of it."""
        while True:
            frame = self.frames[-1]
            tok = frame.tokens[frame.pos]
            kind = tok[0]
            if kind == DIRECTIVE:
                self._directive()
                continue
            if kind == EOF and len(self.frames) > 1:
                if len(self.cond_stack) > frame.cond_depth:
                    entry = self.cond_stack[-1]
                    raise self.error("missing #end (included file ends inside this #if or #while)",
                                     entry[4] if entry[0] == "while" else entry[2])
                self.frames.pop()
                continue
            return tok

    def next(self):
        tok = self.peek()
        frame = self.frames[-1]
        if tok[0] != EOF:
            frame.pos += 1
        return tok

    def is_sym(self, s):
        tok = self.peek()
        return tok[0] == SYM and tok[1] == s

    def is_word(self, w):
        tok = self.peek()
        return tok[0] == IDENT and tok[1] == w

    def accept_sym(self, s):
        if self.is_sym(s):
            self.next()
            return True
        return False

    def accept_word(self, w):
        if self.is_word(w):
            self.next()
            return True
        return False

    def expect_sym(self, s, what=""):
        tok = self.peek()
        if tok[0] == SYM and tok[1] == s:
            self.next()
            return tok
        found = "end of file" if tok[0] == EOF else repr(tok[1])
        raise self.error(f"expected '{s}'{' ' + what if what else ''}, found {found}", tok)

    def expect_ident(self, what="identifier"):
        tok = self.peek()
        if tok[0] != IDENT:
            found = "end of file" if tok[0] == EOF else repr(tok[1])
            raise self.error(f"expected {what}, found {found}", tok)
        self.next()
        return tok

    # ---------------------------------------------------------------- directives
    def _raw(self):
        frame = self.frames[-1]
        tok = frame.tokens[frame.pos]
        if tok[0] != EOF:
            frame.pos += 1
        return tok

    def _directive(self):
        frame = self.frames[-1]
        tok = frame.tokens[frame.pos]
        frame.pos += 1
        name = tok[1]
        if name in ("declare", "local"):
            self._declare(tok)
        elif name == "if":
            cond = self._paren_condition()
            self.cond_stack.append(("if", frame, tok))
            if not cond:
                if self._skip_block(tok, stop_at_else=True) == "else":
                    pass  # the #else branch is read normally; its #end pops the entry
                else:
                    self.cond_stack.pop()
        elif name in ("ifdef", "ifndef"):
            self.expect_sym("(")
            ident = self.expect_ident()[1]
            self.expect_sym(")")
            cond = (ident in self.symbols) == (name == "ifdef")
            self.cond_stack.append(("if", frame, tok))
            if not cond:
                if self._skip_block(tok, stop_at_else=True) != "else":
                    self.cond_stack.pop()
        elif name == "else":
            if not self.cond_stack or self.cond_stack[-1][0] != "if":
                raise self.error("#else without matching #if", tok)
            self._skip_block(tok, stop_at_else=False)
            self.cond_stack.pop()
        elif name == "while":
            start = frame.pos
            cond = self._paren_condition()
            if cond:
                self.cond_stack.append(("while", frame, start, 1, tok))
            else:
                self._skip_block(tok, stop_at_else=False)
        elif name == "end":
            if not self.cond_stack:
                raise self.error("#end without matching #if or #while", tok)
            entry = self.cond_stack.pop()
            if entry[0] == "while":
                _, wframe, start, count, wtok = entry
                if wframe is not frame:
                    raise self.error("#while loop must end in the file where it starts", tok)
                if count >= MAX_LOOP_ITERATIONS:
                    raise self.error(f"#while loop exceeded {MAX_LOOP_ITERATIONS} iterations", wtok)
                frame.pos = start
                if self._paren_condition():
                    self.cond_stack.append(("while", frame, start, count + 1, wtok))
                else:
                    self._skip_block(wtok, stop_at_else=False)
        elif name == "include":
            self._include(tok)
        elif name == "version":
            self.scene.version = self.parse_float()
            self.accept_sym(";")
        elif name == "undef":
            ident = self.expect_ident()[1]
            self.symbols.pop(ident, None)
        elif name in ("debug", "warning"):
            msg = self.parse_string()
            if name == "warning":
                self.scene.warnings.append(msg)
        elif name == "error":
            msg = self.parse_string()
            raise self.error(f"#error: {msg}", tok)
        else:
            hint = UNSUPPORTED_HINT.get(name, f"unsupported directive #{name}")
            raise self.error(hint, tok)

    def _paren_condition(self) -> bool:
        self.expect_sym("(", "after directive")
        v = self.parse_expression()
        self.expect_sym(")")
        return bool(_as_float(self, v) != 0.0)

    def _skip_block(self, start_tok, stop_at_else):
        """Skip raw tokens to the matching #end (or #else); returns which one ended it."""
        depth = 0
        while True:
            tok = self._raw()
            kind, value = tok[0], tok[1]
            if kind == EOF:
                raise self.error("missing #end for this directive", start_tok)
            if kind != DIRECTIVE:
                continue
            if value in ("if", "ifdef", "ifndef", "while", "switch", "macro"):
                depth += 1
            elif value == "end":
                if depth == 0:
                    return "end"
                depth -= 1
            elif value == "else" and depth == 0 and stop_at_else:
                return "else"

    def _include(self, tok):
        name_tok = self.peek()
        name = self.parse_string()
        if len(self.frames) >= MAX_INCLUDE_DEPTH:
            raise self.error(f"#include nested more than {MAX_INCLUDE_DEPTH} levels", tok)
        path = self._resolve_include(name, name_tok)
        try:
            with open(path, "r", encoding="utf-8", errors="replace") as f:
                text = f.read()
        except OSError as e:
            raise self.error(f"cannot read include file {name!r}: {e.strerror}", name_tok)
        source = Source(text, path)
        self.frames.append(_Frame(tokenize(source), source, len(self.cond_stack)))

    def _resolve_include(self, name, tok):
        candidates = []
        if os.path.isabs(name):
            candidates.append(name)
        else:
            cur_dir = os.path.dirname(os.path.realpath(self.frames[-1].source.filename)) \
                if self.frames[-1].source.filename not in ("<scene>", "<string>") else self.scene_dir
            candidates += [os.path.join(cur_dir, name), os.path.join(self.scene_dir, name),
                           os.path.join(INCLUDE_DIR, name)]
        outside = False
        for c in candidates:
            real = os.path.realpath(c)
            if not any(real == d or real.startswith(d + os.sep) for d in self.allowed_dirs):
                outside = True
                continue
            if os.path.isfile(real):
                return real
        if outside:
            raise self.error(f"#include {name!r}: path is outside the scene folder and the "
                             "include folders", tok)
        raise self.error(f"#include {name!r}: file not found", tok)

    def _declare(self, tok):
        ident = self.expect_ident("identifier after #declare")
        name = ident[1]
        if name in _RESERVED:
            raise self.error(f"cannot #declare reserved word '{name}'", ident)
        self.expect_sym("=")
        value = self.parse_rvalue()
        self.symbols[name] = value
        self.accept_sym(";")

    def parse_rvalue(self):
        """Right-hand side of #declare: a typed value (kind, payload)."""
        tok = self.peek()
        if tok[0] == IDENT:
            w = tok[1]
            if w in OBJECT_KEYWORDS:
                self.next()
                if w == "light_source":
                    return ("light", self.parse_light(tok))
                return ("object", self.parse_object(w, tok))
            if w == "texture":
                self.next()
                return ("texture", self.parse_texture_block())
            if w == "pigment":
                self.next()
                return ("pigment", self.parse_pigment_block())
            if w == "finish":
                self.next()
                return ("finish", self.parse_finish_block())
            if w == "normal":
                self.next()
                return ("normal", self.parse_normal_block())
            if w == "interior":
                self.next()
                return ("interior", self.parse_interior_block())
            if w == "material":
                self.next()
                return ("material", self.parse_material_block())
            if w == "transform":
                self.next()
                return ("transform", self.parse_transform_block())
            if w == "camera":
                self.next()
                return ("camera", self.parse_camera_block())
            if w in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "red", "green", "blue"):
                return ("color", self.parse_color())
            if w in self.symbols and self.symbols[w][0] not in ("float", "vector", "color"):
                self.next()
                kind, val = self.symbols[w]
                return (kind, _copy_value(val))
        if tok[0] == STR:
            return ("string", self.parse_string())
        v = self.parse_expression()
        if isinstance(v, tuple):
            return ("color" if len(v) > 3 else "vector", v)
        return ("float", v)

    # ---------------------------------------------------------------- expressions
    def parse_string(self):
        tok = self.peek()
        if tok[0] == STR:
            self.next()
            return tok[1]
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "string":
            self.next()
            return self.symbols[tok[1]][1]
        raise self.error("expected a string", tok)

    def parse_float(self):
        tok = self.peek()
        # fast path: a bare number that is not part of a larger expression
        if tok[0] == NUM:
            frame = self.frames[-1]
            nxt = frame.tokens[frame.pos + 1]
            if nxt[0] == SYM and nxt[1] in (",", ">", "}", ")", "]") or nxt[0] == IDENT and nxt[1] not in ("x", "y", "z", "t", "u", "v"):
                frame.pos += 1
                return tok[1]
        v = self.parse_expression()
        return _as_float(self, v, tok)

    def parse_vector(self, size=3):
        tok = self.peek()
        fast = self._literal_vector()
        if fast is not None:
            return _as_vector(self, fast, size, tok)
        v = self.parse_expression()
        return _as_vector(self, v, size, tok)

    def _literal_vector(self):
        """Fast path for a plain literal like <1, -2.5, 3> that is not part of a larger
        expression (meshes are millions of these); None when it does not apply."""
        frame = self.frames[-1]
        toks = frame.tokens
        i = frame.pos
        if toks[i][0] != SYM or toks[i][1] != "<":
            return None
        i += 1
        comps = []
        while True:
            t = toks[i]
            sign = 1.0
            if t[0] == SYM and t[1] == "-":
                sign = -1.0
                i += 1
                t = toks[i]
            if t[0] != NUM:
                return None
            comps.append(sign * t[1])
            i += 1
            t = toks[i]
            if t[0] != SYM:
                return None
            if t[1] == ">":
                break
            if t[1] != ",":
                return None
            i += 1
        nxt = toks[i + 1]
        if nxt[0] == SYM and nxt[1] in ("+", "-", "*", "/", ".", "<", ">", "=", "!=", "<=",
                                         ">=", "&", "|", "?"):
            return None
        if not 2 <= len(comps) <= 5:
            return None
        frame.pos = i + 1
        return tuple(comps)

    def parse_expression(self, in_vector=False):
        self._enter()
        try:
            return self._ternary(in_vector)
        finally:
            self._leave()

    def _ternary(self, iv):
        c = self._or(iv)
        if self.is_sym("?"):
            tok = self.next()
            a = self.parse_expression(iv)
            self.expect_sym(":")
            b = self.parse_expression(iv)
            return a if _as_float(self, c, tok) != 0.0 else b
        return c

    def _or(self, iv):
        a = self._and(iv)
        while self.is_sym("|"):
            tok = self.next()
            b = self._and(iv)
            a = 1.0 if (_as_float(self, a, tok) != 0 or _as_float(self, b, tok) != 0) else 0.0
        return a

    def _and(self, iv):
        a = self._compare(iv)
        while self.is_sym("&"):
            tok = self.next()
            b = self._compare(iv)
            a = 1.0 if (_as_float(self, a, tok) != 0 and _as_float(self, b, tok) != 0) else 0.0
        return a

    _CMP = {"<": lambda a, b: a < b, "<=": lambda a, b: a <= b, "=": lambda a, b: a == b,
            "!=": lambda a, b: a != b, ">=": lambda a, b: a >= b, ">": lambda a, b: a > b}

    def _compare(self, iv):
        a = self._add(iv)
        while True:
            tok = self.peek()
            if tok[0] == SYM and tok[1] in self._CMP and not (iv and tok[1] == ">"):
                self.next()
                b = self._add(iv)
                a = 1.0 if self._CMP[tok[1]](_as_float(self, a, tok), _as_float(self, b, tok)) else 0.0
            else:
                return a

    def _add(self, iv):
        a = self._mul(iv)
        while True:
            tok = self.peek()
            if tok[0] == SYM and tok[1] in "+-" and len(tok[1]) == 1:
                self.next()
                b = self._mul(iv)
                a = _binop(self, tok, a, b, tok[1])
            else:
                return a

    def _mul(self, iv):
        a = self._unary(iv)
        while True:
            tok = self.peek()
            if tok[0] == SYM and tok[1] in ("*", "/"):
                self.next()
                b = self._unary(iv)
                a = _binop(self, tok, a, b, tok[1])
            else:
                return a

    def _unary(self, iv):
        tok = self.peek()
        if tok[0] == SYM:
            if tok[1] == "-":
                self.next()
                v = self._unary(iv)
                return tuple(-c for c in v) if isinstance(v, tuple) else -v
            if tok[1] == "+":
                self.next()
                return self._unary(iv)
            if tok[1] == "!":
                self.next()
                v = self._unary(iv)
                return 1.0 if _as_float(self, v, tok) == 0 else 0.0
        return self._postfix(iv)

    def _postfix(self, iv):
        v = self._primary(iv)
        while self.is_sym("."):
            tok = self.next()
            comp = self.expect_ident("component name after '.'")[1]
            idx = _COMPONENTS.get(comp)
            if idx is None or not isinstance(v, tuple):
                raise self.error(f"bad component '.{comp}'", tok)
            if idx >= len(v):
                v = v + (0.0,) * (idx + 1 - len(v))
            v = v[idx]
        return v

    def _primary(self, iv):
        tok = self.peek()
        kind, value = tok[0], tok[1]
        if kind == NUM:
            self.next()
            return value
        if kind == SYM:
            if value == "(":
                self.next()
                self._enter(tok)
                v = self._ternary(False)
                self._leave()
                self.expect_sym(")")
                return v
            if value == "<":
                self.next()
                self._enter(tok)
                comps = [self._vector_component()]
                while self.accept_sym(","):
                    comps.append(self._vector_component())
                self._leave()
                self.expect_sym(">", "to close vector")
                if not 2 <= len(comps) <= 5:
                    raise self.error(f"vector with {len(comps)} components", tok)
                return tuple(comps)
            raise self.error(f"unexpected '{value}' in expression", tok)
        if kind == IDENT:
            self.next()
            if value in _CONSTANTS:
                return _CONSTANTS[value]
            if value == "clock":
                return float(self.clock)
            if value in self.symbols:
                k, val = self.symbols[value]
                if k in ("float", "vector", "color"):
                    return val
                raise self.error(f"'{value}' is a {k}, not a number or vector", tok)
            if value in _FUNCTIONS or value in ("rand", "seed", "vrotate"):
                return self._call(value, tok)
            if value in ("rgb", "rgbf", "rgbt", "rgbft", "color", "colour"):
                self.frames[-1].pos -= 1
                return self.parse_color()
            if value in _UNSUPPORTED_EXPR:
                raise self.error(_unsupported("expressions", value), tok)
            raise self.error(f"undeclared identifier '{value}'", tok)
        if kind == EOF:
            raise self.error("unexpected end of file in expression", tok)
        raise self.error(f"unexpected {value!r} in expression", tok)

    def _vector_component(self):
        tok = self.peek()
        if tok[0] == NUM:
            frame = self.frames[-1]
            nxt = frame.tokens[frame.pos + 1]
            if nxt[0] == SYM and (nxt[1] == "," or nxt[1] == ">"):
                frame.pos += 1
                return tok[1]
        return _as_float(self, self.parse_expression(in_vector=True), tok)

    def _call(self, name, tok):
        self.expect_sym("(", f"after {name}")
        args = []
        if not self.is_sym(")"):
            args.append(self.parse_expression())
            while self.accept_sym(","):
                args.append(self.parse_expression())
        self.expect_sym(")")
        try:
            if name == "seed":
                self.seeds.append(_Rand(_as_float(self, args[0], tok)))
                return float(len(self.seeds) - 1)
            if name == "rand":
                i = int(_as_float(self, args[0], tok))
                if not 0 <= i < len(self.seeds):
                    raise self.error("rand() needs a stream made by seed()", tok)
                return self.seeds[i].next()
            if name == "vrotate":
                v = _as_vector(self, args[0], 3, tok)
                r = _as_vector(self, args[1], 3, tok)
                return tuple(float(c) for c in M.transform_point(M.rotate_matrix(r), v))
            nargs, fn, vec = _FUNCTIONS[name]
            if nargs >= 0 and len(args) != nargs or nargs < 0 and len(args) < -nargs:
                raise self.error(f"{name}() takes {abs(nargs)} argument(s), got {len(args)}", tok)
            if vec:
                args = [_as_vector(self, a, 3, tok) if not isinstance(a, float) else a for a in args]
            else:
                args = [_as_float(self, a, tok) for a in args]
            r = fn(*args)
        except (ValueError, ZeroDivisionError, OverflowError) as e:
            raise self.error(f"{name}(): {e}", tok)
        if isinstance(r, float) and not math.isfinite(r):
            raise self.error(f"{name}() gives a non-finite value", tok)
        return r

    # ---------------------------------------------------------------- colours
    def parse_color(self):
        """colour: [color] (rgb v | rgbf v | ... | red f ... | IDENT | vector expr)."""
        tok = self.peek()
        had_kw = self.accept_word("color") or self.accept_word("colour")
        col = None
        while True:
            t = self.peek()
            if t[0] == IDENT and t[1] in ("rgb", "rgbf", "rgbt", "rgbft"):
                if col is not None:
                    break           # as POV-Ray: a second rgb... starts the next colour
                self.next()
                n = {"rgb": 3, "rgbf": 4, "rgbt": 4, "rgbft": 5}[t[1]]
                v = self.parse_expression()
                if isinstance(v, float):
                    v = (v,) * n
                if len(v) < n:
                    raise self.error(f"{t[1]} needs {n} components", t)
                v = tuple(float(c) for c in v[:n])
                if t[1] == "rgb":
                    col = v + (0.0, 0.0)
                elif t[1] == "rgbf":
                    col = v + (0.0,)
                elif t[1] == "rgbt":
                    col = v[:3] + (0.0, v[3])
                else:
                    col = v
                continue
            if t[0] == IDENT and t[1] in ("red", "green", "blue", "filter", "transmit"):
                self.next()
                f = self.parse_float()
                base = list(col) if col is not None else [0.0] * 5
                base[("red", "green", "blue", "filter", "transmit").index(t[1])] = f
                col = tuple(base)
                continue
            break
        if col is None:
            t = self.peek()
            if t[0] in (NUM, SYM, IDENT) and not (t[0] == SYM and t[1] in ("}", ",", "]")):
                v = self.parse_expression()
                if isinstance(v, float):
                    v = (v, v, v, 0.0, 0.0)
                col = tuple(v) + (0.0,) * (5 - len(v))
            elif not had_kw:
                raise self.error("expected a colour", tok)
            else:
                raise self.error("expected a colour after 'color'", tok)
        return tuple(float(c) for c in col[:5])

    # ---------------------------------------------------------------- scene
    def parse_scene(self):
        while True:
            tok = self.peek()
            if tok[0] == EOF:
                break
            if tok[0] == SYM and tok[1] == ";":
                self.next()
                continue
            if tok[0] != IDENT:
                raise self.error(f"expected a scene item, found {tok[1]!r}", tok)
            w = tok[1]
            self.next()
            if w == "camera":
                self.scene.camera = self.parse_camera_block()
            elif w == "light_source":
                self.scene.lights.append(self.parse_light(tok))
            elif w == "background":
                self.expect_sym("{")
                self.scene.background = self.parse_color()
                self.expect_sym("}")
            elif w == "global_settings":
                self.parse_global_settings()
            elif w in OBJECT_KEYWORDS:
                obj = self.parse_object(w, tok)
                self._add_top(obj)
            elif w in self.symbols and self.symbols[w][0] in ("object", "light"):
                k, val = self.symbols[w]
                if k == "light":
                    self.scene.lights.append(_copy_value(val))
                else:
                    self._add_top(_copy_value(val))
            else:
                raise self.error(_unsupported("scene item", w), tok)
        if self.cond_stack:
            entry = self.cond_stack[-1]
            raise self.error("missing #end (file ends inside this #if or #while)",
                             entry[4] if entry[0] == "while" else entry[2])
        return self.scene

    def _add_top(self, obj):
        if isinstance(obj, M.Light):
            self.scene.lights.append(obj)
        else:
            self.scene.objects.append(obj)

    def parse_global_settings(self):
        st = self.scene.settings
        self.expect_sym("{")
        while not self.accept_sym("}"):
            tok = self.expect_ident("global setting")
            w = tok[1]
            if w == "assumed_gamma":
                st.assumed_gamma = self.parse_float()
            elif w == "max_trace_level":
                v = self.parse_float()
                if not (1 <= v <= 256):
                    raise self.error("max_trace_level must be between 1 and 256", tok)
                st.max_trace_level = int(v)
            elif w == "adc_bailout":
                st.adc_bailout = self.parse_float()
            elif w == "ambient_light":
                st.ambient_light = self.parse_color()[:3]
            elif w in ("charset", "noise_generator", "number_of_waves"):
                # no effect on the subset's images
                self.next() if w == "charset" else self.parse_float()
            else:
                raise self.error(_unsupported("global_settings", w), tok)

    # ---------------------------------------------------------------- camera, lights
    def parse_camera_block(self):
        """camera { ... }.  As POV-Ray 3.5+ (any #version >= 3.5 or none), the items are
        applied in a fixed order whatever their order in the block: right, direction,
        angle, up, sky, location, look_at, (orthographic area), focal_point, transforms."""
        cam = M.Camera()
        self.expect_sym("{")
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "camera":
            self.next()
            cam = _copy_value(self.symbols[tok[1]][1])
        old_style = 0 < (self.scene.version or 3.7) < 3.5
        angle = None
        look_at = None
        look_tok = None
        had_up = had_right = False
        transforms = []
        while not self.accept_sym("}"):
            tok = self.expect_ident("camera item")
            w = tok[1]
            if w in ("perspective", "orthographic"):
                cam.kind = w
            elif w == "location":
                cam.location = np.array(self.parse_vector())
            elif w == "direction":
                cam.direction = np.array(self.parse_vector())
            elif w == "up":
                cam.up = np.array(self.parse_vector())
                had_up = True
            elif w == "right":
                cam.right = np.array(self.parse_vector())
                had_right = True
            elif w == "sky":
                cam.sky = np.array(self.parse_vector())
            elif w == "angle":
                t = self.peek()
                if cam.kind == "orthographic" and not (t[0] == NUM or t[0] == SYM and t[1] in "(-+"):
                    angle = 0.0          # orthographic: the value is optional
                else:
                    angle = self.parse_float()
                if not 0 <= angle < 180 or (angle == 0 and cam.kind != "orthographic"):
                    raise self.error("camera angle must be between 0 and 180 degrees", tok)
                if old_style:
                    self._camera_angle(cam, angle)
            elif w == "look_at":
                look_at = np.array(self.parse_vector())
                look_tok = tok
                if old_style:
                    self._camera_look_at(cam, look_at, None, tok)
            elif w == "aperture":
                cam.aperture = self.parse_float()
            elif w == "blur_samples":
                cam.blur_samples = int(self.parse_float())
                if self.accept_sym(","):
                    self.parse_float()
            elif w == "focal_point":
                cam.focal_point = np.array(self.parse_vector())
                cam.focal_point_set = True
            elif w in ("confidence", "variance"):
                self.parse_float()
            elif w in ("translate", "rotate", "scale", "matrix", "transform"):
                transforms.append(self._transform_item(w, tok))
            else:
                raise self.error(_unsupported("camera", w), tok)
        if not old_style:
            if angle is not None:
                self._camera_angle(cam, angle)
            if look_at is not None:
                self._camera_look_at(cam, look_at, None, look_tok)
            if cam.kind == "orthographic" and ((not had_up and not had_right) or angle is not None):
                # POV-Ray: right and up resized to show the area the perspective camera shows
                k1 = np.linalg.norm((look_at if look_at is not None else np.array([0.0, 0.0, 1.0]))
                                    - cam.location)
                k2 = np.linalg.norm(cam.direction)
                if k1 > 1e-10 and k2 > 1e-10:
                    cam.right = cam.right * (k1 / k2)
                    cam.up = cam.up * (k1 / k2)
        for m in transforms:
            cam.location = M.transform_point(m, cam.location)
            cam.direction = M.transform_direction(m, cam.direction)
            cam.up = M.transform_direction(m, cam.up)
            cam.right = M.transform_direction(m, cam.right)
            cam.focal_point = M.transform_point(m, cam.focal_point)
        return cam

    @staticmethod
    def _camera_angle(cam, angle):
        # POV-Ray: the direction vector's length follows from the angle and right
        if angle > 0 and cam.kind in ("perspective", "orthographic"):
            dlen = 0.5 * np.linalg.norm(cam.right) / math.tan(math.radians(angle) / 2)
            cam.direction = cam.direction / np.linalg.norm(cam.direction) * dlen

    def _camera_look_at(self, cam, look_at, angle, tok):
        if angle is not None:
            dlen = 0.5 * np.linalg.norm(cam.right) / math.tan(math.radians(angle) / 2)
        else:
            dlen = np.linalg.norm(cam.direction)
        up_len = np.linalg.norm(cam.up)
        right_len = np.linalg.norm(cam.right)
        handed = float(np.dot(np.cross(cam.up, cam.direction), cam.right))
        d = look_at - cam.location
        n = np.linalg.norm(d)
        if n < 1e-12:
            raise self.error("camera look_at equals location", tok)
        d = d / n
        r = np.cross(cam.sky, d)
        rn = np.linalg.norm(r)
        if rn < 1e-12:
            raise self.error("camera looks along its sky vector (set sky)", tok)
        r = r / rn
        u = np.cross(d, r)
        cam.direction = d * dlen
        cam.right = r * (right_len if handed >= 0 else -right_len)
        cam.up = u * up_len

    def parse_light(self, start_tok):
        self.expect_sym("{")
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "light":
            self.next()
            light = _copy_value(self.symbols[tok[1]][1])
        else:
            pos = self.parse_vector()
            self.accept_sym(",")
            light = M.Light(position=np.array(pos))
            light.color = self.parse_color()[:3]
        while not self.accept_sym("}"):
            tok = self.expect_ident("light_source item")
            w = tok[1]
            if w in ("spotlight", "parallel"):
                light.kind = w
            elif w == "point_at":
                light.point_at = np.array(self.parse_vector())
            elif w == "radius":
                light.radius = self.parse_float()
            elif w == "falloff":
                light.falloff = self.parse_float()
            elif w == "tightness":
                light.tightness = self.parse_float()
            elif w == "area_light":
                light.area = True
                light.axis1 = np.array(self.parse_vector())
                self.accept_sym(",")
                light.axis2 = np.array(self.parse_vector())
                self.accept_sym(",")
                light.size1 = int(self.parse_float())
                self.accept_sym(",")
                light.size2 = int(self.parse_float())
                if not (1 <= light.size1 <= 256 and 1 <= light.size2 <= 256):
                    raise self.error("area_light sizes must be between 1 and 256", tok)
            elif w == "adaptive":
                light.adaptive = int(self.parse_float())
            elif w == "jitter":
                light.jitter = True
            elif w == "circular":
                light.circular = True
            elif w == "orient":
                light.orient = True
            elif w == "shadowless":
                light.shadowless = True
            elif w == "fade_distance":
                light.fade_distance = self.parse_float()
            elif w == "fade_power":
                light.fade_power = self.parse_float()
            elif w in ("color", "colour", "rgb"):
                self.frames[-1].pos -= 1
                light.color = self.parse_color()[:3]
            elif w in ("translate", "rotate", "scale", "matrix", "transform"):
                m = self._transform_item(w, tok)
                light.position = M.transform_point(m, light.position)
                light.point_at = M.transform_point(m, light.point_at)
                light.axis1 = M.transform_direction(m, light.axis1)
                light.axis2 = M.transform_direction(m, light.axis2)
            elif w in ("media_interaction", "media_attenuation"):
                self._optional_bool()
            else:
                raise self.error(_unsupported("light_source", w), tok)
        return light

    def _optional_bool(self):
        tok = self.peek()
        if tok[0] == NUM or (tok[0] == IDENT and tok[1] in _CONSTANTS):
            return self.parse_float() != 0
        return True

    # ---------------------------------------------------------------- transforms
    def _transform_item(self, w, tok):
        if w == "translate":
            return M.translate_matrix(self.parse_vector())
        if w == "rotate":
            return M.rotate_matrix(self.parse_vector())
        if w == "scale":
            t = self.peek()
            v = self.parse_expression()
            if isinstance(v, float):
                v = (v, v, v)
            v = _as_vector(self, v, 3, t)
            if any(c == 0.0 for c in v):
                # POV-Ray turns zero scale factors into 1 with a warning
                self.scene.warnings.append("scale by zero replaced by 1")
                v = tuple(c if c != 0.0 else 1.0 for c in v)
            return M.scale_matrix(v)
        if w == "matrix":
            t = self.peek()
            self.expect_sym("<")
            vals = [self.parse_float()]
            while self.accept_sym(","):
                vals.append(self.parse_float())
            self.expect_sym(">")
            if len(vals) != 12:
                raise self.error(f"matrix needs 12 values, got {len(vals)}", t)
            m = M.pov_matrix(vals)
            if abs(np.linalg.det(m[:3, :3])) < 1e-14:
                raise self.error("singular matrix", t)
            return m
        if w == "transform":
            t = self.peek()
            if t[0] == IDENT and t[1] in self.symbols and self.symbols[t[1]][0] == "transform":
                self.next()
                m = self.symbols[t[1]][1].copy()
                if self.accept_word("inverse"):
                    m = np.linalg.inv(m)
                return m
            return self.parse_transform_block()
        raise self.error(f"unknown transform '{w}'", tok)

    def parse_transform_block(self):
        self.expect_sym("{")
        m = np.eye(4)
        while not self.accept_sym("}"):
            tok = self.expect_ident("transform item")
            w = tok[1]
            if w == "inverse":
                m = np.linalg.inv(m)
            elif w in self.symbols and self.symbols[w][0] == "transform":
                m = self.symbols[w][1] @ m
            elif w in ("translate", "rotate", "scale", "matrix", "transform"):
                m = self._transform_item(w, tok) @ m
            else:
                raise self.error(_unsupported("transform", w), tok)
        return m

    # ---------------------------------------------------------------- textures
    def parse_texture_block(self):
        self.expect_sym("{")
        self._enter()
        tex = M.Texture()
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "texture":
            self.next()
            tex = _copy_value(self.symbols[tok[1]][1])
        while not self.accept_sym("}"):
            tok = self.expect_ident("texture item")
            w = tok[1]
            if w == "pigment":
                tex.pigment = self.parse_pigment_block(tex.pigment)
            elif w == "finish":
                tex.finish = self.parse_finish_block(tex.finish)
            elif w == "normal":
                tex.normal = self.parse_normal_block(tex.normal)
            elif w in ("translate", "rotate", "scale", "matrix", "transform"):
                tex = tex.transformed(self._transform_item(w, tok))
            else:
                raise self.error(_unsupported("texture", w), tok)
        self._leave()
        return tex

    def parse_pigment_block(self, base=None):
        self.expect_sym("{")
        self._enter()
        pig = _shallow(base) if base is not None else M.Pigment()
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols:
            k, val = self.symbols[tok[1]]
            if k == "pigment":
                self.next()
                pig = _copy_value(val)
            elif k == "color":
                pig = M.Pigment(kind="solid", color=self.parse_color())
        while not self.accept_sym("}"):
            tok = self.peek()
            if tok[0] == SYM and tok[1] in ("<", "("):
                pig = M.Pigment(kind="solid", color=self.parse_color())
                continue
            tok = self.expect_ident("pigment item")
            w = tok[1]
            if w in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft", "red", "green", "blue",
                     "filter", "transmit"):
                self.frames[-1].pos -= 1
                pig = M.Pigment(kind="solid", color=self.parse_color(), transform=pig.transform)
            elif w == "checker":
                cols = []
                for _ in range(2):
                    t = self.peek()
                    if t[0] == SYM and t[1] == "}" or t[0] == IDENT and t[1] in _PIGMENT_MODIFIERS:
                        break
                    cols.append(self.parse_color())
                    self.accept_sym(",")
                if len(cols) == 1:
                    raise self.error("checker needs two colours", tok)
                if not cols:
                    cols = [(0.0, 0.0, 1.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0, 0.0)]
                pig.kind = "checker"
                pig.colors = tuple(cols)
            elif w == "gradient":
                pig.kind = "gradient"
                vec = self.parse_vector()
                n = math.sqrt(sum(c * c for c in vec))
                pig.vector = tuple(c / n for c in vec) if n > 0 else tuple(vec)  # POV normalises
            elif w == "wood":
                pig.kind = "wood"
                pig.wave = "triangle"     # POV-Ray's wood defaults to triangle_wave
            elif w == "image_map":
                self._parse_image_map(pig, tok)
            elif w in ("color_map", "colour_map"):
                pig.color_map = self._parse_color_map()
            elif w in ("ramp_wave", "triangle_wave", "sine_wave"):
                pig.wave = w[:-5]
            elif w == "frequency":
                pig.frequency = self.parse_float()
            elif w == "phase":
                pig.phase = self.parse_float()
            elif w in ("translate", "rotate", "scale", "matrix", "transform"):
                pig.transform = self._transform_item(w, tok) @ pig.transform
            elif w in self.symbols and self.symbols[w][0] == "color":
                self.frames[-1].pos -= 1
                pig = M.Pigment(kind="solid", color=self.parse_color(), transform=pig.transform)
            else:
                raise self.error(_unsupported("pigment", w), tok)
        if pig.kind in ("gradient", "wood") and not pig.color_map:
            pig.color_map = [(0.0, (0.0,) * 5), (1.0, (1.0, 1.0, 1.0, 0.0, 0.0))]
        self._leave()
        return pig

    def _parse_color_map(self):
        self.expect_sym("{")
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "color_map":
            self.next()
            self.expect_sym("}")
            return list(self.symbols[tok[1]][1])
        entries = []
        while not self.accept_sym("}"):
            t = self.expect_sym("[", "in color_map")
            v1 = self.parse_float()
            self.accept_sym(",")
            if self.peek()[0] == NUM or self.is_sym("-"):
                # old style [v1, v2 color c1 color c2]
                v2 = self.parse_float()
                c1 = self.parse_color()
                c2 = self.parse_color()
                entries += [(v1, c1), (v2, c2)]
            else:
                entries.append((v1, self.parse_color()))
            self.expect_sym("]")
            if len(entries) > 256:
                raise self.error("color_map has more than 256 entries", t)
        if not entries:
            raise self.error("empty color_map", tok)
        entries.sort(key=lambda e: e[0])
        return entries

    def _parse_image_map(self, pig, tok):
        from PIL import Image

        self.expect_sym("{")
        t = self.peek()
        if t[0] == IDENT and t[1] in ("png", "jpeg", "jpg", "gif", "tga", "ppm", "bmp", "tiff"):
            self.next()
        name_tok = self.peek()
        name = self.parse_string()
        path = self._resolve_include(name, name_tok)
        filter_all = transmit_all = 0.0
        while not self.accept_sym("}"):
            t = self.expect_ident("image_map item")
            w = t[1]
            if w == "map_type":
                mt = self.parse_float()
                if mt != 0:
                    raise self.error("only planar image maps (map_type 0) are supported", t)
            elif w == "once":
                pig.image_once = True
            elif w == "interpolate":
                pig.image_interpolate = int(self.parse_float())
            elif w in ("filter", "transmit"):
                if not self.accept_word("all"):
                    raise self.error(f"only '{w} all' is supported in image_map", t)
                if w == "filter":
                    filter_all = self.parse_float()
                else:
                    transmit_all = self.parse_float()
            else:
                raise self.error(_unsupported("image_map", w), t)
        try:
            with Image.open(path) as im:
                im = im.convert("RGBA")
                data = np.asarray(im, dtype=np.float64) / 255.0
        except Exception as e:  # Pillow raises many kinds for bad files
            raise self.error(f"cannot read image {name!r}: {e}", name_tok)
        rgb = data[..., :3]
        # image files are sRGB-encoded; the scene works in linear light (assumed_gamma 1)
        lin = np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)
        img = np.zeros(data.shape[:2] + (5,))
        img[..., :3] = lin
        img[..., 3] = filter_all
        img[..., 4] = np.maximum(transmit_all, 1.0 - data[..., 3])
        pig.kind = "image_map"
        pig.image = img

    def parse_finish_block(self, base=None):
        self.expect_sym("{")
        fin = _shallow(base) if base is not None else M.Finish()
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "finish":
            self.next()
            fin = _copy_value(self.symbols[tok[1]][1])
        while not self.accept_sym("}"):
            tok = self.expect_ident("finish item")
            w = tok[1]
            if w == "ambient":
                fin.ambient = self._color_or_float()
            elif w == "emission":
                fin.emission = self._color_or_float()
            elif w == "diffuse":
                fin.diffuse = self.parse_float()
            elif w == "brilliance":
                fin.brilliance = self.parse_float()
            elif w == "phong":
                fin.phong = self.parse_float()
            elif w == "phong_size":
                fin.phong_size = self.parse_float()
            elif w == "specular":
                fin.specular = self.parse_float()
            elif w == "roughness":
                r = self.parse_float()
                if r <= 0:
                    raise self.error("roughness must be positive", tok)
                fin.roughness = r
            elif w == "metallic":
                t = self.peek()
                fin.metallic = self.parse_float() if t[0] == NUM else 1.0
            elif w == "reflection":
                self._parse_reflection(fin)
            elif w == "conserve_energy":
                self._optional_bool()
            elif w in self.symbols and self.symbols[w][0] == "finish":
                fin = _copy_value(self.symbols[w][1])
            else:
                raise self.error(_unsupported("finish", w), tok)
        return fin

    def _parse_reflection(self, fin):
        if self.accept_sym("{"):
            c1 = self._color_or_float()
            self.accept_sym(",")
            c2 = c1
            t = self.peek()
            if not (t[0] == SYM and t[1] == "}") and not (t[0] == IDENT and t[1] in ("falloff", "exponent", "metallic", "fresnel")):
                c2 = self._color_or_float()
            fin.reflection_min, fin.reflection_max = c1, c2
            while not self.accept_sym("}"):
                t = self.expect_ident("reflection item")
                if t[1] == "falloff":
                    fin.reflection_falloff = self.parse_float()
                elif t[1] == "metallic":
                    tt = self.peek()
                    fin.reflect_metallic = self.parse_float() if tt[0] == NUM else 1.0
                elif t[1] == "fresnel":
                    fin.reflection_fresnel = self._optional_bool()
                else:
                    raise self.error(_unsupported("reflection", t[1]), t)
        else:
            c = self._color_or_float()
            fin.reflection_min = fin.reflection_max = c

    def _color_or_float(self):
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in ("color", "colour", "rgb", "rgbf", "rgbt", "rgbft"):
            return self.parse_color()[:3]
        v = self.parse_expression()
        if isinstance(v, float):
            return (v, v, v)
        return _as_vector(self, v, 3, tok) if len(v) >= 3 else _as_vector(self, v, 3, tok)

    def parse_normal_block(self, base=None):
        self.expect_sym("{")
        nrm = _shallow(base) if base is not None else M.Normal()
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "normal":
            self.next()
            nrm = _copy_value(self.symbols[tok[1]][1])
        while not self.accept_sym("}"):
            tok = self.expect_ident("normal item")
            w = tok[1]
            if w in ("bumps", "dents", "ripples", "waves"):
                nrm.kind = w
                t = self.peek()
                if t[0] == NUM or t[0] == SYM and t[1] in ("-", "("):
                    nrm.amount = self.parse_float()
                elif w == "dents":
                    nrm.amount = 0.0 if base is None else nrm.amount
            elif w == "bump_size":
                nrm.amount = self.parse_float()
            elif w == "frequency":
                nrm.frequency = self.parse_float()
            elif w == "phase":
                nrm.phase = self.parse_float()
            elif w in ("translate", "rotate", "scale", "matrix", "transform"):
                nrm.transform = self._transform_item(w, tok) @ nrm.transform
            else:
                raise self.error(_unsupported("normal", w), tok)
        return nrm

    def parse_interior_block(self, base=None):
        self.expect_sym("{")
        it = _shallow(base) if base is not None else M.Interior()
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "interior":
            self.next()
            it = _copy_value(self.symbols[tok[1]][1])
        while not self.accept_sym("}"):
            tok = self.expect_ident("interior item")
            w = tok[1]
            if w == "ior":
                it.ior = self.parse_float()
                if it.ior <= 0:
                    raise self.error("ior must be positive", tok)
            elif w == "dispersion":
                it.dispersion = self.parse_float()
                if it.dispersion <= 0:
                    raise self.error("dispersion must be positive", tok)
            elif w == "dispersion_samples":
                it.dispersion_samples = int(self.parse_float())
                if not 2 <= it.dispersion_samples <= 100:
                    raise self.error("dispersion_samples must be between 2 and 100", tok)
            elif w == "fade_distance":
                it.fade_distance = self.parse_float()
            elif w == "fade_power":
                it.fade_power = self.parse_float()
            elif w in ("fade_color", "fade_colour"):
                it.fade_color = self.parse_color()[:3]
            else:
                raise self.error(_unsupported("interior", w), tok)
        return it

    def parse_material_block(self):
        self.expect_sym("{")
        tex, interior = None, None
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "material":
            self.next()
            tex, interior = _copy_value(self.symbols[tok[1]][1])
        while not self.accept_sym("}"):
            tok = self.expect_ident("material item")
            if tok[1] == "texture":
                tex = self.parse_texture_block()
            elif tok[1] == "interior":
                interior = self.parse_interior_block(interior)
            elif tok[1] in ("translate", "rotate", "scale", "matrix", "transform"):
                m = self._transform_item(tok[1], tok)
                if tex is not None:
                    tex = tex.transformed(m)
            else:
                raise self.error(_unsupported("material", tok[1]), tok)
        return (tex, interior)

    # ---------------------------------------------------------------- objects
    def parse_object(self, kind, start_tok):
        self.expect_sym("{", f"after {kind}")
        self._enter(start_tok)
        try:
            if kind == "object":
                obj = self._object_reference()
            elif kind in ("union", "intersection", "difference", "merge"):
                obj = self._csg(kind, start_tok)
            elif kind == "mesh":
                obj = self._mesh(start_tok)
            elif kind == "mesh2":
                obj = self._mesh2(start_tok)
            else:
                obj = self._primitive(kind, start_tok)
            self._object_modifiers(obj, kind)
            self._count(1 if not isinstance(obj, M.Mesh) else len(obj.vertices), start_tok)
            return obj
        finally:
            self._leave()

    def _count(self, n, tok):
        self.primitive_count += n
        if self.primitive_count > MAX_OBJECTS:
            raise self.error(f"scene has more than {MAX_OBJECTS} primitives", tok)

    def _object_reference(self):
        tok = self.peek()
        if tok[0] == IDENT and tok[1] in self.symbols and self.symbols[tok[1]][0] == "object":
            self.next()
            return _copy_value(self.symbols[tok[1]][1])
        if tok[0] == IDENT and tok[1] in OBJECT_KEYWORDS - {"light_source"}:
            self.next()
            return self.parse_object(tok[1], tok)
        raise self.error("expected a declared object name inside object { }", tok)

    def _csg(self, kind, start_tok):
        children = []
        while True:
            tok = self.peek()
            if tok[0] == IDENT and (tok[1] in OBJECT_KEYWORDS or
                                    tok[1] in self.symbols and self.symbols[tok[1]][0] == "object"):
                self.next()
                if tok[1] == "light_source":
                    children.append(self.parse_light(tok))
                elif tok[1] in OBJECT_KEYWORDS:
                    children.append(self.parse_object(tok[1], tok))
                else:
                    children.append(_copy_value(self.symbols[tok[1]][1]))
            else:
                break
        lights = [c for c in children if isinstance(c, M.Light)]
        self.scene.lights.extend(lights)
        children = [c for c in children if not isinstance(c, M.Light)]
        if kind != "union" and len(children) < 1:
            raise self.error(f"{kind} needs at least one object", start_tok)
        return M.CSG(kind, children)

    def _primitive(self, kind, start_tok):
        pv, pf = self.parse_vector, self.parse_float
        c = self.accept_sym
        if kind == "sphere":
            center = pv(); c(","); r = pf()
            params = dict(center=center, radius=r)
        elif kind == "plane":
            t = self.peek()
            n = pv(); c(","); d = pf()
            ln = math.sqrt(sum(x * x for x in n))
            if ln < 1e-12:
                raise self.error("plane normal has zero length", t)
            params = dict(normal=tuple(x / ln for x in n), distance=d)
        elif kind == "box":
            a = pv(); c(","); b = pv()
            params = dict(corner1=tuple(min(p, q) for p, q in zip(a, b)),
                          corner2=tuple(max(p, q) for p, q in zip(a, b)))
        elif kind == "cylinder":
            a = pv(); c(","); b = pv(); c(","); r = pf()
            params = dict(base=a, cap=b, radius=r)
        elif kind == "cone":
            a = pv(); c(","); ra = pf(); c(","); b = pv(); c(","); rb = pf()
            params = dict(base=a, base_radius=ra, cap=b, cap_radius=rb)
        elif kind == "torus":
            big = pf(); c(","); small = pf()
            params = dict(major=big, minor=small)
        elif kind == "disc":
            center = pv(); c(","); n = pv(); c(","); r = pf()
            hole = 0.0
            if c(","):
                hole = pf()
            params = dict(center=center, normal=n, radius=r, hole=hole)
        elif kind == "triangle":
            a = pv(); c(","); b = pv(); c(","); d = pv()
            params = dict(v=(a, b, d))
        elif kind == "smooth_triangle":
            a = pv(); c(","); na = pv(); c(","); b = pv(); c(","); nb = pv(); c(",")
            d = pv(); c(","); nd = pv()
            params = dict(v=(a, b, d), n=(na, nb, nd))
        else:
            raise self.error(f"unknown object '{kind}'", start_tok)
        self._check_finite(params, start_tok)
        prim = M.Primitive(kind, params)
        if kind in ("sphere", "cylinder", "disc") and params.get("radius", 1.0) <= 0:
            raise self.error(f"{kind} radius must be positive", start_tok)
        if kind == "torus" and (params["major"] <= 0 or params["minor"] <= 0):
            raise self.error("torus radii must be positive", start_tok)
        if kind == "cylinder" and np.allclose(params["base"], params["cap"]):
            raise self.error("cylinder base and cap are the same point", start_tok)
        if kind == "cone" and np.allclose(params["base"], params["cap"]):
            raise self.error("cone base and cap are the same point", start_tok)
        return prim

    def _check_finite(self, params, tok):
        def bad(v):
            if isinstance(v, (tuple, list)):
                return any(bad(c) for c in v)
            return not math.isfinite(v) or abs(v) > 1e15
        for k, v in params.items():
            if bad(v):
                raise self.error(f"non-finite or huge value in '{k}'", tok)

    def _mesh(self, start_tok):
        verts, norms, texidx, textures = [], [], [], []
        smooth_any = False
        tex_ids: dict[int, int] = {}
        pv = self.parse_vector
        while True:
            tok = self.peek()
            if tok[0] == IDENT and tok[1] in ("triangle", "smooth_triangle"):
                self.next()
                self.expect_sym("{")
                if tok[1] == "triangle":
                    a = pv(); self.accept_sym(","); b = pv(); self.accept_sym(","); d = pv()
                    verts.append((a, b, d))
                    norms.append(None)
                else:
                    a = pv(); self.accept_sym(","); na = pv(); self.accept_sym(",")
                    b = pv(); self.accept_sym(","); nb = pv(); self.accept_sym(",")
                    d = pv(); self.accept_sym(","); nd = pv()
                    verts.append((a, b, d))
                    norms.append((na, nb, nd))
                    smooth_any = True
                ti = -1
                if self.accept_word("texture"):
                    t = self.parse_texture_block()
                    key = id(t)
                    ti = tex_ids.setdefault(key, len(textures))
                    if ti == len(textures):
                        textures.append(t)
                texidx.append(ti)
                self.expect_sym("}")
                if len(verts) > MAX_OBJECTS:
                    raise self.error(f"mesh has more than {MAX_OBJECTS} triangles", tok)
            elif tok[0] == IDENT and tok[1] == "inside_vector":
                self.next()
                pv()
                line, col = self.frames[-1].source.position(tok[2])
                self.scene.warnings.append(
                    f"{self.frames[-1].source.filename}:{line}:{col}: inside_vector ignored: "
                    "meshes have no inside in softgl (CSG treats them as surfaces)")
            else:
                break
        if not verts:
            raise self.error("mesh without triangles", start_tok)
        v = np.array(verts, dtype=float)
        if not np.all(np.isfinite(v)):
            raise self.error("non-finite vertex in mesh", start_tok)
        n = None
        if smooth_any:
            n = np.empty_like(v)
            for i, nn in enumerate(norms):
                if nn is None:
                    g = np.cross(v[i, 1] - v[i, 0], v[i, 2] - v[i, 0])
                    n[i] = g
                else:
                    n[i] = nn
        return M.Mesh(v, n, texidx, textures)

    def _mesh2(self, start_tok):
        vertices = normals = None
        faces = nfaces = None
        face_tex = None
        textures = []
        while True:
            tok = self.peek()
            if tok[0] != IDENT:
                break
            w = tok[1]
            if w == "vertex_vectors":
                self.next()
                vertices = self._vector_list(3)
            elif w == "normal_vectors":
                self.next()
                normals = self._vector_list(3)
            elif w == "texture_list":
                self.next()
                self.expect_sym("{")
                count = int(self.parse_float())
                self.accept_sym(",")
                for _ in range(count):
                    self.expect_ident("texture")
                    textures.append(self.parse_texture_block())
                    self.accept_sym(",")
                self.expect_sym("}")
            elif w == "face_indices":
                self.next()
                self.expect_sym("{")
                count = int(self.parse_float())
                self.accept_sym(",")
                faces, face_tex = [], []
                for _ in range(count):
                    f = self.parse_vector()
                    ti = -1
                    self.accept_sym(",")
                    t = self.peek()
                    if t[0] == NUM:
                        ti = int(self.parse_float())
                        self.accept_sym(",")
                        t = self.peek()
                        if t[0] == NUM:  # three texture indices: use the first
                            self.parse_float(); self.accept_sym(",")
                            self.parse_float(); self.accept_sym(",")
                    faces.append(f)
                    face_tex.append(ti)
                self.expect_sym("}")
            elif w == "normal_indices":
                self.next()
                self.expect_sym("{")
                count = int(self.parse_float())
                self.accept_sym(",")
                nfaces = [self.parse_vector() for _ in range(count) if (self.accept_sym(",") or True)]
                self.expect_sym("}")
            elif w == "uv_vectors" or w == "uv_indices":
                raise self.error(f"mesh2 {w} is not supported (no uv_mapping)", tok)
            else:
                break
        if vertices is None or faces is None:
            raise self.error("mesh2 needs vertex_vectors and face_indices", start_tok)
        V = np.array(vertices, float)
        F = np.array(faces, float)
        if F.size == 0:
            raise self.error("mesh2 without faces", start_tok)
        if np.any(F != np.round(F)) or F.min() < 0 or F.max() >= len(V):
            raise self.error("mesh2 face index out of range", start_tok)
        F = F.astype(np.int64)
        if face_tex and max(face_tex) >= len(textures):
            raise self.error("mesh2 texture index out of range", start_tok)
        tri = V[F]
        n = None
        if normals is not None:
            N = np.array(normals, float)
            NF = F if nfaces is None else np.array(nfaces, float).astype(np.int64)
            if NF.shape != F.shape or NF.min() < 0 or NF.max() >= len(N):
                raise self.error("mesh2 normal index out of range", start_tok)
            n = N[NF]
        return M.Mesh(tri, n, face_tex, textures)

    def _vector_list(self, size):
        self.expect_sym("{")
        count_tok = self.peek()
        count = self.parse_float()
        if count < 0 or count > MAX_OBJECTS or count != int(count):
            raise self.error("bad element count", count_tok)
        out = []
        for _ in range(int(count)):
            self.accept_sym(",")
            out.append(self.parse_vector(size))
        self.accept_sym(",")
        self.expect_sym("}")
        return out

    def _object_modifiers(self, obj, kind):
        had_texture = obj.texture is not None and not isinstance(obj, M.Primitive)
        while not self.accept_sym("}"):
            tok = self.peek()
            if tok[0] != IDENT:
                found = "end of file" if tok[0] == EOF else repr(tok[1])
                raise self.error(f"expected an object modifier or '}}' in {kind}, found {found}", tok)
            self.next()
            w = tok[1]
            if w in ("translate", "rotate", "scale", "matrix", "transform"):
                obj.apply_transform(self._transform_item(w, tok))
            elif w == "pigment":
                obj.texture = obj.texture or M.Texture()
                obj.texture.pigment = self.parse_pigment_block(obj.texture.pigment)
            elif w == "finish":
                obj.texture = obj.texture or M.Texture()
                obj.texture.finish = self.parse_finish_block(obj.texture.finish)
            elif w == "normal":
                obj.texture = obj.texture or M.Texture()
                obj.texture.normal = self.parse_normal_block(obj.texture.normal)
            elif w == "texture":
                if had_texture:
                    raise self.error("layered textures (more than one texture) are not supported", tok)
                obj.texture = self.parse_texture_block()
                had_texture = True
            elif w == "interior":
                obj.interior = self.parse_interior_block(obj.interior)
            elif w == "material":
                tex, interior = self.parse_material_block()
                if tex is not None:
                    obj.texture = tex
                if interior is not None:
                    obj.interior = interior
            elif w == "inverse":
                obj.inverse = not obj.inverse
            elif w == "no_shadow":
                obj.no_shadow = True
            elif w == "hollow":
                self._optional_bool()
            elif w == "sturm":
                self._optional_bool()
            elif w == "open" and isinstance(obj, M.Primitive) and obj.kind in ("cylinder", "cone"):
                obj.open = True
            elif w in self.symbols and self.symbols[w][0] == "texture":
                obj.texture = _copy_value(self.symbols[w][1])
            else:
                raise self.error(_unsupported(kind, w), tok)


# ---------------------------------------------------------------- helpers

_COMPONENTS = {"x": 0, "y": 1, "z": 2, "t": 3, "u": 0, "v": 1, "red": 0, "green": 1, "blue": 2,
               "filter": 3, "transmit": 4, "gray": -1}

_CONSTANTS = {
    "pi": math.pi, "true": 1.0, "yes": 1.0, "on": 1.0, "false": 0.0, "no": 0.0, "off": 0.0,
    "x": (1.0, 0.0, 0.0), "y": (0.0, 1.0, 0.0), "z": (0.0, 0.0, 1.0),
    "u": (1.0, 0.0), "v": (0.0, 1.0), "t": (0.0, 0.0, 0.0, 1.0),
}

_PIGMENT_MODIFIERS = {"translate", "rotate", "scale", "matrix", "transform", "color_map",
                      "colour_map", "frequency", "phase", "ramp_wave", "triangle_wave", "sine_wave"}

_RESERVED = set(_CONSTANTS) | OBJECT_KEYWORDS | {
    "clock", "rgb", "rgbf", "rgbt", "rgbft", "color", "colour", "texture", "pigment", "finish",
    "normal", "interior", "camera", "background", "global_settings"}


def _pov_mod(a, b):
    if b == 0:
        raise ZeroDivisionError("mod by zero")
    return math.fmod(a, b)


def _vlen(v):
    return math.sqrt(sum(c * c for c in v[:3]))


def _vnorm(v):
    n = _vlen(v)
    if n == 0:
        raise ValueError("zero-length vector")
    return tuple(c / n for c in v[:3])


def _vcross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _vdot(a, b):
    return float(sum(p * q for p, q in zip(a[:3], b[:3])))


def _select(a, b, c, d=None):
    if d is None:
        return b if a < 0 else c
    return b if a < 0 else (c if a == 0 else d)


def _pow(a, b):
    r = math.pow(a, b)
    return r


_FUNCTIONS = {
    # name: (argument count (negative: at least), function, takes vectors)
    "sin": (1, math.sin, False), "cos": (1, math.cos, False), "tan": (1, math.tan, False),
    "asin": (1, math.asin, False), "acos": (1, math.acos, False), "atan": (1, math.atan, False),
    "atan2": (2, math.atan2, False), "sinh": (1, math.sinh, False), "cosh": (1, math.cosh, False),
    "tanh": (1, math.tanh, False),
    "sqrt": (1, math.sqrt, False), "pow": (2, _pow, False), "abs": (1, abs, False),
    "exp": (1, math.exp, False), "log": (1, math.log10, False), "ln": (1, math.log, False),
    "min": (-1, min, False), "max": (-1, max, False), "mod": (2, _pov_mod, False),
    "int": (1, lambda a: float(math.trunc(a)), False), "floor": (1, lambda a: float(math.floor(a)), False),
    "ceil": (1, lambda a: float(math.ceil(a)), False), "div": (2, lambda a, b: float(math.trunc(a / b)), False),
    "radians": (1, math.radians, False), "degrees": (1, math.degrees, False),
    "select": (-3, _select, False),
    "vlength": (1, _vlen, True), "vnormalize": (1, _vnorm, True), "vcross": (2, _vcross, True),
    "vdot": (2, _vdot, True),
}


def _as_float(p, v, tok=None):
    if isinstance(v, tuple):
        raise p.error("expected a number, found a vector", tok)
    return float(v)


def _as_vector(p, v, size, tok=None):
    if isinstance(v, float):
        return (v,) * size
    if len(v) < size:
        v = tuple(v) + (0.0,) * (size - len(v))
    return tuple(float(c) for c in v[:size])


def _binop(p, tok, a, b, op):
    try:
        if isinstance(a, tuple) or isinstance(b, tuple):
            n = max(len(a) if isinstance(a, tuple) else 0, len(b) if isinstance(b, tuple) else 0)
            aa = (a,) * n if isinstance(a, float) else tuple(a) + (0.0,) * (n - len(a))
            bb = (b,) * n if isinstance(b, float) else tuple(b) + (0.0,) * (n - len(b))
            if op == "+":
                return tuple(x + y for x, y in zip(aa, bb))
            if op == "-":
                return tuple(x - y for x, y in zip(aa, bb))
            if op == "*":
                return tuple(x * y for x, y in zip(aa, bb))
            return tuple(x / y for x, y in zip(aa, bb))
        if op == "+":
            return a + b
        if op == "-":
            return a - b
        if op == "*":
            return a * b
        return a / b
    except ZeroDivisionError:
        raise p.error("division by zero", tok)


def _shallow(v):
    """Copy of a texture part: its fields are replaced, never mutated, when modified."""
    import copy
    return copy.copy(v)


def _copy_value(v):
    import copy
    if isinstance(v, np.ndarray):
        return v.copy()
    return copy.deepcopy(v)


# POV-Ray expression keywords outside the subset: named, not "undeclared identifier"
_UNSUPPORTED_EXPR = {
    "function", "spline", "array", "dictionary", "strlen", "str", "concat", "chr", "substr",
    "strupr", "strlwr", "val", "asc", "file_exists", "defined", "dimension_size", "dimensions",
    "inside", "trace", "min_extent", "max_extent", "vaxis_rotate", "vturbulence", "eval_pigment",
    "bitwise_and", "bitwise_or", "bitwise_xor", "now", "frame_number", "image_width",
    "image_height", "initial_clock", "final_clock"}


def _unsupported(context, word):
    return f"'{word}' is not supported in {context} (outside softgl's POV-Ray subset)"


def _run(parser):
    # nesting is bounded by MAX_NESTING; each level takes about ten Python frames
    import sys
    old = sys.getrecursionlimit()
    sys.setrecursionlimit(max(old, 20 * MAX_NESTING + 2000))
    try:
        return parser.parse_scene()
    finally:
        sys.setrecursionlimit(old)


def parse_file(path: str, library_paths=(), clock=0.0) -> M.SceneDescription:
    """Parse a scene file; raises SceneError (file:line:column: message)."""
    try:
        with open(path, "r", encoding="utf-8", errors="replace") as f:
            text = f.read()
    except OSError as e:
        raise SceneError(f"cannot read scene: {e.strerror}", path, 0, 0)
    source = Source(text, path)
    return _run(Parser(source, os.path.dirname(os.path.abspath(path)), library_paths, clock))


def parse_string(text: str, filename="<string>", scene_dir=".", library_paths=(), clock=0.0):
    """Parse scene text given as a string (includes resolve against ``scene_dir``)."""
    return _run(Parser(Source(text, filename), scene_dir, library_paths, clock))
