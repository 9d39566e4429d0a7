"""Named constants, as PyOpenGL's `OpenGL.constant` module has them.

A GL token is an int that remembers its name, so that `print(GL_LESS)` shows `GL_LESS`
while arithmetic, comparisons and dict lookups behave exactly like the plain value.
"""


class Constant:
    """Base of the named constants (PyOpenGL's `OpenGL.constant.Constant`)."""


class IntConstant(Constant, int):
    """An int with a GL name: GL_LESS == 0x0201, str(GL_LESS) == 'GL_LESS'."""

    def __new__(cls, name, value):
        self = int.__new__(cls, value)
        self.name = name
        return self

    def __repr__(self):
        return self.name

    __str__ = __repr__

    def __reduce__(self):
        return (IntConstant, (self.name, int(self)))


class FloatConstant(Constant, float):
    """A float with a GL name."""

    def __new__(cls, name, value):
        self = float.__new__(cls, value)
        self.name = name
        return self

    def __repr__(self):
        return self.name

    __str__ = __repr__


class StringConstant(Constant, bytes):
    """A byte string with a GL name."""

    def __new__(cls, name, value):
        self = bytes.__new__(cls, value)
        self.name = name
        return self
