#!/usr/bin/env python3
"""What a tracker's errors are, where the detector's scores put the missed people, and the most a
per-frame choice of the detector's boxes could score.

Usage: scenarios/suite/error_taxonomy.py [--tracker ldtrack] [--ceiling] RUN_OUT...
  RUN_OUT: an `ldtrack run ... --save-detections` output folder; every sequence in it that has
  gt/<seq>/gt/gt.txt is counted (summed over the sequences). For the score table and the ceiling,
  run the detector at a low threshold and with a loose NMS, so that the saved detections hold the
  low-score and overlapping boxes too: `--detector ldtrack --save-detections --config low.yaml`
  with `ldtrack: {sigma_cls: 0.05, zoom_sigma: 0.05, detect_nms_iou: 0.95}`.

Prints Markdown tables (boxes matched one-to-one at IoU >= 0.5, greedily by IoU; gt rows that
MOT17 preprocessing ignores, i.e. conf 0 or class != 1, are neither TP nor FN, and a box on one
is not an FP, as TrackEval removes it):
  1. per scenario, the tracker's TP, its FP split into duplicates (IoU >= 0.5 with an already
     matched person), mislocalised (best IoU 0.1-0.5 with a person) and background (< 0.1), and its
     FN split by visibility and by box height;
  2. per scenario, the saved detections per score bin as TP / FP;
  3. with --ceiling, per scenario, the detection ceiling: the highest 1 - (FP + FN) / GT (MODA,
     MOTA without identity switches) that keeping each frame's saved boxes above a score threshold
     and then greedy NMS at an IoU threshold reaches, over the grid CEILING_SCORES x CEILING_NMS.
     A tracker that chooses boxes frame by frame (thresholds, NMS) cannot score above it; only one
     that carries people through frames where their box scores low can. Compare it with the
     tracker's MODA from a run at the tracker's own settings (detection_ceiling.sh does both).
"""
import argparse
import collections
import glob
import os

SCORE_BINS = (0.05, 0.1, 0.2, 0.3, 0.35, 0.4, 0.45, 1.01)
CEILING_SCORES = (0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6)
CEILING_NMS = (0.3, 0.4, 0.5, 0.6, 0.7, 0.8)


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


def sequences(run, folder):
    """(gt rows, rows of OUT/<folder>/<seq>.txt) per sequence of a run that has both files."""
    gts = sorted(glob.glob(os.path.join(run, 'gt', '*', 'gt', 'gt.txt')))
    if not gts:
        raise SystemExit(f"error_taxonomy: {run} has no gt/<seq>/gt/gt.txt (not an `ldtrack run` output?)")
    pairs = []
    for gt in gts:
        seq = os.path.basename(os.path.dirname(os.path.dirname(gt)))
        res = os.path.join(run, folder, seq + '.txt')
        if os.path.exists(res):
            pairs.append((load_rows(gt), load_rows(res)))
    if not pairs:
        raise SystemExit(f"error_taxonomy: {run}/{folder} has no <seq>.txt for any sequence in {run}/gt")
    return pairs


def tracker_errors(run, tracker):
    """Counter of the tracker's TP, FP (dup, loc, bg) and FN (by visibility and height), all sequences."""
    c = collections.Counter()
    for gt, tracks in sequences(run, os.path.join('trackers', tracker, 'data')):
        count_tracker_errors(gt, tracks, c)
    return c


def count_tracker_errors(gt, tracks, c):
    """Adds one sequence's tracker errors to Counter c."""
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
    """(TP, FP) Counters of the saved detections by SCORE_BINS index, all sequences."""
    tp, fp = collections.Counter(), collections.Counter()
    for gt, dets in sequences(run, 'detections'):
        count_score_bins(gt, dets, tp, fp)
    return tp, fp


def count_score_bins(gt, dets, tp, fp):
    """Adds one sequence's detections per score bin to the Counters tp and fp."""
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


