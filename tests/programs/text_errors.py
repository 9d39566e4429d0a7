# reference: text
# text_errors: glGetError after invalid calls: bad enums, bad values, commands between
# glBegin and glEnd, matrix stack overflow and underflow, bad display list use, texture and
# buffer object misuse; the offending command changes no state; only the first error is
# kept until glGetError reads it.
import OpenGL
OpenGL.ERROR_CHECKING = False
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import numpy as np
import sys

NAMES = {GL_NO_ERROR: "GL_NO_ERROR", GL_INVALID_ENUM: "GL_INVALID_ENUM",
         GL_INVALID_VALUE: "GL_INVALID_VALUE", GL_INVALID_OPERATION: "GL_INVALID_OPERATION",
         GL_STACK_OVERFLOW: "GL_STACK_OVERFLOW", GL_STACK_UNDERFLOW: "GL_STACK_UNDERFLOW",
         GL_OUT_OF_MEMORY: "GL_OUT_OF_MEMORY"}


def error_name():
    code = int(glGetError())
    return NAMES.get(code, "0x%x" % code)


def check(label, func, *args):
    func(*args)
    print("%-50s %s" % (label, error_name()))


def get_int(pname):
    return int(np.asarray(glGetIntegerv(pname)).ravel()[0])


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(32, 32)
glutCreateWindow(b"text_errors")
while glGetError() != GL_NO_ERROR:
    pass

check("glEnable(GL_TEXTURE_ENV)", glEnable, GL_TEXTURE_ENV)
check("glDisable(GL_FRONT)", glDisable, GL_FRONT)
check("glMatrixMode(GL_TEXTURE_2D)", glMatrixMode, GL_TEXTURE_2D)
check("glShadeModel(GL_LINE)", glShadeModel, GL_LINE)
check("glDepthFunc(GL_FRONT)", glDepthFunc, GL_FRONT)
print("GL_DEPTH_FUNC unchanged:", get_int(GL_DEPTH_FUNC) == GL_LESS)
check("glCullFace(GL_LINE)", glCullFace, GL_LINE)
check("glFrontFace(GL_FRONT)", glFrontFace, GL_FRONT)
check("glPolygonMode(GL_FRONT, GL_LESS)", glPolygonMode, GL_FRONT, GL_LESS)
check("glBlendFunc(GL_LESS, GL_ONE)", glBlendFunc, GL_LESS, GL_ONE)
check("glAlphaFunc(GL_ONE, 0.5)", glAlphaFunc, GL_ONE, 0.5)
check("glStencilOp(GL_FRONT, GL_KEEP, GL_KEEP)", glStencilOp, GL_FRONT, GL_KEEP, GL_KEEP)
check("glHint(GL_FOG_HINT, GL_FRONT)", glHint, GL_FOG_HINT, GL_FRONT)
check("glFrustum(-1, 1, -1, 1, 0, 10)  near = 0", glFrustum, -1, 1, -1, 1, 0, 10)
check("glFrustum(-1, 1, -1, 1, 2, -5)  far < 0", glFrustum, -1, 1, -1, 1, 2, -5)
check("glFrustum(1, 1, -1, 1, 1, 10)   left = right", glFrustum, 1, 1, -1, 1, 1, 10)
check("glOrtho(-1, 1, 2, 2, -1, 1)     bottom = top", glOrtho, -1, 1, 2, 2, -1, 1)
check("glOrtho(-1, 1, -1, 1, 3, 3)     near = far", glOrtho, -1, 1, -1, 1, 3, 3)
check("glLineWidth(0)", glLineWidth, 0.0)
check("glPointSize(-2)", glPointSize, -2.0)
check("glViewport(0, 0, -1, 8)", glViewport, 0, 0, -1, 8)
check("glScissor(0, 0, 8, -8)", glScissor, 0, 0, 8, -8)
check("glClear(0x00000001)", glClear, 0x00000001)
check("glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 100)", glLightf, GL_LIGHT0, GL_SPOT_CUTOFF, 100.0)
check("glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 180)", glLightf, GL_LIGHT0, GL_SPOT_CUTOFF, 180.0)
check("glLightf(GL_LIGHT0, GL_SPOT_EXPONENT, 129)", glLightf, GL_LIGHT0, GL_SPOT_EXPONENT, 129.0)
check("glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, -1)", glLightf, GL_LIGHT0, GL_LINEAR_ATTENUATION, -1.0)
check("glMaterialf(GL_FRONT, GL_SHININESS, 200)", glMaterialf, GL_FRONT, GL_SHININESS, 200.0)
check("glFogf(GL_FOG_DENSITY, -1)", glFogf, GL_FOG_DENSITY, -1.0)
check("glFogi(GL_FOG_MODE, GL_FRONT)", glFogi, GL_FOG_MODE, GL_FRONT)
check("glPixelStorei(GL_UNPACK_ALIGNMENT, 3)", glPixelStorei, GL_UNPACK_ALIGNMENT, 3)
check("glPixelStorei(GL_PACK_ROW_LENGTH, -1)", glPixelStorei, GL_PACK_ROW_LENGTH, -1)
check("glAccum(GL_ACCUM, 1) without accum buffer", glAccum, GL_ACCUM, 1.0)
check("glDrawBuffer(GL_AUX0) without aux buffers", glDrawBuffer, GL_AUX0)
check("glReadBuffer(GL_LESS)", glReadBuffer, GL_LESS)

