"""softgl.GLUT: GLUT with freeglut's API and defaults, as PyOpenGL's OpenGL.GLUT has it.

Headless by default (frames go to PNG files, see softgl.GLUT.window); with a display, a
Tk window.  Fonts and the geometric shapes are drawn through softgl.GL like any client.
"""
from softgl.GLUT.constants import *  # noqa: F401,F403
from softgl.GLUT.window import *  # noqa: F401,F403
from softgl.GLUT.window import (configure, reset, glutInit, glutMainLoop,  # noqa: F401
                                glutMainLoopEvent, glutLeaveMainLoop)
from softgl.GLUT.menus import *  # noqa: F401,F403
from softgl.GLUT.fonts import *  # noqa: F401,F403
from softgl.GLUT.shapes import *  # noqa: F401,F403