def greedy_nms(boxes, threshold):
    """Indices of `boxes` (rows, score in column 6) kept by greedy NMS at IoU >= threshold."""
    order = sorted(range(len(boxes)), key=lambda i: -boxes[i][6])
    keep = []
    for i in order:
        if all(iou(boxes[i], boxes[k]) < threshold for k in keep):
            keep.append(i)
    return keep


def frame_counts(boxes, scored, ignored):
    """(TP, FP) of one frame's boxes: one-to-one matches, and the rest not on an ignored row."""
    mb, _ = match(boxes, scored)
    fp = sum(1 for i, b in enumerate(boxes)
             if i not in mb and not any(iou(b, g) >= 0.5 for g in ignored))
    return len(mb), fp


def score_nms_grid(run, scores, ious):
    """({(score threshold, NMS IoU): (TP, FP)} over scores x ious, number of scored gt rows) of the
    saved detections, all sequences. Keeping boxes above a score after NMS equals NMS after
    keeping them (greedy NMS only lets higher scores suppress), so NMS runs once per IoU."""
    tp, fp = collections.Counter(), collections.Counter()
    n_gt = 0
    for gt, dets in sequences(run, 'detections'):
        for frame in set(gt) | set(dets):
            scored, ignored = split_gt(gt.get(frame, []))
            n_gt += len(scored)
            boxes = [d for d in dets.get(frame, []) if d[6] >= min(scores)]
            for n in ious:
                kept = [boxes[i] for i in greedy_nms(boxes, n)]
                for s in scores:
                    t, f = frame_counts([b for b in kept if b[6] >= s], scored, ignored)
                    tp[(s, n)] += t
                    fp[(s, n)] += f
    return {k: (tp[k], fp[k]) for k in tp}, n_gt


def moda_at(run, score, nms):
    """(MODA, TP, FP, FN) of the saved detections kept above `score` after greedy NMS at `nms`, or
    None when the run has no scored gt row."""
    grid, n_gt = score_nms_grid(run, (score,), (nms,))
    if n_gt == 0:
        return None
    tp, fp = grid[(score, nms)]
    return 1.0 - (fp + n_gt - tp) / n_gt, tp, fp, n_gt - tp


def detection_ceiling(run):
    """The best (MODA, score threshold, NMS IoU, TP, FP, FN) over CEILING_SCORES x CEILING_NMS of
    the saved detections, all sequences; None when the run has no scored gt row."""
    grid, n_gt = score_nms_grid(run, CEILING_SCORES, CEILING_NMS)
    if n_gt == 0:
        return None
    return max((1.0 - (fp + n_gt - tp) / n_gt, k[0], k[1], tp, fp, n_gt - tp)
               for k, (tp, fp) in grid.items())


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--tracker', default='ldtrack')
    parser.add_argument('--ceiling', action='store_true',
                        help='also the detection ceiling of the saved detections (slower)')
    parser.add_argument('runs', nargs='+')
    a = parser.parse_args()
    print('| scenario | TP | FP | FP dup | FP mislocalised | FP background | FN | FN vis<0.4 | '
          'vis 0.4-0.7 | vis>=0.7 | FN h<60 px | h>=60 px |')
    print('|---|' + '---:|' * 11)
    for run in a.runs:
        if not os.path.isdir(os.path.join(run, 'trackers', a.tracker, 'data')):
            print(f'| {os.path.basename(run.rstrip("/"))} | no trackers/{a.tracker} in this run |')
            continue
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

    if not a.ceiling:
        return
    print()
    print('| scenario | GT | ceiling MODA | at score / NMS IoU | TP | FP | FN |')
    print('|---|---:|---:|---|---:|---:|---:|')
    for run in a.runs:
        best = detection_ceiling(run)
        if best is None:
            continue
        moda, score, nms, tp, fp, fn = best
        print(f'| {os.path.basename(run.rstrip("/"))} | {tp + fn} | {moda:.3f} | {score} / {nms} | '
              f'{tp} | {fp} | {fn} |')


if __name__ == '__main__':
    main()
