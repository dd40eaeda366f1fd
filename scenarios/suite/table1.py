#!/usr/bin/env python3
"""Prints the Table-1 comparison written by compare_on_test_seeds.sh as Markdown.

Usage: scenarios/suite/table1.py OUT
Cells are MOTA / MOTP / MOTP* / IDF1 / IDSW (percent; IDSW a count) over all cameras of a scenario.
"""
import json
import os
import sys

PARTS = [("ldtrack_detector", "ld"), ("ldtrack_matched", "ld*"), ("sim_detector", "sim")]
BASELINES = [("sort", "SORT"), ("deepsort", "DeepSORT"), ("bytetrack", "ByteTrack")]


def combined(path, tracker):
    """COMBINED_SEQ metrics of `tracker` in the report.json at `path`, or None."""
    if not os.path.exists(path):
        return None
    with open(path) as f:
        report = json.load(f)
    t = report.get("trackers", {}).get(tracker)
    return None if t is None else t["sequences"]["COMBINED_SEQ"]


def cell(m):
    if m is None:
        return "-"
    return "%.1f / %.1f / %.1f / %.1f / %d" % (100 * m["MOTA"], 100 * m["MOTP"], 100 * m["MOTP*"],
                                               100 * m["IDF1"], int(m["IDSW"]))


def main():
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.exit("usage: table1.py OUT (a folder written by compare_on_test_seeds.sh)")
    root = sys.argv[1]
    columns = ["LDTrack"] + ["%s %s" % (b, p) for _, p in PARTS for _, b in BASELINES]
    print("MOTA / MOTP / MOTP* / IDF1 / IDSW. ld = LDTrack detector (the weights' sigma_cls, baselines at "
          "their defaults); ld* = the same detector with scenarios/configs/table1_matched_thresholds.yaml; sim = sim detector.\n")
    print("| scenario (test seed) | " + " | ".join(columns) + " |")
    print("|---" * (len(columns) + 1) + "|")
    for scenario in sorted(os.listdir(root)):
        folder = os.path.join(root, scenario)
        if not os.path.isdir(folder):
            continue
        ld = os.path.join(folder, "ldtrack_detector", "report.json")
        seed = "?"
        if os.path.exists(ld):
            with open(ld) as f:
                seed = json.load(f).get("seed", "?")
        cells = [cell(combined(ld, "ldtrack"))]
        for part, _ in PARTS:
            report = os.path.join(folder, part, "report.json")
            cells += [cell(combined(report, tracker)) for tracker, _ in BASELINES]
        print("| %s (%s) | %s |" % (scenario, seed, " | ".join(cells)))


if __name__ == "__main__":
    main()
