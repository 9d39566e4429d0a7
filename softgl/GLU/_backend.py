"""The GL that GLU draws with.

libGLU is a client of libGL; softgl's GLU is a client of a GL module in the same way. By
default that is `softgl.GL`, imported on first use (so `import softgl.GLU` works before the
GL facade is loaded). `use()` points GLU at another module with the same function names —
PyOpenGL's `OpenGL.GL` (to compare with libGLU on Mesa) or a call recorder in tests.
"""


class GLBackend:
    """Attribute access forwards to the active GL module: `gl.glVertex3f(...)`."""

    def __init__(self):
        self._module = None

    def use(self, module):
        """Route GLU's GL calls to `module` (None: back to softgl.GL). Returns the previous one."""
        previous, self._module = self._module, module
        return previous

    @property
    def module(self):
        if self._module is None:
            import softgl.GL as default
            self._module = default
        return self._module

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        return getattr(self.module, name)


gl = GLBackend()


def use_gl(module):
    """Make GLU issue its GL calls through `module` (None restores softgl.GL)."""
    return gl.use(module)


class RecordingGL:
    """A GL stand-in that records the gl* calls GLU makes, as (name, args) tuples.

    `use_gl(RecordingGL())` shows exactly what a GLU routine sends to GL (and lets GLU run
    without any GL). glGet* queries answer from the `state` dict (key: the GL enum).
    """

    def __init__(self, state=None):
        self.calls = []
        self.state = dict(state or {})

    def __getattr__(self, name):
        if not name.startswith("gl"):
            raise AttributeError(name)

        def call(*args):
            self.calls.append((name, args))
            if name.startswith("glGet") and name != "glGetError":
                return self.state.get(args[0])
            if name == "glGetError":
                return 0
            return None
        call.__name__ = name
        return call

    def take(self):
        """The calls recorded since the last take()."""
        out, self.calls = self.calls, []
        return out


def float_args(calls):
    """Recorded calls with their numeric arguments flattened to tuples of floats."""
    import numpy as np
    out = []
    for name, args in calls:
        flat = []
        for a in args:
            flat.extend(float(x) for x in np.ravel(a))
        out.append((name, tuple(flat)))
    return out
