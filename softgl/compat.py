"""The import hook that makes `import OpenGL`, `OpenGL.GL`, `OpenGL.GLU`, `OpenGL.GLUT`
(and any `OpenGL.X`) resolve to softgl, so that PyOpenGL programs run unchanged.

    import softgl.compat; softgl.compat.install()    # or: python -m softgl run program.py
"""
import importlib
import importlib.abc
import importlib.util
import sys


class _Alias(importlib.abc.Loader):
    def __init__(self, target):
        self.target = target

    def create_module(self, spec):
        return importlib.import_module(self.target)

    def exec_module(self, module):
        pass


class OpenGLFinder(importlib.abc.MetaPathFinder):
    """Finds `OpenGL[.X...]` as `softgl[.X...]`."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname != "OpenGL" and not fullname.startswith("OpenGL."):
            return None
        real = "softgl" + fullname[len("OpenGL"):]
        if importlib.util.find_spec(real) is None:
            return None
        spec = importlib.util.spec_from_loader(fullname, _Alias(real),
                                               is_package=fullname.count(".") < 3)
        return spec


_finder = OpenGLFinder()


def install():
    """Put the finder first on sys.meta_path (idempotent); forget a real PyOpenGL."""
    if _finder not in sys.meta_path:
        sys.meta_path.insert(0, _finder)
    for name in list(sys.modules):
        if name == "OpenGL" or name.startswith("OpenGL."):
            mod = sys.modules[name]
            if not getattr(mod, "__name__", "").startswith("softgl"):
                del sys.modules[name]


def uninstall():
    if _finder in sys.meta_path:
        sys.meta_path.remove(_finder)
    for name in list(sys.modules):
        if name == "OpenGL" or name.startswith("OpenGL."):
            del sys.modules[name]
