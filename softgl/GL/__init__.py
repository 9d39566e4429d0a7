"""softgl.GL: the OpenGL 1.x API with PyOpenGL's names and conventions (OpenGL.GL).

The entry points are grouped like the chapters of the GL specification; each validates
its arguments, records GL errors (raising GLError when softgl.ERROR_CHECKING is on, as
PyOpenGL does) and calls the engine (softgl.engine).
"""
from softgl.GL.constants import *  # noqa: F401,F403
from softgl.GL.vertex_spec import *  # noqa: F401,F403
from softgl.GL.vertex_arrays import *  # noqa: F401,F403
from softgl.GL.transform import *  # noqa: F401,F403
from softgl.GL.lighting import *  # noqa: F401,F403
from softgl.GL.rasterization import *  # noqa: F401,F403
from softgl.GL.fragment_ops import *  # noqa: F401,F403
from softgl.GL.framebuffer_ops import *  # noqa: F401,F403
from softgl.GL.pixels import *  # noqa: F401,F403
from softgl.GL.display_lists import *  # noqa: F401,F403
from softgl.GL.state_queries import *  # noqa: F401,F403
from softgl.GL.texturing import *  # noqa: F401,F403
from softgl.GL.evaluators import *  # noqa: F401,F403
from softgl.GL.queries import *  # noqa: F401,F403
from softgl.GL.variants import *  # noqa: F401,F403
from softgl.error import GLError  # noqa: F401
from softgl.GL import extensions as _extensions  # noqa: F401  (OpenGL.GL.ARB.* modules)

_extensions.define_missing_core_functions(globals())
