"""The complete GL 1.5 state with the defaults of the specification's state tables (§6.2).

State lives in plain Python objects so that the facades can read and write it cheaply.
`State` groups its fields by the attribute groups of glPushAttrib (ATTRIB_GROUPS), so that
push/pop is a generic snapshot of the named fields.  Capabilities (glEnable) are one dict
`enabled` keyed by the GL token, or by (token, texture unit) for the per-unit ones.
"""
import copy

import numpy as np

from softgl.GL import constants as C

MAX_LIGHTS = 8

# softgl's own capability (an enum value no Khronos header uses): per-fragment Phong
# shading, engine/phong.py
SOFTGL_PHONG_SHADING = 0x1F5A0
# Implementation limits: llvmpipe's values where GL leaves them open (queried on Mesa)
MAX_CLIP_PLANES = 8
MAX_TEXTURE_UNITS = 8
MAX_MODELVIEW_STACK_DEPTH = 32
MAX_PROJECTION_STACK_DEPTH = 4          # spec minimum 2; Mesa has 32, GLU needs few
MAX_TEXTURE_STACK_DEPTH = 10
MAX_ATTRIB_STACK_DEPTH = 16
MAX_CLIENT_ATTRIB_STACK_DEPTH = 16
MAX_NAME_STACK_DEPTH = 64
MAX_LIST_NESTING = 64
MAX_EVAL_ORDER = 30
MAX_VIEWPORT_DIMS = (16384, 16384)
MAX_TEXTURE_SIZE = 8192
MAX_3D_TEXTURE_SIZE = 2048
MAX_CUBE_MAP_TEXTURE_SIZE = 8192
MAX_PIXEL_MAP_TABLE = 256
MAX_TEXTURE_LOD_BIAS = 16.0
MAX_ELEMENTS = 3000                     # the glDrawRangeElements hints
MAX_TEXTURE_MAX_ANISOTROPY = 16.0
SUBPIXEL_BITS = 8
POINT_SIZE_RANGE = (1.0, 255.0)
POINT_SIZE_GRANULARITY = 0.125
LINE_WIDTH_RANGE = (1.0, 255.0)
LINE_WIDTH_GRANULARITY = 0.125
ALIASED_POINT_SIZE_RANGE = (1.0, 255.0)
ALIASED_LINE_WIDTH_RANGE = (1.0, 255.0)


def identity():
    return np.identity(4)


class Light:
    """One light source (Table 6.11); position and direction are stored in eye coordinates."""

    def __init__(self, index):
        one = 1.0 if index == 0 else 0.0
        self.ambient = [0.0, 0.0, 0.0, 1.0]
        self.diffuse = [one, one, one, 1.0]
        self.specular = [one, one, one, 1.0]
        self.position = [0.0, 0.0, 1.0, 0.0]
        self.spot_direction = [0.0, 0.0, -1.0]
        self.spot_exponent = 0.0
        self.spot_cutoff = 180.0
        self.constant_attenuation = 1.0
        self.linear_attenuation = 0.0
        self.quadratic_attenuation = 0.0


class Material:
    """Material parameters of one face (Table 6.10)."""

    def __init__(self):
        self.ambient = [0.2, 0.2, 0.2, 1.0]
        self.diffuse = [0.8, 0.8, 0.8, 1.0]
        self.specular = [0.0, 0.0, 0.0, 1.0]
        self.emission = [0.0, 0.0, 0.0, 1.0]
        self.shininess = 0.0
        self.color_indexes = [0.0, 1.0, 1.0]


class TexGen:
    """Texture coordinate generation of one coordinate (s, t, r or q) of one unit."""

    def __init__(self, coord):
        self.mode = C.GL_EYE_LINEAR
        plane = [0.0, 0.0, 0.0, 0.0]
        if coord < 2:
            plane[coord] = 1.0
        self.object_plane = list(plane)
        self.eye_plane = list(plane)


