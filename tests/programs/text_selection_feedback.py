# reference: text
# text_selection_feedback: glRenderMode(GL_SELECT) with gluPickMatrix and the name stack
# (glInitNames / glPushName / glLoadName / glPopName): the hit records (name counts, names,
# depth range scaled to [0, 1]); and glRenderMode(GL_FEEDBACK) with GL_3D_COLOR: the tokens
# and window coordinates of a triangle, a line, a point and a glPassThrough marker.
from OpenGL.GL import *
from OpenGL.GLU import *
from OpenGL.GLUT import *
import sys


def scene():
    glLoadName(1)
    glBegin(GL_QUADS)
    glVertex3f(10, 10, 0); glVertex3f(40, 10, 0); glVertex3f(40, 40, 0); glVertex3f(10, 40, 0)
    glEnd()
    glPushName(2)
    glBegin(GL_TRIANGLES)
    glVertex3f(20, 20, -0.5); glVertex3f(60, 20, 0.5); glVertex3f(20, 60, 0.5)
    glEnd()
    glLoadName(3)
    glBegin(GL_POINTS)
    glVertex3f(30, 30, 0.2)
    glEnd()
    glPopName()
    glLoadName(4)
    glBegin(GL_LINES)
    glVertex3f(50, 5, 0); glVertex3f(60, 15, 0)
    glEnd()


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH)
glutInitWindowSize(64, 64)
glutCreateWindow(b"text_selection_feedback")
glViewport(0, 0, 64, 64)
viewport = glGetIntegerv(GL_VIEWPORT)
for pick in ((30, 30), (15, 15), (55, 10), (62, 62)):
    glSelectBuffer(64)
    glRenderMode(GL_SELECT)
    glInitNames()
    glPushName(0)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluPickMatrix(pick[0], pick[1], 4, 4, viewport)
    glOrtho(0, 64, 0, 64, -1, 1)
    glMatrixMode(GL_MODELVIEW)
    glLoadIdentity()
    scene()
    hits = glRenderMode(GL_RENDER)
    records = []
    for record in hits:
        near, far, names = record[0], record[1], record[2]
        records.append("depth %.3f..%.3f names %s" % (near, far, list(int(n) for n in names)))
    print("pick at %s: %d hits" % (pick, len(records)))
    for line in records:
        print("   ", line)
glMatrixMode(GL_PROJECTION)
glLoadIdentity()
glOrtho(0, 64, 0, 64, -1, 1)
glMatrixMode(GL_MODELVIEW)
glLoadIdentity()
glFeedbackBuffer(256, GL_3D_COLOR)
glRenderMode(GL_FEEDBACK)
glColor3f(1, 0.5, 0)
glBegin(GL_TRIANGLES)
glVertex3f(10, 10, 0); glVertex3f(40, 10, 0.5); glVertex3f(10, 40, -0.5)
glEnd()
glPassThrough(7.0)
glColor3f(0, 0, 1)
glBegin(GL_LINES)
glVertex3f(5, 5, 0); glVertex3f(100, 5, 0)          # clipped at the right edge
glEnd()
glBegin(GL_POINTS)
glVertex3f(32, 32, 0); glVertex3f(-5, 32, 0)         # the second is clipped away
glEnd()
records = glRenderMode(GL_RENDER)       # PyOpenGL parses the buffer into records
print("feedback records:", len(records))
for record in records:
    token, items = int(record[0]), record[1:]
    parts = []
    for item in items:
        if hasattr(item, "vertex"):
            parts.append("(%s | %s)" % (" ".join("%.2f" % (round(v, 2) + 0.0) for v in item.vertex),
                                        " ".join("%.2f" % (round(v, 2) + 0.0) for v in item.color)))
        else:
            parts.append("%.2f" % float(item))
    print("    token 0x%x:" % token, " ".join(parts))
print("glGetError", int(glGetError()))
