# reference: text
# text_attrib_stack: glPushAttrib / glPopAttrib save and restore exactly the groups named
# by the mask (GL_ENABLE_BIT, GL_CURRENT_BIT, GL_DEPTH_BUFFER_BIT, GL_LINE_BIT,
# GL_POLYGON_BIT, GL_LIGHTING_BIT, GL_VIEWPORT_BIT, GL_TRANSFORM_BIT...), nested, and
# glPushClientAttrib / glPopClientAttrib the client pixel-store and vertex-array state.
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys


def state():
    def i(pname):
        return " ".join(str(int(v)) for v in np.asarray(glGetIntegerv(pname)).ravel())

    def f(pname):
        return " ".join("%.2f" % (round(float(v), 2) + 0.0) for v in np.asarray(glGetFloatv(pname)).ravel())
    enabled = "".join("1" if glIsEnabled(cap) else "0"
                      for cap in (GL_DEPTH_TEST, GL_LIGHTING, GL_BLEND, GL_CULL_FACE, GL_FOG))
    return ("enabled %s | colour %s | depth func %s mask %s | line %s | polygon mode %s cull %s | "
            "shade %s | viewport %s | matrix mode %s | unpack %s | vertex array %d"
            % (enabled, f(GL_CURRENT_COLOR), i(GL_DEPTH_FUNC), i(GL_DEPTH_WRITEMASK),
               f(GL_LINE_WIDTH), i(GL_POLYGON_MODE), i(GL_CULL_FACE_MODE), i(GL_SHADE_MODEL),
               i(GL_VIEWPORT), i(GL_MATRIX_MODE), i(GL_UNPACK_ALIGNMENT),
               int(bool(glIsEnabled(GL_VERTEX_ARRAY)))))


def change_everything(step):
    glEnable(GL_DEPTH_TEST) if step % 2 else glDisable(GL_DEPTH_TEST)
    glEnable(GL_LIGHTING)
    glEnable(GL_BLEND)
    glColor3f(0.1 * step, 0.2, 0.3)
    glDepthFunc(GL_GREATER)
    glDepthMask(GL_FALSE)
    glLineWidth(2.0 + step)
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE)
    glCullFace(GL_FRONT)
    glShadeModel(GL_FLAT)
    glViewport(1, 2, 3 + step, 4)
    glMatrixMode(GL_TEXTURE)
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1)
    glEnableClientState(GL_VERTEX_ARRAY)


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(40, 30)
glutCreateWindow(b"text_attrib_stack")
print("initial:", state())
masks = [("GL_ENABLE_BIT", GL_ENABLE_BIT), ("GL_CURRENT_BIT", GL_CURRENT_BIT),
         ("GL_DEPTH_BUFFER_BIT", GL_DEPTH_BUFFER_BIT), ("GL_LINE_BIT", GL_LINE_BIT),
         ("GL_POLYGON_BIT", GL_POLYGON_BIT), ("GL_LIGHTING_BIT", GL_LIGHTING_BIT),
         ("GL_VIEWPORT_BIT", GL_VIEWPORT_BIT), ("GL_TRANSFORM_BIT", GL_TRANSFORM_BIT),
         ("GL_ALL_ATTRIB_BITS", GL_ALL_ATTRIB_BITS)]
for step, (label, mask) in enumerate(masks):
    before = state()
    glPushAttrib(mask)
    glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS if step % 2 else GL_CLIENT_PIXEL_STORE_BIT)
    change_everything(step)
    glPopClientAttrib()
    glPopAttrib()
    print("push %s, change, pop:" % label, state())
    # undo what the group did not restore, back to the same starting point
    glDisable(GL_DEPTH_TEST); glDisable(GL_LIGHTING); glDisable(GL_BLEND)
    glColor3f(1, 1, 1); glDepthFunc(GL_LESS); glDepthMask(GL_TRUE); glLineWidth(1)
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL); glCullFace(GL_BACK); glShadeModel(GL_SMOOTH)
    glViewport(0, 0, 40, 30); glMatrixMode(GL_MODELVIEW); glPixelStorei(GL_UNPACK_ALIGNMENT, 4)
    glDisableClientState(GL_VERTEX_ARRAY)
    assert state() == before
glPushAttrib(GL_ENABLE_BIT)
glEnable(GL_FOG)
glPushAttrib(GL_ENABLE_BIT | GL_CURRENT_BIT)
glEnable(GL_CULL_FACE)
glColor3f(0, 1, 0)
print("nested, depth", int(np.asarray(glGetIntegerv(GL_ATTRIB_STACK_DEPTH)).ravel()[0]), state())
glPopAttrib()
print("after inner pop:", state())
glPopAttrib()
print("after outer pop:", state())
print("glGetError", int(glGetError()))