class TextureUnit:
    """Per-unit texture state that glActiveTexture selects (Tables 6.17-6.20)."""

    def __init__(self):
        # bound texture object names per target; 0 is the default object of the target
        self.binding = {C.GL_TEXTURE_1D: 0, C.GL_TEXTURE_2D: 0, C.GL_TEXTURE_3D: 0,
                        C.GL_TEXTURE_CUBE_MAP: 0}
        self.env_mode = C.GL_MODULATE
        self.env_color = [0.0, 0.0, 0.0, 0.0]
        self.lod_bias = 0.0
        self.combine_rgb = C.GL_MODULATE
        self.combine_alpha = C.GL_MODULATE
        self.source_rgb = [C.GL_TEXTURE, C.GL_PREVIOUS, C.GL_CONSTANT]
        self.source_alpha = [C.GL_TEXTURE, C.GL_PREVIOUS, C.GL_CONSTANT]
        self.operand_rgb = [C.GL_SRC_COLOR, C.GL_SRC_COLOR, C.GL_SRC_ALPHA]
        self.operand_alpha = [C.GL_SRC_ALPHA, C.GL_SRC_ALPHA, C.GL_SRC_ALPHA]
        self.rgb_scale = 1.0
        self.alpha_scale = 1.0
        self.gen = [TexGen(i) for i in range(4)]
        self.coord_replace = False


class TextureObject:
    """A texture object: its parameters (Table 6.18) and its images per level and face."""

    def __init__(self, name, target):
        self.name = name
        self.target = target
        self.min_filter = C.GL_NEAREST_MIPMAP_LINEAR
        self.mag_filter = C.GL_LINEAR
        self.wrap_s = C.GL_REPEAT
        self.wrap_t = C.GL_REPEAT
        self.wrap_r = C.GL_REPEAT
        self.border_color = [0.0, 0.0, 0.0, 0.0]
        self.priority = 1.0
        self.min_lod = -1000.0
        self.max_lod = 1000.0
        self.base_level = 0
        self.max_level = 1000
        self.lod_bias = 0.0
        self.depth_mode = C.GL_LUMINANCE
        self.compare_mode = C.GL_NONE
        self.compare_func = C.GL_LEQUAL
        self.generate_mipmap = False
        self.max_anisotropy = 1.0
        # images[face][level] -> TextureImage or None; face 0 for non-cube targets
        self.images = [dict() for _ in range(6 if target == C.GL_TEXTURE_CUBE_MAP else 1)]
        self.version = 0        # bumped on every change, for the texture stage's caches
        self.image_version = 0  # bumped when texel data change (packed copies are rebuilt)


class BufferObject:
    """A GL 1.5 buffer object (Table 6.9)."""

    def __init__(self, name):
        self.name = name
        self.data = np.zeros(0, np.uint8)
        self.usage = C.GL_STATIC_DRAW
        self.access = C.GL_READ_WRITE
        self.mapped = False
        self.map_pointer = None


class ArrayPointer:
    """One client vertex array (Table 6.6-6.8): the gl*Pointer arguments and enable."""

    def __init__(self, size=4, type_=C.GL_FLOAT):
        self.enabled = False
        self.size = size
        self.type = type_
        self.stride = 0
        self.pointer = None          # a NumPy array (client memory) or an int offset into buffer
        self.buffer = 0              # buffer object bound to GL_ARRAY_BUFFER at gl*Pointer time
        self.normalized = False


class PixelStore:
    """Pixel storage modes for pack or unpack (Table 6.21)."""

    def __init__(self):
        self.swap_bytes = False
        self.lsb_first = False
        self.row_length = 0
        self.skip_rows = 0
        self.skip_pixels = 0
        self.alignment = 4
        self.image_height = 0
        self.skip_images = 0


class Map1:
    """A one-dimensional evaluator map (Table 6.27)."""

    def __init__(self, ncomp, default):
        self.ncomp = ncomp
        self.u1, self.u2 = 0.0, 1.0
        self.order = 1
        self.points = np.array([default], dtype=np.float64)


class Map2:
    """A two-dimensional evaluator map."""

    def __init__(self, ncomp, default):
        self.ncomp = ncomp
        self.u1, self.u2, self.v1, self.v2 = 0.0, 1.0, 0.0, 1.0
        self.uorder = self.vorder = 1
        self.points = np.array([[default]], dtype=np.float64)