# matrix stacks
glMatrixMode(GL_MODELVIEW)
first = None
for i in range(1, 41):
    glPushMatrix()
    code = glGetError()
    if code != GL_NO_ERROR and first is None:
        first = (i, NAMES.get(int(code)))
print("glPushMatrix x40: first error at push", first)
print("GL_MODELVIEW_STACK_DEPTH", get_int(GL_MODELVIEW_STACK_DEPTH))
pops = 0
while pops < 50:
    glPopMatrix()
    if glGetError() != GL_NO_ERROR:
        break
    pops += 1
print("glPopMatrix succeeded", pops, "times, then GL_STACK_UNDERFLOW")
glMatrixMode(GL_PROJECTION)
check("glPopMatrix() on the projection stack", glPopMatrix)
glMatrixMode(GL_TEXTURE)
check("glPopMatrix() on the texture stack", glPopMatrix)
glMatrixMode(GL_MODELVIEW)
check("glPopAttrib() on an empty stack", glPopAttrib)
check("glPopClientAttrib() on an empty stack", glPopClientAttrib)

# glBegin / glEnd
check("glEnd() without glBegin", glEnd)
check("glBegin(GL_FRONT) (not a mode)", glBegin, GL_FRONT)
glBegin(GL_TRIANGLES)
glColor3f(1, 0, 0); glNormal3f(0, 0, 1); glTexCoord2f(0, 0); glVertex2f(0, 0)
glMaterialf(GL_FRONT, GL_SHININESS, 5.0); glEdgeFlag(GL_TRUE); glVertex2f(1, 0); glVertex2f(0, 1)
glEnd()
print("%-50s %s" % ("vertex, colour, material calls inside glBegin", error_name()))
glBegin(GL_LINES)
glEnable(GL_LIGHTING)
glEnd()
print("%-50s %s" % ("glEnable inside glBegin", error_name()))
print("GL_LIGHTING enabled afterwards:", bool(glIsEnabled(GL_LIGHTING)))
for label, func, args in (("glBegin inside glBegin", glBegin, (GL_LINES,)),
                          ("glPushMatrix inside glBegin", glPushMatrix, ()),
                          ("glLineWidth inside glBegin", glLineWidth, (2.0,)),
                          ("glNewList inside glBegin", glNewList, (5, GL_COMPILE)),
                          ("glFlush inside glBegin", glFlush, ())):
    glBegin(GL_POINTS)
    func(*args)
    glEnd()
    print("%-50s %s" % (label, error_name()))
