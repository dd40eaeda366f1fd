#!/usr/bin/env python3
"""Rewrites the regress expectations of the suite from a measured `ldtrack regress` run.

Usage: scenarios/suite/set_expectations.py REGRESS_OUT/regress.json [--suite scenarios/suite]
                                            [--trackers sort,bytetrack]

For every case of regress.json (its tier: short or full) the expectation line of that tracker in
that scenario file is replaced, with the suite's stated margins: MOTA, IDF1 and HOTA at measured
- 0.10 (rounded down to 2 decimals), IDSW at measured + max(3, measured / 2) (rounded up), and a
comment with the measured values. Only lines that already exist are rewritten (a tracker without
an expectation in a file stays without one); the rest of each file is kept byte for byte.
Expectations measured this way detect change; where a measured value is poor (MOTA below 0.3, say),
the expectation says nothing about quality.
"""
import argparse
import json
import math
import pathlib
import re
import sys


def bounds(values):
    """The expectation line's body and comment for measured {metric: value}."""
    def lower(v):
        return math.floor(round((v - 0.10) * 100, 6)) / 100
    idsw = values["IDSW"]
    body = "{MOTA: \">= %.2f\", IDF1: \">= %.2f\", HOTA: \">= %.2f\", IDSW: \"<= %d\"}" % (
        lower(values["MOTA"]), lower(values["IDF1"]), lower(values["HOTA"]),
        math.ceil(idsw + max(3.0, idsw / 2.0)))
    comment = "# measured MOTA %.3f, IDF1 %.3f, HOTA %.3f, IDSW %d" % (
        values["MOTA"], values["IDF1"], values["HOTA"], round(idsw))
    return body, comment


def rewrite(text, tier, tracker, body, comment):
    """Replaces the tracker's line in the tier's expectations block; returns (text, replaced)."""
    lines = text.split("\n")
    in_short = False
    short_indent = None
    for k, line in enumerate(lines):
        stripped = line.strip()
        indent = len(line) - len(line.lstrip())
        if re.match(r"^short:\s*$", stripped) and line.startswith("  "):
            in_short, short_indent = True, indent
            continue
        if in_short and stripped and indent <= short_indent:
            in_short = False
        m = re.match(r"^(\s*)" + re.escape(tracker) + r":\s*\{.*$", line)
        if not m:
            continue
        if (tier == "short") != in_short:
            continue
        lines[k] = "%s%s: %s  %s" % (m.group(1), tracker, body, comment)
        return "\n".join(lines), True
    return text, False


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("regress_json")
    parser.add_argument("--suite", default="scenarios/suite")
    parser.add_argument("--trackers", default="", help="only these trackers (comma-separated)")
    args = parser.parse_args()
    run = json.loads(pathlib.Path(args.regress_json).read_text())
    only = [t for t in args.trackers.split(",") if t]
    files = {}
    for path in sorted(pathlib.Path(args.suite).glob("*.yaml")):
        m = re.search(r"^name:\s*(\S+)", path.read_text(), re.M)
        if m:
            files[m.group(1)] = path
    changed = 0
    for case in run["cases"]:
        if only and case["tracker"] not in only:
            continue
        if case["error"]:
            sys.exit("%s %s: the run failed: %s" % (case["scenario"], case["tracker"], case["error"]))
        path = files.get(case["scenario"])
        if path is None:
            sys.exit("scenario %s: no file in %s" % (case["scenario"], args.suite))
        values = {c["metric"]: c["value"] for c in case["checks"]}
        body, comment = bounds(values)
        text, ok = rewrite(path.read_text(), run["tier"], case["tracker"], body, comment)
        if not ok:
            sys.exit("%s: no %s expectation line for tier %s" % (path, case["tracker"], run["tier"]))
        path.write_text(text)
        changed += 1
        print("%-32s %-10s %s" % (case["scenario"], case["tracker"], comment[2:]))
    print("%d expectation lines rewritten (tier %s)" % (changed, run["tier"]))


if __name__ == "__main__":
    main()
