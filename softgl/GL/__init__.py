"""softgl.GL: the OpenGL 1.x API with PyOpenGL's names and conventions (OpenGL.GL)."""
from softgl.GL.constants import *  # noqa: F401,F403
