#!/usr/bin/env python3
"""CPU shares of a running program and of its balance-loop thread, for scripts/bench-walk.

Usage: bench-walk-cpu.py NAME PID. Reads /proc/PID/task/*/stat every 0.2 s until the process
ends; the last readings are its totals (so at most 0.2 s of CPU time is missed at the end).
Prints one line: wall time watched, the whole process's and the loop thread's share of one core.
"""
import os
import sys
import time

name, pid = sys.argv[1], int(sys.argv[2])
ticks = os.sysconf("SC_CLK_TCK")


def cpu_by_thread():
    result = {}
    base = f"/proc/{pid}/task"
    for tid in os.listdir(base):
        try:
            with open(f"{base}/{tid}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        comm = stat[stat.index("(") + 1 : stat.rindex(")")]
        fields = stat[stat.rindex(")") + 2 :].split()
        result[tid] = (comm, (int(fields[11]) + int(fields[12])) / ticks)  # utime + stime
    return result


start = time.monotonic()
seen = {}
while True:
    try:
        seen.update(cpu_by_thread())
    except (FileNotFoundError, ProcessLookupError):
        break
    try:
        with open(f"/proc/{pid}/stat") as f:
            if f.read().split(")")[1].split()[0] == "Z":
                break
    except OSError:
        break
    time.sleep(0.2)
wall = time.monotonic() - start
total = sum(cpu for _, cpu in seen.values())
loop = sum(cpu for comm, cpu in seen.values() if comm == "balance-loop")
print(
    f"{name}: {wall:.1f} s watched, {total:.2f} s CPU in all ({100 * total / wall:.1f} % of one "
    f"core), balance-loop thread {loop:.2f} s ({100 * loop / wall:.1f} % of one core)"
)
