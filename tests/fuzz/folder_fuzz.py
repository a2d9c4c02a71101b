"""Hostile result folders and study records, for tests/fuzz/cli-fuzz.py.

A result folder written by `catenary-cli run` is copied and damaged: summary.json, model.json or a
CSV file mutated as JSON or as CSV fields (hostile and non-finite numbers), truncated at a random
byte, grown to a huge sparse file, emptied, replaced by bytes or by a FIFO. Each is opened with
`catenary-studio FOLDER --screenshot` (the tool that reads result folders) on an Xvfb display.
A study folder written by `catenary-cli sweep` is copied and its case records
(case-NNN/case-result.json) or its marker (sweep-study.json) damaged the same way, then resumed
with `catenary-cli sweep --resume`. The oracle is that of the model fuzzer: no signal, no hang,
and either a valid result or exactly one error line that names the file or the cause.
"""

import copy
import json
import os
import random
import re
import shutil
import subprocess
import tempfile
import time

HOSTILE_FIELDS = ["nan", "NaN", "inf", "-inf", "1e400", "-1e400", "", " ", "x", "0x10", "1e-400", "9" * 400,
                  "\"quoted\"", "1,2", "-0", "1e308", "\u00a0"]
HOSTILE_JSON_NUMBERS = [float("nan"), float("inf"), float("-inf"), 1e308, -1e308, 0, -1, 2**63, 1e-320]
HUGE_BYTES = 3 * 1024**3  # a sparse file of 3 GiB: a reader that reads it whole runs out of memory

# Lines of a program's own errors (Qt's and Mesa's notes on stderr are not).
ERROR_LINE = re.compile(r"^catenary-(studio|cli): (?!warning)")
NAMES_FILE_OR_CAUSE = re.compile(r"\.json|\.csv|folder|file|record|summary|model|column|line \d|row|key|"
                                 r"format|version|/[a-z_]|number|value|empty|truncat|large|size|study|case")
LEAKS = re.compile(r"vector::|basic_string|std::|bad_alloc|length_error|out_of_range|stoi|stod|map::at|"
                   r"nlohmann|json\.exception|\[json\.|Assertion|terminate called|Segmentation")


def json_mutants(doc, rng, mutate_once):
    """The JSON text of `doc` mutated: the model fuzzer's mutations or a non-finite number."""
    m = copy.deepcopy(doc)
    if rng.random() < 0.4:
        numbers = [p for p, v in _leaves(m) if isinstance(v, (int, float)) and not isinstance(v, bool)]
        if numbers:
            _set_at(m, rng.choice(numbers), rng.choice(HOSTILE_JSON_NUMBERS))
    else:
        for _ in range(rng.choice([1, 1, 2, 3])):
            if isinstance(m, dict) and m:
                mutate_once(m, rng)
    # allow_nan: NaN and Infinity as JavaScript writes them, which strict JSON refuses
    return json.dumps(m, indent=1, allow_nan=True).encode()


def csv_mutant(data, rng):
    """CSV bytes with one field replaced, a row cut short, a column or the header damaged."""
    lines = data.decode("utf-8", errors="replace").split("\n")
    if len(lines) < 2:
        return b"x\n"
    kind = rng.random()
    row = rng.randrange(1, max(2, len(lines) - 1))
    if kind < 0.55:
        fields = lines[row].split(",")
        fields[rng.randrange(len(fields))] = rng.choice(HOSTILE_FIELDS)
        lines[row] = ",".join(fields)
    elif kind < 0.7:
        lines[row] = lines[row].rsplit(",", 1)[0]  # a field short
    elif kind < 0.8:
        lines[0] = ",".join(reversed(lines[0].split(",")))  # columns renamed in place
    elif kind < 0.9:
        lines = [lines[0]]  # header only
    else:
        lines.insert(row, lines[0])  # a header in the middle
    return "\n".join(lines).encode()


def damage(path, rng, mutate_once):
    """Damages one file in place; returns what was done, for the failure's description."""
    name = os.path.basename(path)
    kind = rng.random()
    if kind < 0.1:
        with open(path, "r+b") as f:
            f.truncate(rng.randrange(max(1, os.path.getsize(path))))
        return "truncated"
    if kind < 0.17:
        with open(path, "r+b") as f:
            f.truncate(HUGE_BYTES)  # sparse: no disk used
        return "huge (sparse)"
    if kind < 0.22:
        open(path, "wb").close()
        return "emptied"
    if kind < 0.26:
        with open(path, "wb") as f:
            f.write(bytes(rng.randrange(256) for _ in range(rng.choice([1, 7, 300]))))
        return "random bytes"
    if kind < 0.29:
        os.remove(path)
        os.mkfifo(path)
        return "a FIFO"
    if kind < 0.32:
        os.remove(path)
        return "removed"
    with open(path, "rb") as f:
        data = f.read()
    if name.endswith(".json"):
        try:
            doc = json.loads(data)
        except ValueError:
            return "unchanged"
        data = json_mutants(doc, rng, mutate_once)
        what = "mutated JSON"
    elif name.endswith(".csv"):
        data = csv_mutant(data, rng)
        what = "mutated CSV"
    else:  # a binary file (dynamics.bin): bytes overwritten, in the header or anywhere
        data = bytearray(data)
        for _ in range(rng.choice([1, 4, 16])):
            at = rng.randrange(min(len(data), 64)) if rng.random() < 0.5 else rng.randrange(max(1, len(data)))
            if at < len(data):
                data[at] = rng.randrange(256)
        what = "bytes overwritten"
    with open(path, "wb") as f:
        f.write(data)
    return what


