"""State queries and switches (§6.1, §2.5): glEnable/glDisable/glIsEnabled, glGet*,
glGetString, glGetError, glPushAttrib/glPopAttrib, glPushClientAttrib/glPopClientAttrib,
glHint.

glGet* converts between the state's type and the query's as §6.1.2 says: a boolean query
of a number is "non-zero"; an integer query of a float rounds, except for colours,
normals and depth values, which map [-1, 1] linearly onto the whole integer range.
Results come back as PyOpenGL returns them: a NumPy scalar for one value, a 1-D array for
several, a 4x4 array for matrices.
"""
import numpy as np

import softgl
from softgl.engine import context as _cx
from softgl.engine import framebuffer as _fbm
from softgl.engine import state as S
from softgl.engine.matrices import to_gl
from softgl.GL import constants as C
from softgl.GL._command import (GL_INVALID_ENUM, GL_INVALID_OPERATION, GL_STACK_OVERFLOW,
                                GL_STACK_UNDERFLOW, GL_INVALID_VALUE, command, fail, touch)

VENDOR = b"softgl"
RENDERER = b"softgl (software rasterizer, Numba)"
VERSION = b"1.5 softgl " + softgl.__version__.encode()
EXTENSIONS = (b"GL_ARB_multitexture GL_ARB_texture_env_add GL_ARB_texture_env_combine "
              b"GL_ARB_texture_env_crossbar GL_ARB_texture_env_dot3 GL_ARB_texture_cube_map "
              b"GL_ARB_texture_border_clamp GL_ARB_texture_mirrored_repeat "
              b"GL_ARB_vertex_buffer_object GL_ARB_point_parameters GL_ARB_window_pos "
              b"GL_ARB_transpose_matrix GL_ARB_occlusion_query GL_ARB_texture_non_power_of_two "
              b"GL_EXT_abgr GL_EXT_bgra GL_EXT_blend_color GL_EXT_blend_minmax "
              b"GL_EXT_blend_subtract GL_EXT_blend_func_separate GL_EXT_blend_logic_op "
              b"GL_EXT_fog_coord GL_EXT_secondary_color GL_EXT_separate_specular_color "
              b"GL_EXT_stencil_wrap GL_EXT_texture3D GL_EXT_texture_edge_clamp "
              b"GL_EXT_texture_env_add GL_EXT_texture_env_combine GL_EXT_texture_lod_bias "
              b"GL_EXT_texture_object GL_EXT_vertex_array GL_EXT_draw_range_elements "
              b"GL_EXT_multi_draw_arrays GL_EXT_rescale_normal GL_EXT_polygon_offset "
              b"GL_EXT_texture_filter_anisotropic GL_SGIS_generate_mipmap "
              b"GL_SGIS_texture_lod GL_SGIS_texture_edge_clamp GL_SGIS_texture_border_clamp")

__all__ = ["glEnable", "glDisable", "glIsEnabled", "glGetBooleanv", "glGetIntegerv",
           "glGetFloatv", "glGetDoublev", "glGetString", "glGetError", "glPushAttrib",
           "glPopAttrib", "glPushClientAttrib", "glPopClientAttrib", "glHint",
           "glGetBoolean", "glGetInteger", "glGetFloat", "glGetDouble"]


# ---------------------------------------------------------------- capabilities
def _cap_key(ctx, cap):
    """The key of a capability in State.enabled, or None if cap is not one."""
    cap = int(cap)
    if cap in S.GLOBAL_CAPS:
        return cap
    if cap in S.UNIT_CAPS:
        return (cap, ctx.state.active_texture)
    return None


@command()
def glEnable(cap):
    ctx = _cx.get()
    key = _cap_key(ctx, cap)
    if key is None:
        fail(GL_INVALID_ENUM, glEnable, (cap,))
        return
    ctx.state.enabled[key] = True
    touch(ctx)


@command()
def glDisable(cap):
    ctx = _cx.get()
    key = _cap_key(ctx, cap)
    if key is None:
        fail(GL_INVALID_ENUM, glDisable, (cap,))
        return
    ctx.state.enabled[key] = False
    touch(ctx)


