"""softgl.GLU: the OpenGL Utility library (GLU 1.3) with PyOpenGL's names and conventions.

Written on top of GL as libGLU is: every drawing routine ends in gl* calls (through
`softgl.GLU._backend.gl`, softgl.GL by default; `use_gl(module)` redirects it).
"""
from softgl.GLU.constants import *  # noqa: F401,F403
from softgl.GLU._backend import use_gl  # noqa: F401
from softgl.GLU.errors import GLUError, gluCheckExtension, gluErrorString, gluGetString  # noqa: F401
from softgl.GLU.project import (gluLookAt, gluOrtho2D, gluPerspective, gluPickMatrix,  # noqa: F401
                                gluProject, gluUnProject, gluUnProject4)
from softgl.GLU.quadrics import (GLUQuadric, GLUquadric, GLUquadricObj, gluCylinder,  # noqa: F401
                                 gluDeleteQuadric, gluDisk, gluNewQuadric, gluPartialDisk,
                                 gluQuadricCallback, gluQuadricDrawStyle, gluQuadricNormals,
                                 gluQuadricOrientation, gluQuadricTexture, gluSphere)
from softgl.GLU.mipmap import (gluBuild1DMipmapLevels, gluBuild1DMipmaps,  # noqa: F401
                               gluBuild2DMipmapLevels, gluBuild2DMipmaps, gluBuild3DMipmapLevels,
                               gluBuild3DMipmaps, gluScaleImage)
from softgl.GLU.tessellator import (GLUtesselator, GLUtesselatorObj, GLUtriangulatorObj,  # noqa: F401
                                    gluBeginPolygon, gluDeleteTess, gluEndPolygon,
                                    gluGetTessProperty, gluNewTess, gluNextContour,
                                    gluTessBeginContour, gluTessBeginPolygon, gluTessCallback,
                                    gluTessEndContour, gluTessEndPolygon, gluTessNormal,
                                    gluTessProperty, gluTessVertex)
from softgl.GLU.nurbs import (GLUnurbs, GLUnurbsObj, gluBeginCurve, gluBeginSurface,  # noqa: F401
                              gluBeginTrim, gluDeleteNurbsRenderer, gluEndCurve, gluEndSurface,
                              gluEndTrim, gluGetNurbsProperty, gluLoadSamplingMatrices,
                              gluNewNurbsRenderer, gluNurbsCallback, gluNurbsCallbackData,
                              gluNurbsCallbackDataEXT, gluNurbsCurve, gluNurbsProperty,
                              gluNurbsSurface, gluPwlCurve)
