"""Tokenizer for the POV-Ray 3.7 scene description language (the subset softgl reads).

Tokens are small tuples ``(kind, value, offset)``; the line and column are computed
only when an error has to be reported, so tokenizing a 2 MB mesh file stays cheap.
"""
from __future__ import annotations

import bisect
import re

# token kinds
NUM, STR, IDENT, DIRECTIVE, SYM, EOF = "num", "str", "ident", "directive", "sym", "eof"


class SceneError(Exception):
    """An error in a scene file, reported as ``file:line:column: message``."""

    def __init__(self, message: str, filename: str = "<scene>", line: int = 0, column: int = 0):
        self.message = message
        self.filename = filename
        self.line = line
        self.column = column
        super().__init__(f"{filename}:{line}:{column}: {message}")


_TOKEN_RE = re.compile(
    r"""
    (?P<ws>[ \t\r\n\f\v]+)
  | (?P<lcomment>//[^\n]*)
  | (?P<bcomment>/\*)
  | (?P<num>(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)
  | (?P<str>"(?:[^"\\\n]|\\.)*")
  | (?P<ident>[A-Za-z_][A-Za-z0-9_]*)
  | (?P<directive>\#[ \t]*[A-Za-z_]+)
  | (?P<sym><=|>=|!=|[{}()\[\]<>,;+\-*/=!?:.&|])
    """,
    re.VERBOSE,
)
_COMMENT_PART = re.compile(r"/\*|\*/")


class Source:
    """One scene file's text with the offsets of its line starts (for error positions)."""

    def __init__(self, text: str, filename: str):
        self.text = text
        self.filename = filename
        self._line_starts = None

    def position(self, offset: int) -> tuple[int, int]:
        """1-based (line, column) of a character offset."""
        if self._line_starts is None:
            starts = [0]
            find = self.text.find
            i = find("\n")
            while i >= 0:
                starts.append(i + 1)
                i = find("\n", i + 1)
            self._line_starts = starts
        line = bisect.bisect_right(self._line_starts, offset)
        return line, offset - self._line_starts[line - 1] + 1

    def error(self, message: str, offset: int) -> SceneError:
        line, col = self.position(offset)
        return SceneError(message, self.filename, line, col)


def _skip_block_comment(source: Source, start: int) -> int:
    """Offset just past the block comment opened at ``start`` (POV-Ray nests them)."""
    text = source.text
    depth = 1
    pos = start + 2
    while depth:
        m = _COMMENT_PART.search(text, pos)
        if m is None:
            raise source.error("unterminated comment (opened here)", start)
        depth += 1 if m.group() == "/*" else -1
        pos = m.end()
    return pos


def tokenize(source: Source) -> list[tuple]:
    """Split a source into tokens; raises SceneError with the position of a bad character."""
    text = source.text
    tokens = []
    append = tokens.append
    pos = 0
    n = len(text)
    match = _TOKEN_RE.match
    while pos < n:
        m = match(text, pos)
        if m is None:
            ch = text[pos]
            if ch == '"':
                raise source.error("unterminated string", pos)
            raise source.error(f"unexpected character {ch!r}", pos)
        kind = m.lastgroup
        if kind == "ws" or kind == "lcomment":
            pos = m.end()
            continue
        if kind == "bcomment":
            pos = _skip_block_comment(source, pos)
            continue
        value = m.group()
        if kind == "num":
            append((NUM, float(value), pos))
        elif kind == "ident":
            append((IDENT, value, pos))
        elif kind == "sym":
            append((SYM, value, pos))
        elif kind == "str":
            append((STR, _unescape(value[1:-1]), pos))
        else:  # directive: "#  declare" -> "declare"
            append((DIRECTIVE, value[1:].strip(), pos))
        pos = m.end()
    append((EOF, None, n))
    return tokens


_ESCAPES = {"n": "\n", "t": "\t", "\\": "\\", '"': '"', "r": "\r", "a": "\a", "b": "\b", "f": "\f", "v": "\v"}


def _unescape(body: str) -> str:
    if "\\" not in body:
        return body
    out = []
    i = 0
    while i < len(body):
        c = body[i]
        if c == "\\" and i + 1 < len(body):
            out.append(_ESCAPES.get(body[i + 1], body[i + 1]))
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)
