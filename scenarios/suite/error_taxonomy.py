#!/usr/bin/env python3
"""What a tracker's errors are, and where the detector's scores put the missed people.

Usage: scenarios/suite/error_taxonomy.py [--tracker ldtrack] RUN_OUT...
  RUN_OUT: an `ldtrack run ... --save-detections` output folder (one camera is enough). For the
  score table, run the detector at a low threshold, e.g. `--config low.yaml` with
  `ldtrack: {sigma_cls: 0.05}`, so that the saved detections hold the low-score boxes too.

Prints two Markdown tables (boxes matched one-to-one at IoU >= 0.5, greedily by IoU; gt rows that
MOT17 preprocessing ignores, i.e. conf 0 or class != 1, are neither TP nor FN, and a box on one
is not an FP, as TrackEval removes it):
  1. per scenario, the tracker's TP, its FP split into duplicates (IoU >= 0.5 with an already
     matched person), mislocalised (best IoU 0.1-0.5 with a person) and background (< 0.1), and its
     FN split by visibility and by box height;
  2. per scenario, the saved detections per score bin as TP / FP.
"""
import argparse
import collections
import glob
import os

SCORE_BINS = (0.05, 0.1, 0.2, 0.3, 0.35, 0.4, 0.45, 1.01)


def load_rows(path):
    """Rows of a MOTChallenge text file by frame: lists of floats."""
    rows = collections.defaultdict(list)
    with open(path) as f:
        for line in f:
            fields = line.strip().split(',')
            if len(fields) >= 6:
                rows[int(float(fields[0]))].append([float(x) for x in fields])
    return rows


def iou(a, b):
    """IoU of two rows (left, top, width, height in columns 2-5)."""
    iw = max(0.0, min(a[2] + a[4], b[2] + b[4]) - max(a[2], b[2]))
    ih = max(0.0, min(a[3] + a[5], b[3] + b[5]) - max(a[3], b[3]))
    inter = iw * ih
    union = a[4] * a[5] + b[4] * b[5] - inter
    return inter / union if union > 0 else 0.0


def split_gt(rows):
    """(scored, ignored) gt rows of one frame: scored = conf != 0 and class 1."""
    scored = [g for g in rows if g[6] != 0 and int(g[7]) == 1]
    ignored = [g for g in rows if not (g[6] != 0 and int(g[7]) == 1)]
    return scored, ignored


def match(boxes, people):
    """Greedy one-to-one matching at IoU >= 0.5: (matched box indices, matched person indices)."""
    pairs = sorted(((iou(b, p), i, j) for i, b in enumerate(boxes) for j, p in enumerate(people)),
                   reverse=True)
    mb, mp = set(), set()
    for v, i, j in pairs:
        if v < 0.5:
            break
        if i not in mb and j not in mp:
            mb.add(i)
            mp.add(j)
    return mb, mp


def one_file(pattern):
    files = glob.glob(pattern)
    if not files:
        raise SystemExit(f"error_taxonomy: no file matches {pattern}")
    return files[0]


def tracker_errors(run, tracker):
    gt = load_rows(one_file(os.path.join(run, 'gt', '*', 'gt', 'gt.txt')))
    tracks = load_rows(one_file(os.path.join(run, 'trackers', tracker, 'data', '*.txt')))
    c = collections.Counter()
    for frame in set(gt) | set(tracks):
        scored, ignored = split_gt(gt.get(frame, []))
        boxes = tracks.get(frame, [])
        mb, mp = match(boxes, scored)
        c['TP'] += len(mb)
        for i, b in enumerate(boxes):
            if i in mb or any(iou(b, g) >= 0.5 for g in ignored):
                continue
            c['FP'] += 1
            best = max([iou(b, g) for g in scored + ignored] or [0.0])
            if any(iou(b, scored[j]) >= 0.5 for j in mp):
                c['dup'] += 1
            elif best >= 0.1:
                c['loc'] += 1
            else:
                c['bg'] += 1
        for j, g in enumerate(scored):
            if j in mp:
                continue
            c['FN'] += 1
            vis = g[8] if len(g) > 8 else 1.0
            c['vis<0.4' if vis < 0.4 else 'vis<0.7' if vis < 0.7 else 'vis>=0.7'] += 1
            c['h<60' if g[5] < 60 else 'h>=60'] += 1
    return c


def score_bins(run):
    gt = load_rows(one_file(os.path.join(run, 'gt', '*', 'gt', 'gt.txt')))
    dets = load_rows(one_file(os.path.join(run, 'detections', '*.txt')))
    tp, fp = collections.Counter(), collections.Counter()
    for frame, boxes in dets.items():
        scored, ignored = split_gt(gt.get(frame, []))
        used = set()
        for d in sorted(boxes, key=lambda d: -d[6]):
            k = max(i for i, edge in enumerate(SCORE_BINS) if d[6] >= edge) if d[6] >= SCORE_BINS[0] else -1
            if k < 0:
                continue
            best = max([(iou(d, g), j) for j, g in enumerate(scored) if j not in used] or [(0.0, -1)])
            if best[0] >= 0.5:
                used.add(best[1])
                tp[k] += 1
            elif not any(iou(d, g) >= 0.5 for g in ignored):
                fp[k] += 1
    return tp, fp


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--tracker', default='ldtrack')
    parser.add_argument('runs', nargs='+')
    a = parser.parse_args()
    print('| scenario | TP | FP | FP dup | FP mislocalised | FP background | FN | FN vis<0.4 | '
          'vis 0.4-0.7 | vis>=0.7 | FN h<60 px | h>=60 px |')
    print('|---|' + '---:|' * 11)
    for run in a.runs:
        c = tracker_errors(run, a.tracker)
        keys = ['TP', 'FP', 'dup', 'loc', 'bg', 'FN', 'vis<0.4', 'vis<0.7', 'vis>=0.7', 'h<60', 'h>=60']
        print(f'| {os.path.basename(run.rstrip("/"))} | ' + ' | '.join(str(c[k]) for k in keys) + ' |')
    print()
    edges = list(zip(SCORE_BINS, SCORE_BINS[1:]))
    print('| scenario | ' + ' | '.join(f'[{lo}, {hi if hi <= 1 else 1}] TP/FP' for lo, hi in edges) + ' |')
    print('|---|' + '---|' * len(edges))
    for run in a.runs:
        tp, fp = score_bins(run)
        print(f'| {os.path.basename(run.rstrip("/"))} | ' +
              ' | '.join(f'{tp[k]}/{fp[k]}' for k in range(len(edges))) + ' |')


if __name__ == '__main__':
    main()
