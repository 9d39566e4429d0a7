"""softgl/_heap.py: the malloc thresholds that keep per-frame arrays in the heap."""
import subprocess
import sys

import pytest


def _install_in_fresh_process(env_value):
    code = "from softgl import _heap; print(_heap.install())"
    env = {"SOFTGL_KEEP_HEAP": env_value, "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env=env, check=True)
    return out.stdout.strip()


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")
def test_glibc_takes_the_thresholds_and_the_switch_turns_it_off():
    assert _install_in_fresh_process("1") == "True"
    assert _install_in_fresh_process("0") == "False"


def test_the_mmap_threshold_is_within_glibcs_limit():
    from softgl import _heap
    # glibc refuses (mallopt returns 0) above HEAP_MAX_SIZE / 2 = 32 MiB on 64-bit
    assert _heap.MMAP_THRESHOLD <= 32 * 1024 * 1024