# Components and default control point of each evaluator target.
MAP_TARGETS = {
    C.GL_MAP1_VERTEX_3: (3, [0.0, 0.0, 0.0]), C.GL_MAP1_VERTEX_4: (4, [0.0, 0.0, 0.0, 1.0]),
    C.GL_MAP1_INDEX: (1, [1.0]), C.GL_MAP1_COLOR_4: (4, [1.0, 1.0, 1.0, 1.0]),
    C.GL_MAP1_NORMAL: (3, [0.0, 0.0, 1.0]), C.GL_MAP1_TEXTURE_COORD_1: (1, [0.0]),
    C.GL_MAP1_TEXTURE_COORD_2: (2, [0.0, 0.0]), C.GL_MAP1_TEXTURE_COORD_3: (3, [0.0, 0.0, 0.0]),
    C.GL_MAP1_TEXTURE_COORD_4: (4, [0.0, 0.0, 0.0, 1.0]),
}
MAP2_TARGETS = {t + (C.GL_MAP2_COLOR_4 - C.GL_MAP1_COLOR_4): v for t, v in MAP_TARGETS.items()}

# Capabilities of glEnable that are global (not per texture unit), with their defaults.
GLOBAL_CAPS = {
    C.GL_ALPHA_TEST: False, C.GL_AUTO_NORMAL: False, C.GL_BLEND: False,
    C.GL_COLOR_LOGIC_OP: False, C.GL_INDEX_LOGIC_OP: False, C.GL_COLOR_MATERIAL: False,
    C.GL_COLOR_SUM: False, C.GL_CULL_FACE: False, C.GL_DEPTH_TEST: False, C.GL_DITHER: True,
    C.GL_FOG: False, C.GL_LIGHTING: False, C.GL_LINE_SMOOTH: False, C.GL_LINE_STIPPLE: False,
    C.GL_MULTISAMPLE: True, C.GL_NORMALIZE: False, C.GL_POINT_SMOOTH: False,
    C.GL_POINT_SPRITE: False, C.GL_POLYGON_OFFSET_FILL: False,
    C.GL_POLYGON_OFFSET_LINE: False, C.GL_POLYGON_OFFSET_POINT: False,
    C.GL_POLYGON_SMOOTH: False, C.GL_POLYGON_STIPPLE: False, C.GL_RESCALE_NORMAL: False,
    C.GL_SAMPLE_ALPHA_TO_COVERAGE: False, C.GL_SAMPLE_ALPHA_TO_ONE: False,
    C.GL_SAMPLE_COVERAGE: False, C.GL_SCISSOR_TEST: False, C.GL_STENCIL_TEST: False,
    C.GL_VERTEX_PROGRAM_POINT_SIZE: False, C.GL_VERTEX_PROGRAM_TWO_SIDE: False,
    C.GL_COLOR_TABLE: False, C.GL_CONVOLUTION_1D: False, C.GL_CONVOLUTION_2D: False,
    C.GL_SEPARABLE_2D: False, C.GL_HISTOGRAM: False, C.GL_MINMAX: False,
    C.GL_POST_CONVOLUTION_COLOR_TABLE: False, C.GL_POST_COLOR_MATRIX_COLOR_TABLE: False,
    SOFTGL_PHONG_SHADING: False,
}
for _i in range(MAX_LIGHTS):
    GLOBAL_CAPS[C.GL_LIGHT0 + _i] = False
for _i in range(MAX_CLIP_PLANES):
    GLOBAL_CAPS[C.GL_CLIP_PLANE0 + _i] = False
for _t in list(MAP_TARGETS) + list(MAP2_TARGETS):
    GLOBAL_CAPS[_t] = False

# Capabilities that exist once per texture unit: keyed (cap, unit) in State.enabled.
UNIT_CAPS = (C.GL_TEXTURE_1D, C.GL_TEXTURE_2D, C.GL_TEXTURE_3D, C.GL_TEXTURE_CUBE_MAP,
             C.GL_TEXTURE_GEN_S, C.GL_TEXTURE_GEN_T, C.GL_TEXTURE_GEN_R, C.GL_TEXTURE_GEN_Q)

