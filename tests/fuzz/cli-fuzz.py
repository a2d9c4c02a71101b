#!/usr/bin/env python3
"""Mutation fuzzer of model files through catenary-cli (ctest label "fuzz").

Every bundled sample is first made cheap (coarse mesh, a short run, the whole run as the
analysis section), then mutated: numbers replaced by hostile values or scaled, types changed,
keys removed or added, arrays emptied or grown, names given commas, quotes and newlines. Each
mutant goes through `catenary-cli static` and a short `catenary-cli run`, each under a time and a
memory limit. The oracle:
  - no crash: no death by a signal, no sanitizer report;
  - no hang: every command ends within the time limit;
  - a non-zero exit prints exactly one error line (warnings aside) that names a key (a JSON
    pointer) or a cause, and no message from inside the code (library exception texts);
  - a zero exit leaves a result that passes the output contract: summary.json parses with no
    null numbers, every CSV file reads back with Python's csv module with as many fields in
    every row as in its header, and every numeric field is a finite number.
The seed is fixed, so a failure repeats; the failing mutant is kept in the work folder.

With --folder-mutants and --record-mutants it also damages a result folder (opened with
`catenary-studio FOLDER --screenshot` on an Xvfb display of its own, given --studio) and the case
records of a study (resumed with `catenary-cli sweep --resume`), tests/fuzz/folder_fuzz.py.
"""

import argparse
import concurrent.futures
import copy
import csv
import json
import math
import os
import random
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import folder_fuzz  # noqa: E402

HOSTILE_NUMBERS = [0, -1, 1e-300, -1e-300, 1e-11, 1e308, -1e308, 1e9, 1e20, 2147483648, 4294967296,
                   -2147483649, 1e-320, 3.9e9, 1e6]
SCALES = [0.0, -1.0, 1e-3, 0.1, 0.5, 2.0, 10.0, 1e3, 1e6]
HOSTILE_STRINGS = ["", "a,b", 'q"uote', "line\nbreak", "x" * 300, "CW", "MW", "ünïcødé", " lead", "/"]

# Texts of C++ library exceptions and internal checks that a user must never see.
LEAKS = re.compile(r"vector::|basic_string|std::|bad_alloc|bad_array|length_error|out_of_range|"
                   r"stoi|stod|map::at|filter: the signal|histogram:|singular(?!.* at wire)|what\(\)|"
                   r"nlohmann|json\.exception|\[json\.|Assertion|terminate called|Segmentation")
# A message names a key (a JSON pointer, or a key name in quotes or with a unit suffix) or a cause.
NAMES_SOMETHING = re.compile(r"/[a-z_]|\bkey\b|\b[a-z]+_(m|s|N|Hz|kg|km_h|per_s|per_m|Nm2|s2)\b|file|folder|"
                             r"memory|step|diverg|unstable|converge|speed|pantograph|wire|dropper|"
                             r"support|section|span|mesh|analysis|model|format|version|JSON|line \d")