print("GL_MODELVIEW_STACK_DEPTH", get_int(GL_MODELVIEW_STACK_DEPTH))

# display lists
check("glNewList(0, GL_COMPILE)", glNewList, 0, GL_COMPILE)
check("glNewList(1, GL_FRONT)", glNewList, 1, GL_FRONT)
check("glEndList() without glNewList", glEndList)
check("glDeleteLists(1, -1)", glDeleteLists, 1, -1)
check("glGenLists(-1)", glGenLists, -1)
check("glCallList(12345) (undefined list)", glCallList, 12345)
glNewList(7, GL_COMPILE)
check("glNewList(8, ...) while compiling 7", glNewList, 8, GL_COMPILE)
print("GL_LIST_INDEX", get_int(GL_LIST_INDEX))
glEnable(GL_FRONT)                                # compiled, not executed: error later
print("%-50s %s" % ("glEnable(GL_FRONT) compiled into a list", error_name()))
glEndList()
check("glCallList(7) (executes the bad glEnable)", glCallList, 7)

# textures and buffers
check("glBindTexture(GL_FRONT, 1)", glBindTexture, GL_FRONT, 1)
check("glTexImage2D(width -4)", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, -4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
check("glTexImage2D(border 2)", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 2, GL_RGBA, GL_UNSIGNED_BYTE, None)
check("glTexImage2D(level -1)", glTexImage2D, GL_TEXTURE_2D, -1, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
check("glTexImage2D(format GL_FRONT)", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_FRONT, GL_UNSIGNED_BYTE, None)
check("glTexImage2D(internal format 5)", glTexImage2D, GL_TEXTURE_2D, 0, 5, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, None)
check("glTexImage2D(RGBA with UNSIGNED_SHORT_5_6_5)", glTexImage2D, GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_SHORT_5_6_5, None)
check("glTexParameteri(MIN_FILTER, GL_REPEAT)", glTexParameteri, GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_REPEAT)
check("glTexParameteri(GL_FRONT, GL_LINEAR)", glTexParameteri, GL_TEXTURE_2D, GL_FRONT, GL_LINEAR)
check("glTexEnvi(ENV_MODE, GL_FRONT)", glTexEnvi, GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_FRONT)
glBindTexture(GL_TEXTURE_1D, 9)
check("glBindTexture(GL_TEXTURE_2D, 9) (9 is 1D)", glBindTexture, GL_TEXTURE_2D, 9)
glBindTexture(GL_TEXTURE_1D, 0)
check("glTexSubImage2D on an undefined image", glTexSubImage2D, GL_TEXTURE_2D, 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, None)
check("glBufferData with no buffer bound", glBufferData, GL_ARRAY_BUFFER, 16, None, GL_STATIC_DRAW)
glBindBuffer(GL_ARRAY_BUFFER, 3)
check("glBufferData(size -1)", glBufferData, GL_ARRAY_BUFFER, -1, None, GL_STATIC_DRAW)
check("glBufferData(usage GL_FRONT)", glBufferData, GL_ARRAY_BUFFER, 16, None, GL_FRONT)
check("glBindBuffer(GL_FRONT, 3)", glBindBuffer, GL_FRONT, 3)
glBindBuffer(GL_ARRAY_BUFFER, 0)
check("glDrawArrays(GL_FRONT, 0, 3) (not a mode)", glDrawArrays, GL_FRONT, 0, 3)
check("glDrawArrays(GL_TRIANGLES, 0, -3)", glDrawArrays, GL_TRIANGLES, 0, -3)

# the first error sticks until read
glEnable(GL_TEXTURE_ENV)
glLineWidth(-2.0)
first_read = error_name()
print("two errors in a row, then reads:", first_read, error_name())
# last, because Mesa 22 enters selection mode despite the error (and PyOpenGL cannot leave it)
check("glRenderMode(GL_SELECT) without a buffer", glRenderMode, GL_SELECT)