# client-state arrays answer glIsEnabled too
_CLIENT_ARRAYS = {C.GL_VERTEX_ARRAY: "vertex", C.GL_NORMAL_ARRAY: "normal",
                  C.GL_COLOR_ARRAY: "color", C.GL_INDEX_ARRAY: "index",
                  C.GL_TEXTURE_COORD_ARRAY: None, C.GL_EDGE_FLAG_ARRAY: "edge_flag",
                  C.GL_FOG_COORD_ARRAY: "fog_coord",
                  C.GL_SECONDARY_COLOR_ARRAY: "secondary_color"}


def _client_array(ctx, cap):
    name = _CLIENT_ARRAYS[cap]
    if name is None:
        name = "texcoord%d" % ctx.state.client_active_texture
    return ctx.state.arrays[name]


@command(compiled=False)
def glIsEnabled(cap):
    ctx = _cx.get()
    cap = int(cap)
    if cap in _CLIENT_ARRAYS:
        return int(_client_array(ctx, cap).enabled)
    key = _cap_key(ctx, cap)
    if key is None:
        fail(GL_INVALID_ENUM, glIsEnabled, (cap,))
        return 0
    return int(ctx.state.enabled[key])


# ---------------------------------------------------------------- glGet
# kinds: B boolean, I integer, E enum, F float, N normalised float (colours, normals,
# depth: linear to the integer range), M matrix
def _float_to_int_normalized(v):
    """Mesa's conversion of a stored float32 to the integer range: trunc(c * (2^31 - 1))."""
    v = min(1.0, max(-1.0, float(np.float32(v))))
    return int(v * 2147483647.0)


def _fb(ctx):
    return ctx.framebuffer


def _unit(ctx):
    return ctx.state.texture_units[ctx.state.active_texture]


def _binding(target):
    return lambda c: [_unit(c).binding[target]]


def _arr(name, field):
    return lambda c: [getattr(c.state.arrays[name], field)]


def _tex_arr(field):
    return lambda c: [getattr(c.state.arrays["texcoord%d" % c.state.client_active_texture], field)]


def _enabled(cap):
    return lambda c: [c.state.enabled[cap]]


def _st(field):
    return lambda c: [getattr(c.state, field)]


def _stv(field):
    return lambda c: list(getattr(c.state, field))


