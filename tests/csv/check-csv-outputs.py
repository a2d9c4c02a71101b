#!/usr/bin/env python3
"""Reads every CSV that catenary-cli writes back with Python's csv module (RFC 4180).

Usage: check-csv-outputs.py CATENARY_CLI MODEL.json WORKDIR

Runs `run`, `static` and a two-case `sweep` of MODEL (whose section, wire, probe and pantograph
names hold commas, double quotes and line breaks), then checks that every row of every CSV has as
many fields as its header, that the names read back exactly and that the other fields are numbers.
"""

import csv
import json
import pathlib
import shutil
import subprocess
import sys

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def read_csv(path):
    try:
        with open(path, newline="", encoding="utf-8") as f:
            return list(csv.reader(f, strict=True))
    except (OSError, csv.Error) as e:
        failures.append(f"{path.name}: cannot read: {e}")
        return []


def is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def check_table(path, name_columns, allow_empty=()):
    """Every row as wide as the header; columns in name_columns hold names, the rest numbers."""
    rows = read_csv(path)
    check(len(rows) >= 2, f"{path.name}: no data rows")
    if not rows:
        return [], []
    header, data = rows[0], rows[1:]
    for i, row in enumerate(data, start=2):
        check(len(row) == len(header), f"{path.name} row {i}: {len(row)} fields, header has {len(header)}")
        for column, value in zip(header, row):
            if column in name_columns:
                continue
            ok = is_number(value) or (value == "" and column in allow_empty)
            check(ok, f"{path.name} row {i}, column {column!r}: not a number: {value!r}")
    return header, data


def column(header, data, name):
    if name not in header:
        return set()
    k = header.index(name)
    return {row[k] if k < len(row) else None for row in data}


def check_result_folder(folder, model, dynamic):
    section = model["sections"][0]["name"]
    wires = [w["name"] for w in model["sections"][0]["wires"]]
    contact = [w["name"] for w in model["sections"][0]["wires"] if w["role"] == "contact"]
    probes = [p["name"] for p in model["probes"]]
    pantographs = [p["name"] for p in model["train"]["pantographs"]]

    h, d = check_table(folder / "static_nodes.csv", {"wire"})
    check(h == ["wire", "x", "y", "z"], f"static_nodes.csv header {h}")
    check(column(h, d, "wire") == set(wires), f"static_nodes.csv wires {column(h, d, 'wire')}")
    h, d = check_table(folder / "static_droppers.csv", {"section", "upper_wire", "lower_wire"})
    check(column(h, d, "section") == {section}, "static_droppers.csv section names")
    check(column(h, d, "upper_wire") == {wires[0]}, "static_droppers.csv upper wires")
    check(column(h, d, "lower_wire") == set(contact), "static_droppers.csv lower wires")
    h, d = check_table(folder / "static_spans.csv", {"section", "wire"})
    check(column(h, d, "section") == {section}, "static_spans.csv section names")
    check(column(h, d, "wire") == set(wires), "static_spans.csv wires")
    h, d = check_table(folder / "static_supports.csv", {"section", "wire", "type"})
    check(column(h, d, "wire") == set(wires), "static_supports.csv wires")
    h, d = check_table(folder / "static_elasticity.csv", {"wire"})
    check(column(h, d, "wire") == set(contact), "static_elasticity.csv wires")
    h, d = check_table(folder / "elasticity_uniformity.csv", {"section", "wire"}, allow_empty={"ratio"})
    check(column(h, d, "section") == {section}, "elasticity_uniformity.csv section names")
    check(column(h, d, "wire") == set(contact), "elasticity_uniformity.csv wires")
    if not dynamic:
        return
    h, d = check_table(folder / "probes.csv", set())
    expected = ["t"] + [c for p in probes for c in (p, p + ".v")]
    check(h == expected, f"probes.csv header {h}, expected {expected}")
    h, d = check_table(folder / "snapshots.csv", {"wire"})
    check(column(h, d, "wire") == set(contact), "snapshots.csv wires")
    h, d = check_table(folder / "uplift_envelope.csv", {"wire"})
    check(h == ["wire", "x", "max_uz_m", "min_uz_m"], f"uplift_envelope.csv header {h}")
    check(column(h, d, "wire") == set(contact), "uplift_envelope.csv wires")
    h, d = check_table(folder / "contact.csv", set(), allow_empty={p + ".y" for p in pantographs})
    for p in pantographs:
        for suffix in [".x", ".F_raw", ".F_filtered", ".head_z", ".y"] + [".F." + w for w in contact]:
            check(p + suffix in h, f"contact.csv: no column {p + suffix!r}")
    h, d = check_table(folder / "uplift.csv", {"section", "wire"})
    check(column(h, d, "section") == {section}, "uplift.csv section names")
    check(column(h, d, "wire") == set(contact), "uplift.csv wires")
    h, d = check_table(folder / "psd.csv", {"pantograph"})
    check(column(h, d, "pantograph") == set(pantographs), "psd.csv pantograph names")
    summary = json.loads((folder / "summary.json").read_text(encoding="utf-8"))
    check([p["name"] for p in summary["pantographs"]] == pantographs, "summary.json pantograph names")


def main():
    cli, model_file, work = sys.argv[1], pathlib.Path(sys.argv[2]), pathlib.Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    model = json.loads(model_file.read_text(encoding="utf-8"))
    subprocess.run([cli, "run", str(model_file), "--out", str(work / "run"), "-q"], check=True,
                   stdout=subprocess.DEVNULL)
    check_result_folder(work / "run", model, dynamic=True)
    subprocess.run([cli, "static", str(model_file), "--out", str(work / "static"), "-q"], check=True,
                   stdout=subprocess.DEVNULL)
    check_result_folder(work / "static", model, dynamic=False)

    subprocess.run([cli, "assess", str(model_file), "--criteria", "en50367-design", "--out", str(work / "assess"),
                    "-q"], stdout=subprocess.DEVNULL)
    h, d = check_table(work / "assess" / "design_assessment.csv",
                       {"criterion", "subject", "quantity", "unit", "relation", "verdict", "reason", "variant",
                        "confidence", "source"}, allow_empty={"value", "limit"})
    pantographs = {p["name"] for p in model["train"]["pantographs"]}
    contact = {w["name"] for w in model["sections"][0]["wires"] if w["role"] == "contact"}
    check(pantographs <= column(h, d, "subject"), "design_assessment.csv pantograph names")
    check(contact <= column(h, d, "subject"), "design_assessment.csv contact wires")

    shutil.copy(model_file, work / "model.json")
    study = {"format": "catenary-studio-study", "version": 1, "model": "model.json", "mode": "grid",
             "parameters": [{"path": "/train/speed_km_h", "values": [150, 160]}]}
    (work / "study.json").write_text(json.dumps(study), encoding="utf-8")
    subprocess.run([cli, "sweep", str(work / "study.json"), "--out", str(work / "sweep"), "--jobs", "1", "-q"],
                   check=True, stdout=subprocess.DEVNULL)
    h, d = check_table(work / "sweep" / "sweep.csv", {"status"})
    for p in model["train"]["pantographs"]:
        check(p["name"] + ":mean_N" in h, f"sweep.csv: no column for {p['name']!r}")
    check(len(d) == 2 and all(row[-1] == "ok" for row in d), f"sweep.csv cases {d}")
    for case in sorted((work / "sweep").glob("case-*")):
        check_result_folder(case, model, dynamic=True)

    for message in failures[:50]:
        print("FAIL:", message)
    print(f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