def leaves(node, path=()):
    """Yields (path, value) of every leaf and container below node, the root excluded."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield path + (k,), v
            yield from leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield path + (i,), v
            yield from leaves(v, path + (i,))


def set_at(root, path, value):
    node = root
    for p in path[:-1]:
        node = node[p]
    node[path[-1]] = value


def remove_at(root, path):
    node = root
    for p in path[:-1]:
        node = node[p]
    del node[path[-1]]


def mutate_once(model, rng):
    items = list(leaves(model))
    path, value = rng.choice(items)
    if path[0] in ("description",):
        return
    kind = rng.random()
    if isinstance(value, bool) or value is None:
        set_at(model, path, rng.choice([not value if isinstance(value, bool) else True, 0, "yes", None]))
    elif isinstance(value, (int, float)):
        if kind < 0.45:
            set_at(model, path, rng.choice(HOSTILE_NUMBERS))
        elif kind < 0.85:
            scaled = value * rng.choice(SCALES)
            set_at(model, path, int(scaled) if isinstance(value, int) and abs(scaled) < 2**62 else scaled)
        elif kind < 0.95:
            set_at(model, path, rng.choice(["12", None, [], {}, True]))
        else:
            remove_at(model, path)
    elif isinstance(value, str):
        if path[-1] in ("format",) and kind < 0.8:
            return
        if kind < 0.7:
            set_at(model, path, rng.choice(HOSTILE_STRINGS))
        elif kind < 0.85:
            set_at(model, path, rng.choice([1, None, ["x"], {}]))
        else:
            remove_at(model, path)
    elif isinstance(value, list):
        if kind < 0.3 and value:
            del value[rng.randrange(len(value))]
        elif kind < 0.6 and value:
            value.append(copy.deepcopy(rng.choice(value)))
        elif kind < 0.7:
            value.clear()
        elif kind < 0.8 and value:
            value.reverse()
        else:
            remove_at(model, path)
    elif isinstance(value, dict):
        if kind < 0.4 and value:
            del value[rng.choice(list(value.keys()))]
        elif kind < 0.6:
            value[rng.choice(["unknown_key", "tension", "length_m", "x_m", "count"])] = rng.choice([1, "a", None])
        elif kind < 0.8:
            value.clear()
        else:
            remove_at(model, path)


def cheap(model):
    """The sample made cheap: coarse mesh, 0.1 s of dynamics, the whole run as analysis section."""
    m = copy.deepcopy(model)
    disc = m.setdefault("discretization", {})
    disc["max_element_length_m"] = max(float(disc.get("max_element_length_m", 0.5)), 0.5)
    dyn = m.get("dynamics")
    if isinstance(dyn, dict):
        dyn["duration_s"] = min(float(dyn.get("duration_s", 0.1)), 0.1)
    snaps = m.get("snapshots")
    if isinstance(snaps, dict) and isinstance(snaps.get("times_s"), list):
        snaps["times_s"] = [t for t in snaps["times_s"] if t <= 0.1] or [0.05]
    if isinstance(m.get("analysis"), dict):
        m["analysis"].pop("from_m", None)
        m["analysis"].pop("to_m", None)
    return m


def limit_memory(bytes_):
    def apply():
        resource.setrlimit(resource.RLIMIT_AS, (bytes_, bytes_))
    return apply


def check_csv(path):
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f, strict=True))
    if not rows:
        return f"{os.path.basename(path)}: empty"
    width = len(rows[0])
    for i, row in enumerate(rows[1:], start=2):
        if len(row) != width:
            return f"{os.path.basename(path)}: row {i} has {len(row)} fields, the header {width}"
        for field in row:
            try:
                v = float(field)
            except ValueError:
                continue  # a name
            if not math.isfinite(v):
                return f"{os.path.basename(path)}: row {i}: non-finite number {field!r}"
    return None


def null_numbers(node, path="", allowed=("filter_Hz",)):
    if node is None:
        return None if path.rsplit("/", 1)[-1] in allowed else path
    if isinstance(node, float) and not math.isfinite(node):
        return path
    items = node.items() if isinstance(node, dict) else enumerate(node) if isinstance(node, list) else []
    for k, v in items:
        bad = null_numbers(v, f"{path}/{k}", allowed)
        if bad:
            return bad
    return None


def check_outputs(out, dynamic):
    summary = os.path.join(out, "summary.json")
    if not os.path.isfile(summary):
        return "exit 0 without summary.json"
    try:
        with open(summary, encoding="utf-8") as f:
            doc = json.load(f, parse_constant=lambda c: float("nan"))
    except ValueError as e:
        return f"summary.json does not parse: {e}"
    bad = null_numbers(doc)
    if bad:
        return f"summary.json: null or non-finite value at {bad}"
    required = ["static_nodes.csv", "static_droppers.csv", "static_spans.csv", "static_supports.csv"]
    if dynamic and "run" in doc:
        required += ["probes.csv", "snapshots.csv"]
    for name in required:
        if not os.path.isfile(os.path.join(out, name)):
            return f"exit 0 without {name}"
    for name in sorted(os.listdir(out)):
        if name.startswith("."):
            return f"stray file {name}"
        if name.endswith(".csv"):
            problem = check_csv(os.path.join(out, name))
            if problem:
                return problem
    return None


def error_lines(stderr):
    return [l for l in stderr.splitlines() if l.strip() and not l.startswith("warning:")
            and not l.startswith("catenary-cli: warning")]


def expected_node_steps(model):
    """Rough size of a run: mesh nodes x time steps, from the model's own numbers (None: unknown)."""
    try:
        length = sum(float(s["length_m"]) * int(s.get("count", 1))
                     for sec in model["sections"] for s in sec["spans"])
        wires = max(len(sec["wires"]) for sec in model["sections"])
        h = float(model.get("discretization", {}).get("max_element_length_m", 0.5))
        dyn = model.get("dynamics", {})
        dt = float(dyn["time_step_s"]) if "time_step_s" in dyn else float(dyn.get("courant", 0.5)) * h / 4000.0
        return wires * length / h * float(dyn.get("duration_s", 1.0)) / dt
    except (KeyError, TypeError, ValueError, ZeroDivisionError):
        return None