def _build_table():
    t = {}

    def add(pname, kind, getter):
        t[int(pname)] = (kind, getter)

    st = _st
    stv = _stv
    # current values
    add(C.GL_CURRENT_COLOR, "N", stv("current_color"))
    add(C.GL_CURRENT_SECONDARY_COLOR, "N", stv("current_secondary_color"))
    add(C.GL_CURRENT_INDEX, "F", st("current_index"))
    add(C.GL_CURRENT_NORMAL, "N", stv("current_normal"))
    add(C.GL_CURRENT_TEXTURE_COORDS, "F",
        lambda c: list(c.state.current_texcoord[c.state.active_texture]))
    add(C.GL_CURRENT_FOG_COORD, "F", st("current_fog_coord"))
    add(C.GL_EDGE_FLAG, "B", st("current_edge_flag"))
    add(C.GL_CURRENT_RASTER_POSITION, "F", stv("raster_pos"))
    add(C.GL_CURRENT_RASTER_DISTANCE, "F", st("raster_distance"))
    add(C.GL_CURRENT_RASTER_COLOR, "N", stv("raster_color"))
    add(C.GL_CURRENT_RASTER_SECONDARY_COLOR, "N", stv("raster_secondary_color"))
    add(C.GL_CURRENT_RASTER_INDEX, "F", st("raster_index"))
    add(C.GL_CURRENT_RASTER_TEXTURE_COORDS, "F",
        lambda c: list(c.state.raster_texcoord[c.state.active_texture]))
    add(C.GL_CURRENT_RASTER_POSITION_VALID, "B", st("raster_valid"))
    # vertex arrays
    for cap, name in _CLIENT_ARRAYS.items():
        if name is not None:
            add(cap, "B", _arr(name, "enabled"))
    add(C.GL_TEXTURE_COORD_ARRAY, "B", _tex_arr("enabled"))
    for name, base in (("vertex", "GL_VERTEX_ARRAY"), ("normal", "GL_NORMAL_ARRAY"),
                       ("color", "GL_COLOR_ARRAY"), ("index", "GL_INDEX_ARRAY"),
                       ("edge_flag", "GL_EDGE_FLAG_ARRAY"), ("fog_coord", "GL_FOG_COORD_ARRAY"),
                       ("secondary_color", "GL_SECONDARY_COLOR_ARRAY")):
        if hasattr(C, base + "_SIZE"):
            add(getattr(C, base + "_SIZE"), "I", _arr(name, "size"))
        if hasattr(C, base + "_TYPE"):
            add(getattr(C, base + "_TYPE"), "E", _arr(name, "type"))
        add(getattr(C, base + "_STRIDE"), "I", _arr(name, "stride"))
        add(getattr(C, base + "_BUFFER_BINDING"), "I", _arr(name, "buffer"))
    add(C.GL_TEXTURE_COORD_ARRAY_SIZE, "I", _tex_arr("size"))
    add(C.GL_TEXTURE_COORD_ARRAY_TYPE, "E", _tex_arr("type"))
    add(C.GL_TEXTURE_COORD_ARRAY_STRIDE, "I", _tex_arr("stride"))
    add(C.GL_TEXTURE_COORD_ARRAY_BUFFER_BINDING, "I", _tex_arr("buffer"))
    add(C.GL_CLIENT_ACTIVE_TEXTURE, "E", lambda c: [C.GL_TEXTURE0 + c.state.client_active_texture])
    add(C.GL_ARRAY_BUFFER_BINDING, "I", st("array_buffer_binding"))
    add(C.GL_ELEMENT_ARRAY_BUFFER_BINDING, "I", st("element_array_buffer_binding"))
    # transformation
    add(C.GL_MODELVIEW_MATRIX, "M", lambda c: c.modelview.top)
    add(C.GL_PROJECTION_MATRIX, "M", lambda c: c.projection.top)
    add(C.GL_TEXTURE_MATRIX, "M", lambda c: c.texture_matrix[c.state.active_texture].top)
    add(C.GL_COLOR_MATRIX, "M", lambda c: c.color_matrix.top)
    add(C.GL_TRANSPOSE_MODELVIEW_MATRIX, "M", lambda c: c.modelview.top.T)
    add(C.GL_TRANSPOSE_PROJECTION_MATRIX, "M", lambda c: c.projection.top.T)
    add(C.GL_TRANSPOSE_TEXTURE_MATRIX, "M", lambda c: c.texture_matrix[c.state.active_texture].top.T)
    add(C.GL_TRANSPOSE_COLOR_MATRIX, "M", lambda c: c.color_matrix.top.T)
    add(C.GL_MODELVIEW_STACK_DEPTH, "I", lambda c: [c.modelview.depth])
    add(C.GL_PROJECTION_STACK_DEPTH, "I", lambda c: [c.projection.depth])
    add(C.GL_TEXTURE_STACK_DEPTH, "I", lambda c: [c.texture_matrix[c.state.active_texture].depth])
    add(C.GL_COLOR_MATRIX_STACK_DEPTH, "I", lambda c: [c.color_matrix.depth])
    add(C.GL_VIEWPORT, "I", stv("viewport"))
    add(C.GL_DEPTH_RANGE, "N", stv("depth_range"))
    add(C.GL_MATRIX_MODE, "E", st("matrix_mode"))
    # colouring and lighting
    add(C.GL_SHADE_MODEL, "E", st("shade_model"))
    add(C.GL_COLOR_MATERIAL_FACE, "E", st("color_material_face"))
    add(C.GL_COLOR_MATERIAL_PARAMETER, "E", st("color_material_parameter"))
    add(C.GL_LIGHT_MODEL_AMBIENT, "N", stv("light_model_ambient"))
    add(C.GL_LIGHT_MODEL_LOCAL_VIEWER, "B", st("light_model_local_viewer"))
    add(C.GL_LIGHT_MODEL_TWO_SIDE, "B", st("light_model_two_side"))
    add(C.GL_LIGHT_MODEL_COLOR_CONTROL, "E", st("light_model_color_control"))
    add(C.GL_FOG_COLOR, "N", stv("fog_color"))
    add(C.GL_FOG_INDEX, "F", st("fog_index"))
    add(C.GL_FOG_DENSITY, "F", st("fog_density"))
    add(C.GL_FOG_START, "F", st("fog_start"))
    add(C.GL_FOG_END, "F", st("fog_end"))
    add(C.GL_FOG_MODE, "E", st("fog_mode"))
    add(C.GL_FOG_COORD_SRC, "E", st("fog_coord_src"))
    # rasterization
    add(C.GL_POINT_SIZE, "F", st("point_size"))
    add(C.GL_POINT_SIZE_MIN, "F", st("point_size_min"))
    add(C.GL_POINT_SIZE_MAX, "F", st("point_size_max"))
    add(C.GL_POINT_FADE_THRESHOLD_SIZE, "F", st("point_fade_threshold"))
    add(C.GL_POINT_DISTANCE_ATTENUATION, "F", stv("point_distance_attenuation"))
    add(C.GL_POINT_SPRITE_COORD_ORIGIN, "E", st("point_sprite_origin"))
    add(C.GL_LINE_WIDTH, "F", st("line_width"))
    add(C.GL_LINE_STIPPLE_PATTERN, "I", st("line_stipple_pattern"))
    add(C.GL_LINE_STIPPLE_REPEAT, "I", st("line_stipple_repeat"))
    add(C.GL_CULL_FACE_MODE, "E", st("cull_face_mode"))
    add(C.GL_FRONT_FACE, "E", st("front_face"))
    add(C.GL_POLYGON_MODE, "E", stv("polygon_mode"))
    add(C.GL_POLYGON_OFFSET_FACTOR, "F", st("polygon_offset_factor"))
    add(C.GL_POLYGON_OFFSET_UNITS, "F", st("polygon_offset_units"))
    # multisample
    add(C.GL_SAMPLE_COVERAGE_VALUE, "F", st("sample_coverage_value"))
    add(C.GL_SAMPLE_COVERAGE_INVERT, "B", st("sample_coverage_invert"))
    add(C.GL_SAMPLE_BUFFERS, "I", lambda c: [0])
    add(C.GL_SAMPLES, "I", lambda c: [0])
    # texturing
    add(C.GL_TEXTURE_BINDING_1D, "I", _binding(C.GL_TEXTURE_1D))
    add(C.GL_TEXTURE_BINDING_2D, "I", _binding(C.GL_TEXTURE_2D))
    add(C.GL_TEXTURE_BINDING_3D, "I", _binding(C.GL_TEXTURE_3D))
    add(C.GL_TEXTURE_BINDING_CUBE_MAP, "I", _binding(C.GL_TEXTURE_CUBE_MAP))
    add(C.GL_ACTIVE_TEXTURE, "E", lambda c: [C.GL_TEXTURE0 + c.state.active_texture])
    # pixel operations
    add(C.GL_SCISSOR_BOX, "I", stv("scissor_box"))
    add(C.GL_ALPHA_TEST_FUNC, "E", st("alpha_func"))
    add(C.GL_ALPHA_TEST_REF, "N", st("alpha_ref"))
    add(C.GL_STENCIL_FUNC, "E", st("stencil_func"))
    add(C.GL_STENCIL_VALUE_MASK, "I", st("stencil_value_mask"))
    add(C.GL_STENCIL_REF, "I", st("stencil_ref"))
    add(C.GL_STENCIL_FAIL, "E", st("stencil_fail"))
    add(C.GL_STENCIL_PASS_DEPTH_FAIL, "E", st("stencil_pass_depth_fail"))
    add(C.GL_STENCIL_PASS_DEPTH_PASS, "E", st("stencil_pass_depth_pass"))
    add(C.GL_DEPTH_FUNC, "E", st("depth_func"))
    add(C.GL_BLEND_SRC, "E", st("blend_src_rgb"))
    add(C.GL_BLEND_DST, "E", st("blend_dst_rgb"))
    add(C.GL_BLEND_SRC_RGB, "E", st("blend_src_rgb"))
    add(C.GL_BLEND_DST_RGB, "E", st("blend_dst_rgb"))
    add(C.GL_BLEND_SRC_ALPHA, "E", st("blend_src_alpha"))
    add(C.GL_BLEND_DST_ALPHA, "E", st("blend_dst_alpha"))
    add(C.GL_BLEND_EQUATION_RGB, "E", st("blend_equation_rgb"))
    add(C.GL_BLEND_EQUATION_ALPHA, "E", st("blend_equation_alpha"))
    add(C.GL_BLEND_COLOR, "N", stv("blend_color"))
    add(C.GL_LOGIC_OP_MODE, "E", st("logic_op_mode"))
    # framebuffer control
    add(C.GL_DRAW_BUFFER, "E", st("draw_buffer"))
    add(C.GL_READ_BUFFER, "E", st("read_buffer"))
    add(C.GL_INDEX_WRITEMASK, "I", st("index_writemask"))
    add(C.GL_COLOR_WRITEMASK, "B", stv("color_writemask"))
    add(C.GL_DEPTH_WRITEMASK, "B", st("depth_writemask"))
    add(C.GL_STENCIL_WRITEMASK, "I", st("stencil_writemask"))
    add(C.GL_COLOR_CLEAR_VALUE, "N", stv("color_clear_value"))
    add(C.GL_INDEX_CLEAR_VALUE, "F", st("index_clear_value"))
    add(C.GL_DEPTH_CLEAR_VALUE, "N", st("depth_clear_value"))
    add(C.GL_STENCIL_CLEAR_VALUE, "I", st("stencil_clear_value"))
    add(C.GL_ACCUM_CLEAR_VALUE, "N", stv("accum_clear_value"))
    # pixels
    for prefix, attr in (("UNPACK", "unpack"), ("PACK", "pack")):
        for field, suffix, kind in (("swap_bytes", "SWAP_BYTES", "B"), ("lsb_first", "LSB_FIRST", "B"),
                                    ("row_length", "ROW_LENGTH", "I"), ("skip_rows", "SKIP_ROWS", "I"),
                                    ("skip_pixels", "SKIP_PIXELS", "I"), ("alignment", "ALIGNMENT", "I"),
                                    ("image_height", "IMAGE_HEIGHT", "I"), ("skip_images", "SKIP_IMAGES", "I")):
            add(getattr(C, "GL_%s_%s" % (prefix, suffix)), kind,
                (lambda a, f: lambda c: [getattr(getattr(c.state, a), f)])(attr, field))
    for pname in (C.GL_MAP_COLOR, C.GL_MAP_STENCIL):
        add(pname, "B", (lambda p: lambda c: [c.state.pixel_transfer[p]])(pname))
    for pname in (C.GL_INDEX_SHIFT, C.GL_INDEX_OFFSET):
        add(pname, "I", (lambda p: lambda c: [c.state.pixel_transfer[p]])(pname))
    for pname in (C.GL_RED_SCALE, C.GL_GREEN_SCALE, C.GL_BLUE_SCALE, C.GL_ALPHA_SCALE,
                  C.GL_DEPTH_SCALE, C.GL_RED_BIAS, C.GL_GREEN_BIAS, C.GL_BLUE_BIAS,
                  C.GL_ALPHA_BIAS, C.GL_DEPTH_BIAS):
        add(pname, "F", (lambda p: lambda c: [c.state.pixel_transfer[p]])(pname))
    add(C.GL_ZOOM_X, "F", lambda c: [c.state.pixel_zoom[0]])
    add(C.GL_ZOOM_Y, "F", lambda c: [c.state.pixel_zoom[1]])
    for m in S.PIXEL_MAPS:
        add(m + (C.GL_PIXEL_MAP_I_TO_I_SIZE - C.GL_PIXEL_MAP_I_TO_I), "I",
            (lambda mm: lambda c: [len(c.state.pixel_maps[mm])])(m))
    # evaluators
    add(C.GL_MAP1_GRID_DOMAIN, "F", lambda c: c.state.map1_grid[1:3])
    add(C.GL_MAP2_GRID_DOMAIN, "F", lambda c: [c.state.map2_grid[1], c.state.map2_grid[2],
                                               c.state.map2_grid[4], c.state.map2_grid[5]])
    add(C.GL_MAP1_GRID_SEGMENTS, "I", lambda c: [c.state.map1_grid[0]])
    add(C.GL_MAP2_GRID_SEGMENTS, "I", lambda c: [c.state.map2_grid[0], c.state.map2_grid[3]])
    # hints
    for h in S.HINT_TARGETS:
        add(h, "E", (lambda hh: lambda c: [c.state.hints[hh]])(h))
    # implementation-dependent values (Tables 6.34-6.36)
    add(C.GL_MAX_LIGHTS, "I", lambda c: [S.MAX_LIGHTS])
    add(C.GL_MAX_CLIP_PLANES, "I", lambda c: [S.MAX_CLIP_PLANES])
    add(C.GL_MAX_MODELVIEW_STACK_DEPTH, "I", lambda c: [S.MAX_MODELVIEW_STACK_DEPTH])
    add(C.GL_MAX_PROJECTION_STACK_DEPTH, "I", lambda c: [S.MAX_PROJECTION_STACK_DEPTH])
    add(C.GL_MAX_TEXTURE_STACK_DEPTH, "I", lambda c: [S.MAX_TEXTURE_STACK_DEPTH])
    add(C.GL_MAX_COLOR_MATRIX_STACK_DEPTH, "I", lambda c: [2])
    add(C.GL_SUBPIXEL_BITS, "I", lambda c: [S.SUBPIXEL_BITS])
    add(C.GL_MAX_3D_TEXTURE_SIZE, "I", lambda c: [S.MAX_3D_TEXTURE_SIZE])
    add(C.GL_MAX_TEXTURE_SIZE, "I", lambda c: [S.MAX_TEXTURE_SIZE])
    add(C.GL_MAX_CUBE_MAP_TEXTURE_SIZE, "I", lambda c: [S.MAX_CUBE_MAP_TEXTURE_SIZE])
    add(C.GL_MAX_TEXTURE_LOD_BIAS, "F", lambda c: [S.MAX_TEXTURE_LOD_BIAS])
    add(C.GL_MAX_PIXEL_MAP_TABLE, "I", lambda c: [S.MAX_PIXEL_MAP_TABLE])
    add(C.GL_MAX_NAME_STACK_DEPTH, "I", lambda c: [S.MAX_NAME_STACK_DEPTH])
    add(C.GL_MAX_LIST_NESTING, "I", lambda c: [S.MAX_LIST_NESTING])
    add(C.GL_MAX_EVAL_ORDER, "I", lambda c: [S.MAX_EVAL_ORDER])
    add(C.GL_MAX_VIEWPORT_DIMS, "I", lambda c: list(S.MAX_VIEWPORT_DIMS))
    add(C.GL_MAX_ATTRIB_STACK_DEPTH, "I", lambda c: [S.MAX_ATTRIB_STACK_DEPTH])
    add(C.GL_MAX_CLIENT_ATTRIB_STACK_DEPTH, "I", lambda c: [S.MAX_CLIENT_ATTRIB_STACK_DEPTH])
    add(C.GL_MAX_TEXTURE_UNITS, "I", lambda c: [S.MAX_TEXTURE_UNITS])
    add(C.GL_MAX_ELEMENTS_VERTICES, "I", lambda c: [S.MAX_ELEMENTS])
    add(C.GL_MAX_ELEMENTS_INDICES, "I", lambda c: [S.MAX_ELEMENTS])
    add(C.GL_ALIASED_POINT_SIZE_RANGE, "F", lambda c: list(S.ALIASED_POINT_SIZE_RANGE))
    add(C.GL_SMOOTH_POINT_SIZE_RANGE, "F", lambda c: list(S.POINT_SIZE_RANGE))
    add(C.GL_SMOOTH_POINT_SIZE_GRANULARITY, "F", lambda c: [S.POINT_SIZE_GRANULARITY])
    add(C.GL_ALIASED_LINE_WIDTH_RANGE, "F", lambda c: list(S.ALIASED_LINE_WIDTH_RANGE))
    add(C.GL_SMOOTH_LINE_WIDTH_RANGE, "F", lambda c: list(S.LINE_WIDTH_RANGE))
    add(C.GL_SMOOTH_LINE_WIDTH_GRANULARITY, "F", lambda c: [S.LINE_WIDTH_GRANULARITY])
    add(C.GL_NUM_COMPRESSED_TEXTURE_FORMATS, "I", lambda c: [0])
    add(C.GL_COMPRESSED_TEXTURE_FORMATS, "I", lambda c: [])
    add(C.GL_AUX_BUFFERS, "I", lambda c: [0])
    add(C.GL_RGBA_MODE, "B", lambda c: [True])
    add(C.GL_INDEX_MODE, "B", lambda c: [False])
    add(C.GL_DOUBLEBUFFER, "B", lambda c: [_fb(c).double])
    add(C.GL_STEREO, "B", lambda c: [_fb(c).stereo])
    add(C.GL_RED_BITS, "I", lambda c: [8])
    add(C.GL_GREEN_BITS, "I", lambda c: [8])
    add(C.GL_BLUE_BITS, "I", lambda c: [8])
    add(C.GL_ALPHA_BITS, "I", lambda c: [8 if _fb(c).has_alpha else 0])
    add(C.GL_INDEX_BITS, "I", lambda c: [0])
    add(C.GL_DEPTH_BITS, "I", lambda c: [_fbm.DEPTH_BITS if _fb(c).has_depth else 0])
    add(C.GL_STENCIL_BITS, "I", lambda c: [_fbm.STENCIL_BITS if _fb(c).has_stencil else 0])
    for pname in (C.GL_ACCUM_RED_BITS, C.GL_ACCUM_GREEN_BITS, C.GL_ACCUM_BLUE_BITS,
                  C.GL_ACCUM_ALPHA_BITS):
        add(pname, "I", lambda c: [_fbm.ACCUM_BITS if _fb(c).has_accum else 0])
    # miscellaneous
    add(C.GL_LIST_BASE, "I", st("list_base"))
    add(C.GL_LIST_INDEX, "I", lambda c: [c.list_compiling.name if c.list_compiling else 0])
    add(C.GL_LIST_MODE, "E", lambda c: [(C.GL_COMPILE_AND_EXECUTE if c.list_compiling.execute
                                         else C.GL_COMPILE) if c.list_compiling else 0])
    add(C.GL_ATTRIB_STACK_DEPTH, "I", lambda c: [len(c.attrib_stack)])
    add(C.GL_CLIENT_ATTRIB_STACK_DEPTH, "I", lambda c: [len(c.client_attrib_stack)])
    add(C.GL_NAME_STACK_DEPTH, "I", lambda c: [len(c.name_stack)])
    add(C.GL_RENDER_MODE, "E", st("render_mode"))
    add(C.GL_SELECTION_BUFFER_SIZE, "I", lambda c: [c.select_size])
    add(C.GL_FEEDBACK_BUFFER_SIZE, "I", lambda c: [0 if c.feedback_buffer is None else len(c.feedback_buffer)])
    add(C.GL_FEEDBACK_BUFFER_TYPE, "E", lambda c: [c.feedback_type or C.GL_2D])
    # every capability is also a boolean query
    for cap in S.GLOBAL_CAPS:
        if int(cap) not in t:
            add(cap, "B", _enabled(cap))
    for cap in S.UNIT_CAPS:
        add(cap, "B", (lambda cc: lambda c: [c.state.enabled[(cc, c.state.active_texture)]])(cap))
    return t


