"""Seed 003 control tick cost and detection lead.

1. Median cost of one 1 kHz tick of the slip detector (streaming Haar DWT, force trend,
   rules, fault checks) plus the ANFIS (paper's rules), in microseconds (target <= 20 us).
2. Detection lead over the reproduction trials: (time the object's travel passed 0.5 mm)
   minus (first detection), target: detection first in every trial.

Usage: python benchmarks/slip_detector_anfis.py [--seeds 3] [--ticks 200000] [--tiny]
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from graspkit.control.anfis import seed003_model
from graspkit.experiments.slip_anfis import reproduce
from graspkit.experiments.slip_anfis.pull import pull_block
from graspkit.slip import SlipDetector


def tick_cost_us(ticks: int) -> tuple[float, float]:
    rng = np.random.default_rng(0)
    volts = 2.0 + 0.2 * rng.standard_normal(ticks)
    force = 2.0 + 0.05 * rng.standard_normal(ticks)
    detector, model = SlipDetector(), seed003_model()
    costs = np.empty(ticks)
    clock = time.perf_counter_ns
    for i in range(ticks):
        start = clock()
        d = detector.update(float(volts[i]), float(force[i]))
        model.predict(float(force[i]), abs(d.detail))  # the controller evaluates it on slip
        costs[i] = clock() - start
    return float(np.median(costs)) / 1e3, float(np.percentile(costs, 99)) / 1e3


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--ticks", type=int, default=200_000)
    parser.add_argument("--tiny", action="store_true", help="a few ticks and one pull")
    args = parser.parse_args(argv)
    median, p99 = tick_cost_us(2000 if args.tiny else args.ticks)
    print(
        f"detector + ANFIS per tick: median {median:.1f} us, "
        f"99th percentile {p99:.1f} us (target <= 20 us)"
    )
    if args.tiny:
        pull = pull_block(2.0, 0.015, "wood", seed=0, pull_s=1.0)
        print(f"one pull at 15 mm/s: detection lead {1e3 * pull.lead_s:.0f} ms")
        return
    report = reproduce(args.seeds)
    leads = np.array(report.leads_ms())
    first = int(np.sum(leads > 0))
    print(
        f"detection lead over {leads.size} trials with visible slip: detected first in {first}, "
        f"late or missed in {leads.size - first}"
    )
    print(
        "lead [ms] percentiles 0/10/50/90/100:", np.percentile(leads, [0, 10, 50, 90, 100]).round(0)
    )
    quiet = sum(1 for t in (*report.fruit, *report.cup) if not np.isfinite(t.travel_mark_s))
    print(f"grip trials where the object never moved 0.5 mm (slip caught before visible): {quiet}")


if __name__ == "__main__":
    main()
