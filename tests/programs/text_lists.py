# reference: text
# text_lists: display list names and state: glGenLists returns a contiguous free range,
# glIsList tells defined lists, glDeleteLists frees (deleting undefined names is fine),
# GL_LIST_INDEX / GL_LIST_MODE while compiling, state changes compiled into a list take
# effect only when it is called, glCallLists with glListBase and the nesting of lists.
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys


def geti(pname):
    return int(np.asarray(glGetIntegerv(pname)).ravel()[0])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB)
glutInitWindowSize(32, 32)
glutCreateWindow(b"text_lists")
base = glGenLists(4)
print("glGenLists(4) returns a positive base:", base > 0)
print("glIsList of the new names:", [bool(glIsList(base + i)) for i in range(4)])
glNewList(base, GL_COMPILE)
print("compiling: GL_LIST_INDEX is base:", geti(GL_LIST_INDEX) == base,
      "GL_LIST_MODE", geti(GL_LIST_MODE))
glLineWidth(4.0)
glEnable(GL_BLEND)
glEndList()
print("after compiling: line width %.1f blend %d" % (float(np.asarray(glGetFloatv(GL_LINE_WIDTH)).ravel()[0]),
                                                   int(bool(glIsEnabled(GL_BLEND)))))
print("GL_LIST_INDEX", geti(GL_LIST_INDEX), "GL_LIST_MODE", geti(GL_LIST_MODE))
glCallList(base)
print("after glCallList: line width %.1f blend %d" % (float(np.asarray(glGetFloatv(GL_LINE_WIDTH)).ravel()[0]),
                                                    int(bool(glIsEnabled(GL_BLEND)))))
glNewList(base + 1, GL_COMPILE_AND_EXECUTE)
glLineWidth(2.0)
glEndList()
print("GL_COMPILE_AND_EXECUTE ran at once: line width %.1f" % float(np.asarray(glGetFloatv(GL_LINE_WIDTH)).ravel()[0]))
print("glIsList now:", [bool(glIsList(base + i)) for i in range(4)])
glNewList(base + 2, GL_COMPILE)                   # counts: calls base + 3 (defined later)
glCallList(base + 3)
glCallList(base + 3)
glEndList()
glNewList(base + 3, GL_COMPILE)
glLineWidth(float(np.asarray(glGetFloatv(GL_LINE_WIDTH)).ravel()[0]))   # compiled: value now
glMatrixMode(GL_MODELVIEW)
glTranslatef(1, 0, 0)
glEndList()
glLoadIdentity()
glCallList(base + 2)
m = np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).ravel()
print("nested list translated x by", float(m[12]))
glLoadIdentity()
glListBase(base + 2)
glCallLists(np.array([1, 1, 1], np.uint8))         # base+3 three times
m = np.asarray(glGetFloatv(GL_MODELVIEW_MATRIX)).ravel()
print("glCallLists with glListBase translated x by", float(m[12]))
print("GL_LIST_BASE is base + 2:", geti(GL_LIST_BASE) == base + 2)
glListBase(0)
glLoadIdentity()
glDeleteLists(base, 2)
print("after glDeleteLists(base, 2):", [bool(glIsList(base + i)) for i in range(4)])
glDeleteLists(base + 100, 5)
print("deleting undefined lists: error", int(glGetError()))
again = glGenLists(2)
print("glGenLists(2) creates two empty lists:", [bool(glIsList(again + i)) for i in range(2)])
print("glIsList(0)", bool(glIsList(0)))
print("glGenLists(0)", glGenLists(0))
print("glGetError", int(glGetError()))