GET_TABLE = _build_table()
# extra entries registered by other modules (texturing, lighting, ...): pname -> (kind, getter)
register = GET_TABLE.__setitem__


def _query(pname, op):
    ctx = _cx.get()
    entry = GET_TABLE.get(int(pname))
    if entry is None:
        fail(GL_INVALID_ENUM, op, (pname,))
        return None, None
    kind, getter = entry
    return kind, getter(ctx)


def _shape(arr, kind):
    if kind == "M":
        return arr.reshape(4, 4)
    if arr.size == 1:
        return arr.reshape(())[()]
    return arr


@command(compiled=False)
def glGetBooleanv(pname):
    kind, v = _query(pname, glGetBooleanv)
    if kind is None:
        return None
    if kind == "M":
        v = to_gl(v).reshape(-1)
    return _shape(np.array([1 if x else 0 for x in np.asarray(v).reshape(-1)], np.uint8), kind)


@command(compiled=False)
def glGetIntegerv(pname):
    kind, v = _query(pname, glGetIntegerv)
    if kind is None:
        return None
    if kind == "M":
        v = to_gl(v).reshape(-1)
    flat = np.asarray(v, dtype=np.float64 if kind in "FNM" else np.int64).reshape(-1)
    if kind == "N":
        out = [_float_to_int_normalized(x) for x in flat]
    elif kind in "FM":
        out = [int(np.floor(x + 0.5)) if np.isfinite(x) else 0 for x in flat]
    else:
        out = [int(x) for x in flat]
    return _shape(np.array(out, np.int64).astype(np.int32), kind)


