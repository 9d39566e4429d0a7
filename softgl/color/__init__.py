"""Colour models, intensity levels and gamma, halftoning, anaglyphs (course §4.1.1, §5.1, §5.2)."""
from .models import (MODELS, convert, luminance, rgb_to_hsv, hsv_to_rgb, rgb_to_hls,
                     hls_to_rgb, rgb_to_cmy, cmy_to_rgb, cmy_to_cmyk, cmyk_to_cmy,
                     YIQ_FROM_RGB, RGB_FROM_YIQ, YUV_FROM_RGB, RGB_FROM_YUV)
from .cie import (ILLUMINANTS, SRGB_PRIMARIES, cmfs, spectral_locus, white_point,
                  rgb_to_xyz_matrix, xyz_to_xyy, xyy_to_xyz, xyz_to_xy, spectrum_to_xyz,
                  dominant_wavelength, complementary_wavelength, excitation_purity)
from .gamma import (intensity_levels, intensity_ratio, dynamic_range, levels_for_ratio,
                    gamma_lut, level_lut, apply_lut, gamma_encode, gamma_decode,
                    srgb_encode, srgb_decode)
from .halftone import (bayer_matrix, clustered_dot_matrix, pattern_cells, halftone_image,
                       ordered_dither, floyd_steinberg)
from .anaglyph import make_anaglyph

__all__ = ["MODELS", "convert", "luminance", "rgb_to_hsv", "hsv_to_rgb", "rgb_to_hls",
           "hls_to_rgb", "rgb_to_cmy", "cmy_to_rgb", "cmy_to_cmyk", "cmyk_to_cmy",
           "YIQ_FROM_RGB", "RGB_FROM_YIQ", "YUV_FROM_RGB", "RGB_FROM_YUV", "ILLUMINANTS",
           "SRGB_PRIMARIES", "cmfs", "spectral_locus", "white_point", "rgb_to_xyz_matrix",
           "xyz_to_xyy", "xyy_to_xyz", "xyz_to_xy", "spectrum_to_xyz", "dominant_wavelength",
           "complementary_wavelength", "excitation_purity", "intensity_levels",
           "intensity_ratio", "dynamic_range", "levels_for_ratio", "gamma_lut", "level_lut",
           "apply_lut", "gamma_encode", "gamma_decode", "srgb_encode", "srgb_decode",
           "bayer_matrix", "clustered_dot_matrix", "pattern_cells", "halftone_image",
           "ordered_dither", "floyd_steinberg", "make_anaglyph"]