# Which glPushAttrib group saves which capabilities (besides GL_ENABLE_BIT, which saves all).
CAPS_OF_GROUP = {
    C.GL_COLOR_BUFFER_BIT: (C.GL_ALPHA_TEST, C.GL_BLEND, C.GL_DITHER, C.GL_COLOR_LOGIC_OP,
                            C.GL_INDEX_LOGIC_OP),
    C.GL_DEPTH_BUFFER_BIT: (C.GL_DEPTH_TEST,),
    C.GL_FOG_BIT: (C.GL_FOG,),
    C.GL_LIGHTING_BIT: (C.GL_LIGHTING, C.GL_COLOR_MATERIAL, SOFTGL_PHONG_SHADING) + tuple(
        C.GL_LIGHT0 + i for i in range(MAX_LIGHTS)),
    C.GL_LINE_BIT: (C.GL_LINE_SMOOTH, C.GL_LINE_STIPPLE),
    C.GL_POINT_BIT: (C.GL_POINT_SMOOTH, C.GL_POINT_SPRITE),
    C.GL_POLYGON_BIT: (C.GL_CULL_FACE, C.GL_POLYGON_SMOOTH, C.GL_POLYGON_STIPPLE,
                       C.GL_POLYGON_OFFSET_FILL, C.GL_POLYGON_OFFSET_LINE,
                       C.GL_POLYGON_OFFSET_POINT),
    C.GL_SCISSOR_BIT: (C.GL_SCISSOR_TEST,),
    C.GL_STENCIL_BUFFER_BIT: (C.GL_STENCIL_TEST,),
    C.GL_TRANSFORM_BIT: (C.GL_NORMALIZE, C.GL_RESCALE_NORMAL) + tuple(
        C.GL_CLIP_PLANE0 + i for i in range(MAX_CLIP_PLANES)),
    C.GL_EVAL_BIT: (C.GL_AUTO_NORMAL,) + tuple(MAP_TARGETS) + tuple(MAP2_TARGETS),
    C.GL_MULTISAMPLE_BIT: (C.GL_MULTISAMPLE, C.GL_SAMPLE_ALPHA_TO_COVERAGE,
                           C.GL_SAMPLE_ALPHA_TO_ONE, C.GL_SAMPLE_COVERAGE),
}

# Fields of State saved by each glPushAttrib group.
ATTRIB_GROUPS = {
    C.GL_CURRENT_BIT: ("current_color", "current_secondary_color", "current_index",
                       "current_normal", "current_texcoord", "current_fog_coord",
                       "current_edge_flag", "raster_pos", "raster_distance", "raster_color",
                       "raster_secondary_color", "raster_index", "raster_texcoord",
                       "raster_valid"),
    C.GL_POINT_BIT: ("point_size", "point_size_min", "point_size_max",
                     "point_fade_threshold", "point_distance_attenuation",
                     "point_sprite_origin"),
    C.GL_LINE_BIT: ("line_width", "line_stipple_pattern", "line_stipple_repeat"),
    C.GL_POLYGON_BIT: ("cull_face_mode", "front_face", "polygon_mode",
                       "polygon_offset_factor", "polygon_offset_units"),
    C.GL_POLYGON_STIPPLE_BIT: ("polygon_stipple",),
    C.GL_PIXEL_MODE_BIT: ("read_buffer", "pixel_transfer", "pixel_zoom", "pixel_maps"),
    C.GL_LIGHTING_BIT: ("shade_model", "color_material_face", "color_material_parameter",
                        "lights", "materials", "light_model_ambient",
                        "light_model_local_viewer", "light_model_two_side",
                        "light_model_color_control", "phong_reflection"),
    C.GL_FOG_BIT: ("fog_color", "fog_index", "fog_density", "fog_start", "fog_end",
                   "fog_mode", "fog_coord_src"),
    C.GL_DEPTH_BUFFER_BIT: ("depth_func", "depth_clear_value", "depth_writemask"),
    C.GL_ACCUM_BUFFER_BIT: ("accum_clear_value",),
    C.GL_STENCIL_BUFFER_BIT: ("stencil_func", "stencil_value_mask", "stencil_ref",
                              "stencil_fail", "stencil_pass_depth_fail",
                              "stencil_pass_depth_pass", "stencil_clear_value",
                              "stencil_writemask"),
    C.GL_VIEWPORT_BIT: ("viewport", "depth_range"),
    C.GL_TRANSFORM_BIT: ("matrix_mode", "clip_planes"),
    C.GL_COLOR_BUFFER_BIT: ("alpha_func", "alpha_ref", "blend_src_rgb", "blend_dst_rgb",
                            "blend_src_alpha", "blend_dst_alpha", "blend_equation_rgb",
                            "blend_equation_alpha", "blend_color", "logic_op_mode",
                            "draw_buffer", "index_writemask", "color_writemask",
                            "color_clear_value", "index_clear_value"),
    C.GL_HINT_BIT: ("hints",),
    C.GL_EVAL_BIT: ("maps1", "maps2", "map1_grid", "map2_grid"),
    C.GL_LIST_BIT: ("list_base",),
    C.GL_TEXTURE_BIT: ("active_texture", "texture_units"),
    C.GL_SCISSOR_BIT: ("scissor_box",),
    C.GL_MULTISAMPLE_BIT: ("sample_coverage_value", "sample_coverage_invert"),
}