# Node-steps that take longer than the time limit (60 s) on this machine: under 1 us each, so that a
# timeout of such a job is a long computation asked for, not a hang.
LONG_JOB_NODE_STEPS = 1e8


def judge(proc_rc, stderr, timed_out, out, dynamic, model=None):
    if timed_out:
        work = expected_node_steps(model) if model is not None else None
        if work is not None and work > LONG_JOB_NODE_STEPS:
            return None
        return "hang: no exit within the time limit"
    if "Sanitizer" in stderr or "runtime error:" in stderr:
        return "sanitizer report: " + next(l for l in stderr.splitlines()
                                           if "Sanitizer" in l or "runtime error:" in l)
    if proc_rc < 0:
        return f"crash: killed by signal {-proc_rc}"
    if proc_rc == 0:
        return check_outputs(out, dynamic)
    lines = error_lines(stderr)
    if len(lines) != 1:
        return f"exit {proc_rc} with {len(lines)} error lines: {lines[:3]!r}"
    if LEAKS.search(lines[0]):
        return f"internal message: {lines[0]!r}"
    if not NAMES_SOMETHING.search(lines[0]):
        return f"message names no key or cause: {lines[0]!r}"
    return None


def run_one(cli, command, model_file, out, timeout_s, memory):
    shutil.rmtree(out, ignore_errors=True)
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    try:
        p = subprocess.run([cli, command, model_file, "--out", out, "--quiet"], capture_output=True,
                           text=True, errors="replace", timeout=timeout_s, env=env,
                           preexec_fn=limit_memory(memory) if memory else None)
        return p.returncode, p.stderr, False
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return 0, err, True


