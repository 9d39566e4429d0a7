"""When a per-vertex or per-primitive pass runs on all threads.

Entering a Numba parallel region costs 3-16 microseconds here, more than a small draw's
whole pass; so each such pass has a one-thread and a parallel version of the same loop
body, and takes the parallel one from PARALLEL_ITEMS vertices or primitives on.
"""
PARALLEL_ITEMS = 1 << 15