CLIENT_ATTRIB_GROUPS = {
    C.GL_CLIENT_PIXEL_STORE_BIT: ("pack", "unpack"),
    C.GL_CLIENT_VERTEX_ARRAY_BIT: ("arrays", "client_active_texture", "array_buffer_binding",
                                   "element_array_buffer_binding"),
}

HINT_TARGETS = (C.GL_PERSPECTIVE_CORRECTION_HINT, C.GL_POINT_SMOOTH_HINT,
                C.GL_LINE_SMOOTH_HINT, C.GL_POLYGON_SMOOTH_HINT, C.GL_FOG_HINT,
                C.GL_GENERATE_MIPMAP_HINT, C.GL_TEXTURE_COMPRESSION_HINT)

PIXEL_MAPS = (C.GL_PIXEL_MAP_I_TO_I, C.GL_PIXEL_MAP_S_TO_S, C.GL_PIXEL_MAP_I_TO_R,
              C.GL_PIXEL_MAP_I_TO_G, C.GL_PIXEL_MAP_I_TO_B, C.GL_PIXEL_MAP_I_TO_A,
              C.GL_PIXEL_MAP_R_TO_R, C.GL_PIXEL_MAP_G_TO_G, C.GL_PIXEL_MAP_B_TO_B,
              C.GL_PIXEL_MAP_A_TO_A)


