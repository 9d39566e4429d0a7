"""GL error reporting, as PyOpenGL's `OpenGL.error` module has it.

With `softgl.ERROR_CHECKING` true (the default, as in PyOpenGL), a GL call that records an
error raises GLError right away; the error is then taken off the error flag, exactly as
PyOpenGL's glCheckError does by calling glGetError.  With checking off, the error stays
recorded until the program calls glGetError.
"""

_DESCRIPTIONS = {
    0x0500: b"invalid enumerant",
    0x0501: b"invalid value",
    0x0502: b"invalid operation",
    0x0503: b"stack overflow",
    0x0504: b"stack underflow",
    0x0505: b"out of memory",
    0x0506: b"invalid framebuffer operation",
    0x8031: b"table too large",
}


class Error(Exception):
    """Base class of softgl's (and PyOpenGL's) errors."""


class NoContext(Error):
    """A GL call was made with no current context (no glutCreateWindow yet)."""


class CopyError(Error):
    """An array would have to be copied while ERROR_ON_COPY is set."""


class NullFunctionError(Error):
    """The function is not available in this implementation."""


class GLError(Error):
    """A GL error raised by a call (PyOpenGL's OpenGL.error.GLError)."""

    def __init__(self, err=None, result=None, cArguments=None, baseOperation=None,
                 pyArgs=None, cArgs=None, description=None):
        self.err = err
        self.result = result
        self.cArguments = cArguments
        self.baseOperation = baseOperation
        self.pyArgs = pyArgs
        self.cArgs = cArgs
        self.description = description if description is not None else _DESCRIPTIONS.get(err)
        super().__init__(err)

    def __str__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        lines = ["GLError(", "\terr = %s," % self.err,
                 "\tdescription = %r," % (self.description,), "\tbaseOperation = %s," % name]
        if self.cArguments is not None:
            lines.append("\tcArguments = %r" % (tuple(self.cArguments),))
        return "\n".join(lines) + "\n)"

    def __repr__(self):
        name = getattr(self.baseOperation, "__name__", self.baseOperation)
        return "GLError( err=%s, description = %r, baseOperation = %s )" % (
            self.err, self.description, name)


class GLUError(Error):
    """A GLU error (PyOpenGL's OpenGL.error.GLUError)."""


class GLUTError(Error):
    """A GLUT error (PyOpenGL's OpenGL.error.GLUTError)."""
