# reference: text
# text_defaults: the initial value of GL state (GL 1.x specification tables), read with
# glGetIntegerv / glGetFloatv / glGetBooleanv / glIsEnabled / glGet{Light,Material,TexEnv,
# TexParameter}.  Values are formatted by the query used, not by the returned type.
from OpenGL.GL import *
from OpenGL.GLUT import *
import numpy as np
import sys


def ints(label, pname):
    print(label, " ".join(str(int(v)) for v in np.asarray(glGetIntegerv(pname)).ravel()))


def floats(label, values):
    print(label, " ".join("%.4f" % (round(float(v), 4) + 0.0) for v in np.asarray(values).ravel()))


def bools(label, pname):
    print(label, " ".join("1" if v else "0" for v in np.asarray(glGetBooleanv(pname)).ravel()))


glutInit(sys.argv)
glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL)
glutInitWindowSize(64, 48)
glutCreateWindow(b"text_defaults")

for name in ("GL_MATRIX_MODE", "GL_SHADE_MODEL", "GL_FRONT_FACE", "GL_CULL_FACE_MODE",
             "GL_POLYGON_MODE", "GL_DEPTH_FUNC", "GL_BLEND_SRC", "GL_BLEND_DST",
             "GL_BLEND_EQUATION", "GL_ALPHA_TEST_FUNC", "GL_STENCIL_FUNC", "GL_STENCIL_REF",
             "GL_STENCIL_FAIL", "GL_STENCIL_PASS_DEPTH_FAIL", "GL_STENCIL_PASS_DEPTH_PASS",
             "GL_STENCIL_CLEAR_VALUE", "GL_LOGIC_OP_MODE", "GL_FOG_MODE", "GL_LINE_STIPPLE_PATTERN",
             "GL_LINE_STIPPLE_REPEAT", "GL_VIEWPORT", "GL_SCISSOR_BOX", "GL_UNPACK_ALIGNMENT",
             "GL_PACK_ALIGNMENT", "GL_UNPACK_ROW_LENGTH", "GL_LIST_BASE", "GL_LIST_INDEX",
             "GL_LIST_MODE", "GL_RENDER_MODE", "GL_MODELVIEW_STACK_DEPTH",
             "GL_PROJECTION_STACK_DEPTH", "GL_TEXTURE_STACK_DEPTH", "GL_ATTRIB_STACK_DEPTH",
             "GL_CLIENT_ATTRIB_STACK_DEPTH", "GL_NAME_STACK_DEPTH", "GL_TEXTURE_BINDING_1D",
             "GL_TEXTURE_BINDING_2D", "GL_ARRAY_BUFFER_BINDING", "GL_ELEMENT_ARRAY_BUFFER_BINDING",
             "GL_COLOR_MATERIAL_FACE", "GL_COLOR_MATERIAL_PARAMETER", "GL_PERSPECTIVE_CORRECTION_HINT",
             "GL_FOG_HINT", "GL_VERTEX_ARRAY_SIZE", "GL_VERTEX_ARRAY_TYPE", "GL_VERTEX_ARRAY_STRIDE",
             "GL_COLOR_ARRAY_SIZE", "GL_TEXTURE_COORD_ARRAY_SIZE", "GL_DRAW_BUFFER", "GL_READ_BUFFER"):
    ints(name, globals()[name])

for name in ("GL_CURRENT_COLOR", "GL_CURRENT_NORMAL", "GL_CURRENT_TEXTURE_COORDS",
             "GL_CURRENT_RASTER_POSITION", "GL_CURRENT_RASTER_COLOR", "GL_CURRENT_RASTER_DISTANCE",
             "GL_CURRENT_RASTER_TEXTURE_COORDS", "GL_POINT_SIZE", "GL_LINE_WIDTH", "GL_DEPTH_RANGE",
             "GL_DEPTH_CLEAR_VALUE", "GL_COLOR_CLEAR_VALUE", "GL_ACCUM_CLEAR_VALUE",
             "GL_ALPHA_TEST_REF", "GL_FOG_DENSITY", "GL_FOG_START", "GL_FOG_END", "GL_FOG_COLOR",
             "GL_LIGHT_MODEL_AMBIENT", "GL_ZOOM_X", "GL_ZOOM_Y", "GL_RED_SCALE", "GL_RED_BIAS",
             "GL_POLYGON_OFFSET_FACTOR", "GL_POLYGON_OFFSET_UNITS", "GL_BLEND_COLOR"):
    floats(name, glGetFloatv(globals()[name]))