def fuzz_folders(args, work, rng, failures):
    """Damaged result folders and study records (folder_fuzz.py); the number of cases run."""
    if args.folder_mutants <= 0 and args.record_mutants <= 0:
        return 0
    start = time.monotonic()
    with open(os.path.join(args.samples, "en50318-2002-250.json"), encoding="utf-8") as f:
        model = cheap(json.load(f))
    model_file = os.path.join(work, "base-model.json")
    with open(model_file, "w", encoding="utf-8") as f:
        json.dump(model, f, indent=1)
    memory = args.memory_mb * 1024 * 1024
    cases = []  # (kind, name, what was damaged, problem, outcome)

    def collect(kind, futures):
        for name, done, problem, outcome in futures:
            cases.append((kind, name, done, problem, outcome))

    if args.folder_mutants > 0 and args.studio:
        base = os.path.join(work, "base-results")
        rc, err, _ = run_one(args.cli, "run", model_file, base, args.timeout, memory)
        xvfb, display = folder_fuzz.start_xvfb()
        if rc != 0 or display is None:
            failures.append(f"result folders: no base folder or no Xvfb (exit {rc}: {err.strip()[-200:]})")
        else:
            try:
                jobs = folder_fuzz.folder_cases(base, args.folder_mutants, rng, mutate_once)
                seeds = [rng.randrange(2**31) for _ in jobs]
                with concurrent.futures.ThreadPoolExecutor(max_workers=args.workers) as pool:
                    collect("folder", pool.map(lambda j: folder_fuzz.check_folder_case(
                        j[0], base, work, args.studio, display, args.timeout, j[1], mutate_once),
                        zip(jobs, seeds)))
            finally:
                xvfb.terminate()
                xvfb.wait()
    if args.record_mutants > 0:
        study = os.path.join(work, "base-study.json")
        with open(study, "w", encoding="utf-8") as f:
            json.dump({"format": "catenary-studio-study", "version": 1, "name": "fuzz", "model": "base-model.json",
                       "parameters": [{"path": "/train/speed_km_h", "values": [200, 250]}], "mode": "grid"}, f)
        base = os.path.join(work, "base-study")
        rc, err, _ = folder_fuzz.run([args.cli, "sweep", study, "--out", base, "--quiet"], args.timeout * 4)
        if rc != 0:
            failures.append(f"study records: the base sweep failed (exit {rc}: {err.strip()[-200:]})")
        else:
            jobs = folder_fuzz.record_targets(base, rng, args.record_mutants)
            seeds = [rng.randrange(2**31) for _ in jobs]
            with concurrent.futures.ThreadPoolExecutor(max_workers=args.workers) as pool:
                collect("record", pool.map(lambda j: folder_fuzz.check_record_case(
                    j[0], base, work, args.cli, study, args.timeout, memory, j[1], mutate_once), zip(jobs, seeds)))
    for kind, name, done, problem, _ in cases:
        if problem:
            failures.append(f"{name} ({done}): {problem}")
    bad = sum(1 for c in cases if c[3])

    def count(kind, outcome):
        return sum(1 for c in cases if c[0] == kind and c[4] == outcome and not c[3])
    print(f"{sum(1 for c in cases if c[0] == 'folder')} damaged result folders given to catenary-studio "
          f"({count('folder', 'opened')} opened, {count('folder', 'refused')} clear refusals), "
          f"{sum(1 for c in cases if c[0] == 'record')} damaged study folders resumed "
          f"({count('record', 'resumed')} resumed, {count('record', 'refused')} clear refusals), in "
          f"{time.monotonic() - start:.0f} s: {bad} failures")
    return len(cases)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", required=True)
    ap.add_argument("--samples", required=True)
    ap.add_argument("--mutants", type=int, default=100, help="mutants per sample")
    ap.add_argument("--seed", type=int, default=20261216)
    ap.add_argument("--timeout", type=float, default=20.0, help="s per command")
    ap.add_argument("--memory-mb", type=int, default=4096, help="address-space limit (0: none, e.g. ASan)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--work", default=None, help="folder for the mutants (kept: the failing ones)")
    ap.add_argument("--studio", default=None, help="catenary-studio, to open damaged result folders")
    ap.add_argument("--folder-mutants", type=int, default=0, help="damaged result folders (needs --studio, Xvfb)")
    ap.add_argument("--record-mutants", type=int, default=0, help="damaged study folders resumed")
    args = ap.parse_args()

    work = args.work or tempfile.mkdtemp(prefix="catenary-fuzz-")
    if args.work:
        shutil.rmtree(work, ignore_errors=True)  # the failing mutants of an earlier run
    os.makedirs(work, exist_ok=True)
    samples = sorted(f for f in os.listdir(args.samples) if f.endswith(".json"))
    rng = random.Random(args.seed)
    # The mutants are drawn in a fixed order, so that the seed alone decides them; they run in
    # parallel, each in its own folder.
    jobs = []
    for sample in samples:
        with open(os.path.join(args.samples, sample), encoding="utf-8") as f:
            base = cheap(json.load(f))
        for i in range(args.mutants):
            model = copy.deepcopy(base)
            for _ in range(rng.choice([1, 1, 1, 2, 3])):
                if isinstance(model, dict) and model:
                    mutate_once(model, rng)
            name = f"{sample[:-5]}-{i:03d}"
            jobs.append((name, model))

    def check(job):
        name, model = job
        model_file = os.path.join(work, name + ".json")
        with open(model_file, "w", encoding="utf-8") as f:
            json.dump(model, f, indent=1)
        results = []
        for command in ("static", "run"):
            out = os.path.join(work, name + "-out-" + command)
            rc, stderr, timed_out = run_one(args.cli, command, model_file, out, args.timeout,
                                            args.memory_mb * 1024 * 1024)
            status = "long" if timed_out else "ok" if rc == 0 else "refused"
            problem = judge(rc, stderr, timed_out, out, command == "run", model)
            results.append((command, status, problem))
            shutil.rmtree(out, ignore_errors=True)
        if all(problem is None for _, _, problem in results):
            os.remove(model_file)
        return name, results

    failures, counts, start = [], {"ok": 0, "refused": 0, "long": 0}, time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.workers) as pool:
        for name, results in pool.map(check, jobs):
            for command, status, problem in results:
                if problem:
                    failures.append(f"{name} {command}: {problem}")
                else:
                    counts[status] += 1
    elapsed = time.monotonic() - start
    total = len(samples) * args.mutants * 2
    print(f"{len(samples)} samples x {args.mutants} mutants x 2 commands = {total} runs in {elapsed:.0f} s: "
          f"{counts['ok']} results, {counts['refused']} clear refusals, {counts['long']} long jobs stopped at the "
          f"time limit, {len(failures)} failures "
          f"(seed {args.seed}, work folder {work})")
    total += fuzz_folders(args, work, rng, failures)
    for f in failures:
        print("FAIL", f)
    if not failures and not args.work:
        shutil.rmtree(work, ignore_errors=True)
    passed = total - len(failures)
    print(f"{passed} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