def _get_float(pname, op, dtype):
    kind, v = _query(pname, op)
    if kind is None:
        return None
    if kind == "M":
        return np.asarray(to_gl(v), dtype)
    return _shape(np.asarray(v, dtype=np.float64).reshape(-1).astype(dtype), kind)


@command(compiled=False)
def glGetFloatv(pname):
    return _get_float(pname, glGetFloatv, np.float32)


@command(compiled=False)
def glGetDoublev(pname):
    return _get_float(pname, glGetDoublev, np.float64)


glGetBoolean = glGetBooleanv
glGetInteger = glGetIntegerv
glGetFloat = glGetFloatv
glGetDouble = glGetDoublev


@command(compiled=False)
def glGetString(name):
    name = int(name)
    if name == C.GL_VENDOR:
        return VENDOR
    if name == C.GL_RENDERER:
        return RENDERER
    if name == C.GL_VERSION:
        return VERSION
    if name == C.GL_EXTENSIONS:
        return EXTENSIONS
    if name == C.GL_SHADING_LANGUAGE_VERSION:
        fail(GL_INVALID_ENUM, glGetString, (name,))
        return None
    fail(GL_INVALID_ENUM, glGetString, (name,))
    return None


def glGetError():
    """The first error recorded since the last call, and clear it (§2.5)."""
    ctx = _cx.get()
    from softgl.engine import immediate
    if immediate.in_begin:
        ctx.record_error(GL_INVALID_OPERATION)
        return 0
    return ctx.take_error()