for name in ("GL_DEPTH_WRITEMASK", "GL_COLOR_WRITEMASK", "GL_CURRENT_RASTER_POSITION_VALID",
             "GL_EDGE_FLAG", "GL_LIGHT_MODEL_LOCAL_VIEWER", "GL_LIGHT_MODEL_TWO_SIDE",
             "GL_DOUBLEBUFFER", "GL_RGBA_MODE", "GL_MAP_COLOR", "GL_UNPACK_SWAP_BYTES"):
    bools(name, globals()[name])

for name in ("GL_DEPTH_TEST", "GL_LIGHTING", "GL_LIGHT0", "GL_CULL_FACE", "GL_BLEND", "GL_DITHER",
             "GL_TEXTURE_1D", "GL_TEXTURE_2D", "GL_FOG", "GL_STENCIL_TEST", "GL_ALPHA_TEST",
             "GL_SCISSOR_TEST", "GL_NORMALIZE", "GL_RESCALE_NORMAL", "GL_COLOR_MATERIAL",
             "GL_LINE_STIPPLE", "GL_POLYGON_STIPPLE", "GL_POLYGON_OFFSET_FILL", "GL_CLIP_PLANE0",
             "GL_COLOR_LOGIC_OP", "GL_TEXTURE_GEN_S", "GL_POINT_SMOOTH", "GL_LINE_SMOOTH",
             "GL_POLYGON_SMOOTH", "GL_VERTEX_ARRAY", "GL_COLOR_ARRAY", "GL_NORMAL_ARRAY",
             "GL_TEXTURE_COORD_ARRAY"):
    print("glIsEnabled(%s)" % name, int(bool(glIsEnabled(globals()[name]))))

for light in ("GL_LIGHT0", "GL_LIGHT1"):
    for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_POSITION", "GL_SPOT_DIRECTION"):
        floats("glGetLightfv(%s, %s)" % (light, pname),
               glGetLightfv(globals()[light], globals()[pname]))
    for pname in ("GL_SPOT_EXPONENT", "GL_SPOT_CUTOFF", "GL_CONSTANT_ATTENUATION",
                  "GL_LINEAR_ATTENUATION", "GL_QUADRATIC_ATTENUATION"):
        floats("glGetLightfv(%s, %s)" % (light, pname),
               glGetLightfv(globals()[light], globals()[pname]))
for face in ("GL_FRONT", "GL_BACK"):
    for pname in ("GL_AMBIENT", "GL_DIFFUSE", "GL_SPECULAR", "GL_EMISSION", "GL_SHININESS"):
        floats("glGetMaterialfv(%s, %s)" % (face, pname),
               glGetMaterialfv(globals()[face], globals()[pname]))
print("GL_TEXTURE_ENV_MODE", int(np.asarray(glGetTexEnviv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE)).ravel()[0]))
floats("GL_TEXTURE_ENV_COLOR", glGetTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR))
for pname in ("GL_TEXTURE_MIN_FILTER", "GL_TEXTURE_MAG_FILTER", "GL_TEXTURE_WRAP_S",
              "GL_TEXTURE_WRAP_T"):
    print("glGetTexParameteriv(GL_TEXTURE_2D, %s)" % pname,
          int(np.asarray(glGetTexParameteriv(GL_TEXTURE_2D, globals()[pname])).ravel()[0]))
floats("GL_TEXTURE_BORDER_COLOR", glGetTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR))
floats("glGetClipPlane(GL_CLIP_PLANE0)", glGetClipPlane(GL_CLIP_PLANE0))
print("glGetError", int(glGetError()))
