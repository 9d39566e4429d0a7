"""How busy the machine is, from /proc/stat (Linux): the benchmarks share their cores with
other people's compilers and tests, so every measurement carries the CPU share that other
processes took while it ran.

    busy = BusyClock()            # machine-wide busy CPU seconds since boot
    ... run something ...
    foreign_share(busy_before, busy_after, own_cpu_seconds, wall_seconds)
"""
import os
import time

CPU_COUNT = os.cpu_count() or 1
_TICKS_PER_SECOND = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def busy_seconds():
    """CPU seconds all cores together spent not idle since boot (None without /proc/stat).

    The first line of /proc/stat holds user nice system idle iowait irq softirq steal ...
    in clock ticks; idle + iowait is idle time, the rest up to steal is busy."""
    try:
        with open("/proc/stat") as f:
            fields = f.readline().split()
    except OSError:
        return None
    ticks = [int(v) for v in fields[1:9]]
    idle = ticks[3] + ticks[4]
    return (sum(ticks) - idle) / _TICKS_PER_SECOND


def foreign_share(busy_before, busy_after, own_cpu_seconds, wall_seconds):
    """Fraction of all cores (0..1) used by other processes over an interval in which this
    process (or its children) used own_cpu_seconds.  None when unknown."""
    if busy_before is None or busy_after is None or wall_seconds <= 0:
        return None
    foreign = busy_after - busy_before - own_cpu_seconds
    return min(1.0, max(0.0, foreign / (wall_seconds * CPU_COUNT)))


def sample_share(seconds=0.5):
    """Share of all cores that is busy over the next `seconds` (the caller stays idle)."""
    before = busy_seconds()
    time.sleep(seconds)
    return foreign_share(before, busy_seconds(), 0.0, seconds)


def wait_until_quiet(threshold, max_wait, window=0.5, report=None):
    """Sleep until less than `threshold` of the cores is busy over `window` seconds, at
    most `max_wait` seconds.  Returns (seconds waited, last sampled share)."""
    start = time.monotonic()
    share = sample_share(window)
    told = False
    while share is not None and share > threshold and time.monotonic() - start < max_wait:
        if report and not told:
            report(f"  machine busy: {100 * share:.0f}% of {CPU_COUNT} cores used by other "
                   f"processes; waiting up to {max_wait:.0f} s for a quiet moment")
            told = True
        share = sample_share(window)
    return time.monotonic() - start, share


def load_average():
    try:
        return os.getloadavg()
    except OSError:
        return None