def judge_tool(rc, stderr, timed_out, ok_check):
    """None when the run passes the oracle, else the problem."""
    if timed_out:
        return "hang: no exit within the time limit"
    if "Sanitizer" in stderr or "runtime error:" in stderr:
        return "sanitizer report"
    if rc < 0:
        return f"crash: killed by signal {-rc} (stderr {stderr.strip()[-300:]!r})"
    if rc == 0:
        return ok_check()
    lines = [l for l in stderr.splitlines() if ERROR_LINE.match(l)]
    if len(lines) != 1:
        return f"exit {rc} with {len(lines)} error lines: {lines[:3]!r} (stderr {stderr[-300:]!r})"
    if LEAKS.search(lines[0]):
        return f"internal message: {lines[0]!r}"
    if not NAMES_FILE_OR_CAUSE.search(lines[0]):
        return f"message names no file or cause: {lines[0]!r}"
    return None


def run(cmd, timeout_s, env=None, memory=None):
    def limit():
        import resource
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, errors="replace", timeout=timeout_s, env=env,
                           preexec_fn=limit if memory else None)
        return p.returncode, p.stderr, False
    except subprocess.TimeoutExpired as e:
        err = e.stderr.decode(errors="replace") if isinstance(e.stderr, bytes) else (e.stderr or "")
        return 0, err, True


def start_xvfb():
    """An Xvfb server of our own on a free display: (process, ":N"), or (None, None) without Xvfb."""
    if shutil.which("Xvfb") is None:
        return None, None
    r, w = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(w), "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
                            pass_fds=(w,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(w)
    number = os.read(r, 32).decode().strip()
    os.close(r)
    return (proc, ":" + number) if number else (None, None)


def _leaves(node, path=()):
    if isinstance(node, dict):
        for k, v in node.items():
            yield path + (k,), v
            yield from _leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield path + (i,), v
            yield from _leaves(v, path + (i,))


def _set_at(root, path, value):
    for p in path[:-1]:
        root = root[p]
    root[path[-1]] = value


def folder_cases(base, count, rng, mutate_once):
    """(name, files to damage) for `count` damaged copies of the result folder `base`."""
    files = sorted(os.listdir(base))
    heavy = ("summary.json", "model.json", "contact.csv", "dynamics.bin")
    weighted = [f for f in files for _ in range(4 if f in heavy else 1)]
    return [(f"folder-{i:03d}", sorted({rng.choice(weighted) for _ in range(rng.choice([1, 1, 2]))}))
            for i in range(count)]


def check_folder_case(case, base, work, studio, display, timeout_s, rng_seed, mutate_once):
    name, targets = case
    rng = random.Random(rng_seed)
    folder = os.path.join(work, name)
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(base, folder)
    done = [f"{t} {damage(os.path.join(folder, t), rng, mutate_once)}" for t in targets]
    shot = os.path.join(work, name + ".png")
    env = dict(os.environ, DISPLAY=display, QT_QPA_PLATFORM="xcb")
    home = tempfile.mkdtemp(prefix="home-", dir=work)  # settings and autosave of the run's own
    env.update(HOME=home, XDG_CONFIG_HOME=home, XDG_DATA_HOME=home)
    command = [studio, folder, "--size", "640x480", "--screenshot", shot]
    rc, stderr, timed_out = run(command, timeout_s, env)
    if "could not connect to display" in stderr:  # the display's trouble, not the folder's: once more
        time.sleep(1.0)
        rc, stderr, timed_out = run(command, timeout_s, env)
    problem = judge_tool(rc, stderr, timed_out,
                         lambda: None if os.path.isfile(shot) and os.path.getsize(shot) > 0 else "exit 0 without the picture")
    shutil.rmtree(home, ignore_errors=True)
    if problem is None:
        shutil.rmtree(folder, ignore_errors=True)
        if os.path.exists(shot):
            os.remove(shot)
    return name, "; ".join(done), problem, "opened" if rc == 0 and not timed_out else "refused"


def record_targets(study_dir, rng, count):
    """(name, files to damage) for `count` damaged copies of the study folder."""
    records = sorted(os.path.join(d, "case-result.json") for d in os.listdir(study_dir)
                     if d.startswith("case-") and os.path.isfile(os.path.join(study_dir, d, "case-result.json")))
    choices = records * 4 + ["sweep-study.json"]
    return [(f"study-{i:03d}", sorted({rng.choice(choices) for _ in range(rng.choice([1, 1, 2]))}))
            for i in range(count)]


def sweep_outputs_ok(out):
    path = os.path.join(out, "sweep.json")
    if not os.path.isfile(path):
        return "exit 0 without sweep.json"
    try:
        with open(path, encoding="utf-8") as f:
            json.load(f, parse_constant=lambda c: (_ for _ in ()).throw(ValueError(c)))
    except ValueError as e:
        return f"sweep.json: {e}"
    return None


def check_record_case(case, base, work, cli, study, timeout_s, memory, rng_seed, mutate_once):
    name, targets = case
    rng = random.Random(rng_seed)
    folder = os.path.join(work, name)
    shutil.rmtree(folder, ignore_errors=True)
    shutil.copytree(base, folder)
    done = [f"{t} {damage(os.path.join(folder, t), rng, mutate_once)}" for t in targets]
    env = dict(os.environ)
    env.setdefault("OMP_NUM_THREADS", "1")
    rc, stderr, timed_out = run([cli, "sweep", study, "--out", folder, "--resume", "--quiet"], timeout_s, env,
                                memory)
    if rc == 4:
        rc = 0  # some case failed: the study's results are still written
    problem = judge_tool(rc, stderr, timed_out, lambda: sweep_outputs_ok(folder))
    if problem is None:
        shutil.rmtree(folder, ignore_errors=True)
    return name, "; ".join(done), problem, "resumed" if rc == 0 and not timed_out else "refused"