class State:
    """All server and client state of one GL context, with the spec's initial values."""

    def __init__(self, double_buffered=True, stereo=False):
        back = C.GL_BACK if double_buffered else C.GL_FRONT
        # -- current values (Table 6.5)
        self.current_color = [1.0, 1.0, 1.0, 1.0]
        self.current_secondary_color = [0.0, 0.0, 0.0, 1.0]
        self.current_index = 1.0
        self.current_normal = [0.0, 0.0, 1.0]
        self.current_texcoord = [[0.0, 0.0, 0.0, 1.0] for _ in range(MAX_TEXTURE_UNITS)]
        self.current_fog_coord = 0.0
        self.current_edge_flag = True
        self.raster_pos = [0.0, 0.0, 0.0, 1.0]
        self.raster_distance = 0.0
        self.raster_color = [1.0, 1.0, 1.0, 1.0]
        self.raster_secondary_color = [0.0, 0.0, 0.0, 1.0]
        self.raster_index = 1.0
        self.raster_texcoord = [[0.0, 0.0, 0.0, 1.0] for _ in range(MAX_TEXTURE_UNITS)]
        self.raster_valid = True
        # -- capabilities
        self.enabled = dict(GLOBAL_CAPS)
        for u in range(MAX_TEXTURE_UNITS):
            for cap in UNIT_CAPS:
                self.enabled[(cap, u)] = False
        # -- vertex arrays (Tables 6.6-6.9), client state
        self.arrays = {
            "vertex": ArrayPointer(4), "normal": ArrayPointer(3), "color": ArrayPointer(4),
            "secondary_color": ArrayPointer(3), "index": ArrayPointer(1, C.GL_FLOAT),
            "fog_coord": ArrayPointer(1), "edge_flag": ArrayPointer(1, C.GL_UNSIGNED_BYTE),
        }
        for u in range(MAX_TEXTURE_UNITS):
            self.arrays["texcoord%d" % u] = ArrayPointer(4)
        self.client_active_texture = 0
        self.array_buffer_binding = 0
        self.element_array_buffer_binding = 0
        # -- transformation (Table 6.10)
        self.matrix_mode = C.GL_MODELVIEW
        self.viewport = [0, 0, 0, 0]
        self.depth_range = [0.0, 1.0]
        self.clip_planes = [[0.0, 0.0, 0.0, 0.0] for _ in range(MAX_CLIP_PLANES)]
        # -- colouring and lighting (Tables 6.11-6.13)
        self.shade_model = C.GL_SMOOTH
        self.color_material_face = C.GL_FRONT_AND_BACK
        self.color_material_parameter = C.GL_AMBIENT_AND_DIFFUSE
        self.lights = [Light(i) for i in range(MAX_LIGHTS)]
        self.materials = [Material(), Material()]          # front, back
        self.light_model_ambient = [0.2, 0.2, 0.2, 1.0]
        self.light_model_local_viewer = False
        self.light_model_two_side = False
        self.light_model_color_control = C.GL_SINGLE_COLOR
        self.phong_reflection = 0          # softgl Phong shading: 0 Blinn (n.h), 1 Phong (R.V)
        # -- rasterization (Table 6.14)
        self.point_size = 1.0
        self.point_size_min = 0.0
        self.point_size_max = POINT_SIZE_RANGE[1]
        self.point_fade_threshold = 1.0
        self.point_distance_attenuation = [1.0, 0.0, 0.0]
        self.point_sprite_origin = C.GL_UPPER_LEFT
        self.line_width = 1.0
        self.line_stipple_pattern = 0xFFFF
        self.line_stipple_repeat = 1
        self.cull_face_mode = C.GL_BACK
        self.front_face = C.GL_CCW
        self.polygon_mode = [C.GL_FILL, C.GL_FILL]          # front, back
        self.polygon_offset_factor = 0.0
        self.polygon_offset_units = 0.0
        self.polygon_stipple = bytes([0xFF] * 128)
        # -- multisample (Table 6.15)
        self.sample_coverage_value = 1.0
        self.sample_coverage_invert = False
        # -- texturing (Tables 6.16-6.20)
        self.active_texture = 0
        self.texture_units = [TextureUnit() for _ in range(MAX_TEXTURE_UNITS)]
        # -- pixel operations (Table 6.21)
        self.scissor_box = [0, 0, 0, 0]
        self.alpha_func = C.GL_ALWAYS
        self.alpha_ref = 0.0
        self.stencil_func = C.GL_ALWAYS
        self.stencil_value_mask = 0xFFFFFFFF
        self.stencil_ref = 0
        self.stencil_fail = C.GL_KEEP
        self.stencil_pass_depth_fail = C.GL_KEEP
        self.stencil_pass_depth_pass = C.GL_KEEP
        self.depth_func = C.GL_LESS
        self.blend_src_rgb = C.GL_ONE
        self.blend_dst_rgb = C.GL_ZERO
        self.blend_src_alpha = C.GL_ONE
        self.blend_dst_alpha = C.GL_ZERO
        self.blend_equation_rgb = C.GL_FUNC_ADD
        self.blend_equation_alpha = C.GL_FUNC_ADD
        self.blend_color = [0.0, 0.0, 0.0, 0.0]
        self.logic_op_mode = C.GL_COPY
        # -- framebuffer control (Table 6.22)
        self.draw_buffer = back
        self.index_writemask = 0xFFFFFFFF
        self.color_writemask = [True, True, True, True]
        self.depth_writemask = True
        self.stencil_writemask = 0xFFFFFFFF
        self.color_clear_value = [0.0, 0.0, 0.0, 0.0]
        self.index_clear_value = 0.0
        self.depth_clear_value = 1.0
        self.stencil_clear_value = 0
        self.accum_clear_value = [0.0, 0.0, 0.0, 0.0]
        # -- pixels (Tables 6.23-6.26)
        self.unpack = PixelStore()
        self.pack = PixelStore()
        self.pixel_transfer = {
            C.GL_MAP_COLOR: False, C.GL_MAP_STENCIL: False, C.GL_INDEX_SHIFT: 0,
            C.GL_INDEX_OFFSET: 0, C.GL_RED_SCALE: 1.0, C.GL_GREEN_SCALE: 1.0,
            C.GL_BLUE_SCALE: 1.0, C.GL_ALPHA_SCALE: 1.0, C.GL_DEPTH_SCALE: 1.0,
            C.GL_RED_BIAS: 0.0, C.GL_GREEN_BIAS: 0.0, C.GL_BLUE_BIAS: 0.0,
            C.GL_ALPHA_BIAS: 0.0, C.GL_DEPTH_BIAS: 0.0,
        }
        self.pixel_zoom = [1.0, 1.0]
        self.pixel_maps = {m: np.zeros(1, np.float64) for m in PIXEL_MAPS}
        self.read_buffer = back
        # -- evaluators (Table 6.27)
        self.maps1 = {t: Map1(*v) for t, v in MAP_TARGETS.items()}
        self.maps2 = {t: Map2(*v) for t, v in MAP2_TARGETS.items()}
        self.map1_grid = [1, 0.0, 1.0]                 # n, u1, u2
        self.map2_grid = [1, 0.0, 1.0, 1, 0.0, 1.0]    # nu, u1, u2, nv, v1, v2
        # -- hints (Table 6.28)
        self.hints = {t: C.GL_DONT_CARE for t in HINT_TARGETS}
        # -- fog (Table 6.12)
        self.fog_color = [0.0, 0.0, 0.0, 0.0]
        self.fog_index = 0.0
        self.fog_density = 1.0
        self.fog_start = 0.0
        self.fog_end = 1.0
        self.fog_mode = C.GL_EXP
        self.fog_coord_src = C.GL_FRAGMENT_DEPTH
        # -- miscellaneous (Table 6.33)
        self.list_base = 0
        self.render_mode = C.GL_RENDER

    # ------------------------------------------------------------ attribute stacks
    def snapshot(self, mask):
        """Copy of the state of the glPushAttrib groups in mask (a dict field -> value)."""
        saved = {}
        all_bits = mask == C.GL_ALL_ATTRIB_BITS or mask & 0xFFFFFFFF == 0xFFFFFFFF
        for bit, fields in ATTRIB_GROUPS.items():
            if all_bits or mask & bit:
                for f in fields:
                    saved[f] = copy.deepcopy(getattr(self, f))
        caps = {}
        if all_bits or mask & C.GL_ENABLE_BIT:
            caps = dict(self.enabled)
        else:
            for bit, group_caps in CAPS_OF_GROUP.items():
                if mask & bit:
                    for cap in group_caps:
                        caps[cap] = self.enabled[cap]
            if mask & C.GL_TEXTURE_BIT:
                for u in range(MAX_TEXTURE_UNITS):
                    for cap in UNIT_CAPS:
                        caps[(cap, u)] = self.enabled[(cap, u)]
        return saved, caps

    def restore(self, snap):
        saved, caps = snap
        for f, v in saved.items():
            setattr(self, f, v)
        self.enabled.update(caps)

    def client_snapshot(self, mask):
        saved = {}
        for bit, fields in CLIENT_ATTRIB_GROUPS.items():
            if mask & bit:
                for f in fields:
                    saved[f] = copy.deepcopy(getattr(self, f))
        return saved

    def client_restore(self, saved):
        for f, v in saved.items():
            setattr(self, f, v)
