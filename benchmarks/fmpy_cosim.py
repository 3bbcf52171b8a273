"""Wall time of the paper's 100 s, 1 ms co-simulation of the three FMUs in fmpy,
against the same master driving three NullModel FMUs (which do nothing) with
the same number of values exchanged per step. Prints medians and the ratio.

    python benchmarks/fmpy_cosim.py [--repeat 5] [--t-end 100]
"""

import argparse
import statistics
import time

from tank_impedance_study.master import Fmu, Loop


class NullLoop(Loop):
    """Loop's exact call pattern, on three FMUs that do nothing."""

    def __post_init__(self):
        self.sc = Fmu("NullModel", "null-scenario")
        self.ctrl = Fmu("NullModel", "null-controller")
        self.plant = Fmu("NullModel", "null-plant")
        for f in (self.sc, self.ctrl, self.plant):
            f.initialize()
        u = [self.sc.vr[f"u[{i}]"] for i in range(1, 17)]
        y = [self.sc.vr[f"y[{i}]"] for i in range(1, 17)]
        self.sc_out, self.p_out = y[:7], y[:2]
        self.c_in, self.c_state_in = u[:7], u[7:9]
        self.c_out, self.p_in = y[:7], u[:2]
        self.time = 0.0


def timed(make, t_end):
    loop = make()
    start = time.perf_counter()
    rows = loop.run(t_end)
    elapsed = time.perf_counter() - start
    loop.free()
    return elapsed, len(rows)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--t-end", type=float, default=100.0)
    args = ap.parse_args()
    real, null = [], []
    for _ in range(args.repeat):  # interleaved, so machine noise hits both alike
        real.append(timed(lambda: Loop(controller="exponential", preset="step"), args.t_end))
        null.append(timed(NullLoop, args.t_end))
    steps = real[0][1]
    med_real = statistics.median(t for t, _ in real)
    med_null = statistics.median(t for t, _ in null)
    print(f"steps per run: {steps} (t_end = {args.t_end} s, dt = 1 ms), {args.repeat} runs each, interleaved")
    print(f"three tank-impedance FMUs: median {med_real:.3f} s = {1e6 * med_real / steps:.1f} us/step "
          f"(min {min(t for t, _ in real):.3f}, max {max(t for t, _ in real):.3f})")
    print(f"three NullModel FMUs:      median {med_null:.3f} s = {1e6 * med_null / steps:.1f} us/step "
          f"(min {min(t for t, _ in null):.3f}, max {max(t for t, _ in null):.3f})")
    print(f"ratio (median / median): {med_real / med_null:.3f}")


if __name__ == "__main__":
    main()
