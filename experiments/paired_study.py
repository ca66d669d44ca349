#!/usr/bin/env python3
"""A small paired study from Python, and its figure (docs/python.md).

The paired study of experiments/paired.ini at fewer trials: the plan's
torques with noise drive the model open loop (direct side), and its angles
with noise go through differentiation and inverse dynamics (inverse side),
at matched relative noise levels. The figure puts the direct side's time to
1 deg of deviation beside the inverse side's torque error, each against the
noise level, with the direct side's numerical floor.

    PYTHONPATH=build/python python3 experiments/paired_study.py \
        [--plan results/first_step] [--trials 50] [--out results/paired_py.png]

Without --plan it solves the default first step (gaitlab.optimize) first.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files, not windows: runs headless
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import gaitlab  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plan", help="a gaitlab optimize directory (default: solve one)")
    parser.add_argument("--trials", type=int, default=50, help="trials per arm and level")
    parser.add_argument("--threads", type=int, default=0, help="0: all cores")
    parser.add_argument("--out", default="results/paired_py.png", help="the figure (PNG)")
    args = parser.parse_args()

    plan = gaitlab.Plan.load(args.plan) if args.plan else gaitlab.optimize(speed=2.3)
    replay = gaitlab.replay(plan)  # the exact-input replay: the integrator's floor
    print(f"plan: tf = {plan.duration:.4f} s; exact-input replay ends "
          f"{replay.final_deviation_deg:.2g} deg off (floor at rtol/100: "
          f"{replay.floor['tight_final_deviation_deg']:.2g} deg)")

    levels = [0.001, 0.01, 0.05]
    config = {
        "study": {"name": "paired_py", "levels": levels, "trials": args.trials, "seed": 1,
                  "fs": 100, "input": "sampled", "interp": "cubic", "stop-on": "fall"},
        "arm.direct_torque_noise": {"side": "direct", "torque-noise": 1},
        "arm.inverse_spline": {"side": "inverse", "differentiate": "spline",
                               "spline-order": "quintic"},
    }
    study = gaitlab.study(config, plan=plan, threads=args.threads)
    print(study)

    s = study.summary

    def rows(arm, metric):
        pick = (s["arm"] == arm) & (s["metric"] == metric)
        return s["level"][pick], s[pick]

    fig, (direct, inverse) = plt.subplots(1, 2, figsize=(10, 4))
    level, r = rows("direct_torque_noise", "exceeds_1deg")
    direct.plot(100 * level, r["median"], "o-", label="median time to 1 deg")
    direct.axhline(plan.duration, color="grey", ls="--", label=f"step, tf = {plan.duration:.3f} s")
    direct.set_xscale("log")
    direct.set_xlabel("torque noise, % of each joint's RMS")
    direct.set_ylabel("s")
    direct.set_title("direct: open-loop replay of noisy torques")
    direct.legend()
    level, r = rows("inverse_spline", "relative_rms_error")
    inverse.plot(100 * level, 100 * r["median"], "o-", label="median")
    inverse.fill_between(100 * level, 100 * r["median"], 100 * r["p95"], alpha=0.3, label="to p95")
    inverse.set_xscale("log")
    inverse.set_yscale("log")
    inverse.set_xlabel("angle noise, % of the angles' RMS")
    inverse.set_ylabel("torque RMS error, % of the plan's peak |T|")
    inverse.set_title("inverse: quintic spline + inverse dynamics")
    inverse.legend()
    fig.tight_layout()
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    _, d = rows("direct_torque_noise", "exceeds_1deg")
    _, i = rows("inverse_spline", "relative_rms_error")
    print("level   direct: rate > 1 deg, median t (s)   inverse: median relative RMS error")
    for lv, dr, ir in zip(levels, d, i):
        print(f"{lv:<7g} {dr['rate']:>10.2f} {dr['median']:>12.3f}            {ir['median']:>10.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
