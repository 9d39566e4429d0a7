"""Keep large per-frame arrays in the malloc heap (glibc), so that freeing them does not
unmap their pages.

Each draw allocates and frees arrays of many megabytes (per-vertex and per-triangle data,
bins).  By default glibc serves such sizes with mmap and gives them back with munmap, or
trims the heap's top; the next frame then faults every page in again.  In a process with
more than one thread (softgl's parallel kernels) each unmap also costs a TLB shoot-down
on the other cores, and on a virtual machine that made the serial stages of a 2-thread
frame twice as slow as the same stages with one thread (mesh_lit: clipping 10 -> 25 ms,
measured here).  Setting the mmap threshold to glibc's maximum (32 MiB on 64-bit) and the
trim threshold high keeps freed memory for reuse: the process holds on to its peak heap.
`SOFTGL_KEEP_HEAP=0` leaves malloc's defaults alone; elsewhere than glibc this does nothing.
"""
import ctypes
import ctypes.util
import os
import sys

_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD = 32 * 1024 * 1024          # glibc's upper limit (HEAP_MAX_SIZE / 2)
TRIM_THRESHOLD = 1 << 31


def install():
    """Set the thresholds once; True when glibc accepted them."""
    if os.environ.get("SOFTGL_KEEP_HEAP", "1") == "0" or not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):          # not glibc (musl has no mallopt)
        return False
    mallopt.argtypes = (ctypes.c_int, ctypes.c_int)
    mallopt.restype = ctypes.c_int
    ok = mallopt(_M_MMAP_THRESHOLD, MMAP_THRESHOLD) == 1
    return mallopt(_M_TRIM_THRESHOLD, TRIM_THRESHOLD) == 1 and ok