# ---------------------------------------------------------------- attribute stacks
@command()
def glPushAttrib(mask):
    ctx = _cx.get()
    if len(ctx.attrib_stack) >= S.MAX_ATTRIB_STACK_DEPTH:
        fail(GL_STACK_OVERFLOW, glPushAttrib, (mask,))
        return
    ctx.attrib_stack.append((int(mask), ctx.state.snapshot(int(mask))))


@command()
def glPopAttrib():
    ctx = _cx.get()
    if not ctx.attrib_stack:
        fail(GL_STACK_UNDERFLOW, glPopAttrib, ())
        return
    _, snap = ctx.attrib_stack.pop()
    ctx.state.restore(snap)
    touch(ctx)


@command(compiled=False)
def glPushClientAttrib(mask):
    ctx = _cx.get()
    if len(ctx.client_attrib_stack) >= S.MAX_CLIENT_ATTRIB_STACK_DEPTH:
        fail(GL_STACK_OVERFLOW, glPushClientAttrib, (mask,))
        return
    ctx.client_attrib_stack.append(ctx.state.client_snapshot(int(mask)))


@command(compiled=False)
def glPopClientAttrib():
    ctx = _cx.get()
    if not ctx.client_attrib_stack:
        fail(GL_STACK_UNDERFLOW, glPopClientAttrib, ())
        return
    ctx.state.client_restore(ctx.client_attrib_stack.pop())


@command()
def glHint(target, mode):
    ctx = _cx.get()
    target, mode = int(target), int(mode)
    if target not in ctx.state.hints or mode not in (C.GL_FASTEST, C.GL_NICEST, C.GL_DONT_CARE):
        fail(GL_INVALID_ENUM, glHint, (target, mode))
        return
    ctx.state.hints[target] = mode
    touch(ctx)
