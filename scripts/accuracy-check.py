#!/usr/bin/env python3
"""Checks the accuracy rule with the ladder: for each model, the element length h and time step
dt that `discretization.accuracy` chooses, then `catenary-cli converge` on the three levels
(2h, 2dt), (h, dt), (h/2, dt/2) and the estimated error of the rule's level against the
tolerance.

Usage:
  scripts/accuracy-check.py --cli build/test/app/catenary-cli --accuracy 0.02 --out DIR MODEL...
Writes DIR/accuracy-check.md; the runs stay in DIR/<model>/.
"""
import argparse
import json
import os
import subprocess
import sys


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode not in (0, 5):
        sys.exit(f"{' '.join(cmd)} failed: {done.stderr.strip().splitlines()[-1:]}")
    return done


def check(cli, model, accuracy, out):
    name = os.path.splitext(os.path.basename(model))[0]
    folder = os.path.join(out, name)
    # A run with the rule's discretization, for its h and dt (and its own wall time).
    run([cli, "run", model, "--accuracy", str(accuracy), "--quiet", "--out", os.path.join(folder, "rule")])
    with open(os.path.join(folder, "rule", "summary.json")) as f:
        summary = json.load(f)
    disc = summary["run"]["discretization"]
    h, dt = disc["element_m"], disc["time_step_s"]
    run([cli, "converge", model, "--levels", "3", "--tolerance", str(accuracy), "--finest-element-m", str(h / 2),
         "--finest-step-s", str(dt / 2), "--quiet", "--out", os.path.join(folder, "ladder")])
    with open(os.path.join(folder, "ladder", "convergence.json")) as f:
        ladder = json.load(f)
    level = ladder["levels"][1]
    return {"model": name, "element_m": h, "time_step_s": dt, "wall_s": summary["run"]["wall_s"],
            "estimated": level["largest_relative_error"], "quantity": level["largest_error_quantity"],
            "coarser": ladder["levels"][0]["largest_relative_error"]}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cli", default="build/test/app/catenary-cli")
    parser.add_argument("--accuracy", type=float, default=0.02)
    parser.add_argument("--out", required=True)
    parser.add_argument("models", nargs="+")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    lines = [f"| model | element m | time step ms | dynamics wall s | estimated error at the rule's level "
             f"| within {100 * args.accuracy:g} % | at (2h, 2dt) |", "|---|--:|--:|--:|---|---|--:|"]
    for model in args.models:
        r = check(args.cli, model, args.accuracy, args.out)
        ok = "yes" if r["estimated"] <= args.accuracy else "**no**"
        lines.append(f"| {r['model']} | {r['element_m']:.3f} | {1e3 * r['time_step_s']:.3f} | {r['wall_s']:.1f} "
                     f"| {100 * r['estimated']:.2f} % ({r['quantity']}) | {ok} | {100 * r['coarser']:.2f} % |")
        print(lines[-1], file=sys.stderr, flush=True)
    with open(os.path.join(args.out, "accuracy-check.md"), "w") as f:
        f.write("\n".join(lines) + "\n")
    print(os.path.join(args.out, "accuracy-check.md"))


if __name__ == "__main__":
    main()
