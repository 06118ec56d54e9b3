"""Peak memory of a long task: the whole trajectory at once vs chunk by chunk (simulate_stream).

Each measurement runs in a fresh process and reports its peak resident set (ru_maxrss), so the
numbers are side by side on the same machine. Usage: python benchmarks/bench_stream_memory.py [moves...]
"""

import subprocess
import sys

CHILD = """
import resource, sys, time
from rr4rr_pin import LinearSpring, Robot
from rr4rr_pin.tasks.simulate import simulate
from rr4rr_pin.tasks.stream import simulate_stream
from rr4rr_pin.tasks.trajectories import radial_task, sample
moves, mode = int(sys.argv[1]), sys.argv[2]
robot = Robot()
spring = LinearSpring.tuned(robot.params, 1.0)
task = radial_task(1.0, 0.0, directions=moves // 2)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
t0 = time.perf_counter()
if mode == "whole":
    ice = simulate(robot, sample(robot.params, task, 1e-3, max_samples=10**9), spring).ice
else:
    ice = simulate_stream(robot, task, spring, 1e-3, max_samples=10**9).ice
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
print(f"{peak / 1024:.0f} {base / 1024:.0f} {time.perf_counter() - t0:.1f} {ice:.12g}")
"""


def measure(moves: int, mode: str) -> tuple[float, float, float, str]:
    out = subprocess.run(
        [sys.executable, "-c", CHILD, str(moves), mode], capture_output=True, text=True, check=True
    )
    peak, base, seconds, ice = out.stdout.split()
    return float(peak), float(base), float(seconds), ice


def main() -> None:
    counts = [int(a) for a in sys.argv[1:]] or [100, 1000, 10000]
    print(f"{'moves':>6} {'mode':>7} {'peak RSS MB':>12} {'after import MB':>16} {'seconds':>8}  ICE")
    for moves in counts:
        for mode in ("whole", "stream") if moves <= 1000 else ("stream",):
            peak, base, seconds, ice = measure(moves, mode)
            print(f"{moves:>6} {mode:>7} {peak:>12.0f} {base:>16.0f} {seconds:>8.1f}  {ice}", flush=True)


if __name__ == "__main__":
    main()
