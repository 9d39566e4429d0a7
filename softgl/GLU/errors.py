"""gluErrorString, gluGetString, gluCheckExtension (libGLU's strings, see error_table.py)."""
from softgl.GLU import error_table
from softgl.GLU.constants import GLU_EXTENSIONS, GLU_VERSION


class GLUError(Exception):
    """Raised for GLU misuse that PyOpenGL reports as an exception (OpenGL.error.GLUError)."""

    def __init__(self, description, *args):
        super().__init__(description, *args)
        self.description = description


def gluErrorString(errorCode):
    """The text of a GL or GLU error code as bytes (None for an unknown code, as libGLU)."""
    try:
        code = int(errorCode)
    except (TypeError, ValueError, OverflowError):
        return None
    return error_table.ERROR_STRINGS.get(code)


def gluGetString(name):
    """GLU_VERSION -> b'1.3', GLU_EXTENSIONS -> the extension list; None for anything else."""
    try:
        name = int(name)
    except (TypeError, ValueError, OverflowError):
        return None
    if name == GLU_VERSION:
        return error_table.VERSION
    if name == GLU_EXTENSIONS:
        return error_table.EXTENSIONS
    return None


def gluCheckExtension(extName, extString):
    """True when `extName` is one of the space-separated words of `extString` (bytes or str)."""
    if isinstance(extName, str):
        extName = extName.encode()
    if isinstance(extString, str):
        extString = extString.encode()
    if not extName or extString is None:
        return False
    return bytes(extName) in bytes(extString).split()
