#!/usr/bin/env python3
"""Tests of scenarios/suite/error_taxonomy.py's detection ceiling on hand-made run folders.

Usage: error_taxonomy_test.py SUITE_DIR   (the folder that holds error_taxonomy.py)
"""
import os
import random
import sys
import tempfile
import unittest

sys.path.insert(0, sys.argv.pop(1))
import error_taxonomy as et  # noqa: E402


def write_run(root, sequences):
    """A run folder: sequences maps a name to (gt rows, detection rows), each a list of tuples
    (frame, id, left, top, width, height, conf or score[, class, visibility])."""
    for name, (gt, dets) in sequences.items():
        os.makedirs(os.path.join(root, 'gt', name, 'gt'), exist_ok=True)
        os.makedirs(os.path.join(root, 'detections'), exist_ok=True)
        with open(os.path.join(root, 'gt', name, 'gt', 'gt.txt'), 'w') as f:
            for r in gt:
                f.write(','.join(str(x) for x in r) + '\n')
        with open(os.path.join(root, 'detections', name + '.txt'), 'w') as f:
            for r in dets:
                f.write(','.join(str(x) for x in r) + ',-1,-1,-1\n')


def person(frame, pid, left, top, cls=1, vis=1.0):
    return (frame, pid, left, top, 20, 60, 1, cls, vis)


def det(frame, left, top, score, width=20, height=60):
    return (frame, -1, left, top, width, height, score)


class DetectionCeiling(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def test_best_threshold_and_nms_keep_both_people_and_drop_the_rest(self):
        # person 1 at 0.9 with a duplicate at 0.8 (IoU ~0.71 with it), person 2 at 0.3, background at 0.2
        write_run(self.tmp.name, {'s': (
            [person(1, 1, 100, 100), person(1, 2, 300, 100)],
            [det(1, 100, 100, 0.9), det(1, 104, 100, 0.8), det(1, 300, 100, 0.3),
             det(1, 500, 300, 0.2)])})
        moda, score, nms, tp, fp, fn = et.detection_ceiling(self.tmp.name)
        self.assertEqual((moda, tp, fp, fn), (1.0, 2, 0, 0))
        self.assertGreater(score, 0.2)
        self.assertLessEqual(score, 0.3)
        self.assertLessEqual(nms, 0.7)

    def test_a_person_only_found_with_the_background_costs_the_trade(self):
        # person 2's box scores below the background box: keeping it costs one FP
        write_run(self.tmp.name, {'s': (
            [person(1, 1, 100, 100), person(1, 2, 300, 100)],
            [det(1, 100, 100, 0.9), det(1, 500, 300, 0.5), det(1, 300, 100, 0.3)])})
        moda, _, _, tp, fp, fn = et.detection_ceiling(self.tmp.name)
        self.assertAlmostEqual(moda, 0.5)  # either 1 TP + 1 FN or 2 TP + 1 FP
        self.assertEqual(tp + fn, 2)

    def test_moda_at_one_point_keeps_the_duplicate_that_a_loose_nms_lets_through(self):
        write_run(self.tmp.name, {'s': (
            [person(1, 1, 100, 100), person(1, 2, 300, 100)],
            [det(1, 100, 100, 0.9), det(1, 104, 100, 0.8), det(1, 300, 100, 0.3)])})
        self.assertEqual(et.moda_at(self.tmp.name, 0.35, 0.7), (0.0, 1, 1, 1))
        self.assertEqual(et.moda_at(self.tmp.name, 0.25, 0.5), (1.0, 2, 0, 0))

    def test_a_box_on_an_ignored_row_is_no_false_positive(self):
        write_run(self.tmp.name, {'s': (
            [person(1, 1, 100, 100), person(1, 2, 300, 100, cls=8)],
            [det(1, 100, 100, 0.9), det(1, 300, 100, 0.95)])})
        moda, _, _, tp, fp, fn = et.detection_ceiling(self.tmp.name)
        self.assertEqual((moda, tp, fp, fn), (1.0, 1, 0, 0))

    def test_sequences_are_summed(self):
        write_run(self.tmp.name, {
            'a': ([person(1, 1, 100, 100)], [det(1, 100, 100, 0.9)]),
            'b': ([person(1, 1, 100, 100), person(2, 1, 100, 100)], [det(2, 100, 100, 0.9)])})
        moda, _, _, tp, fp, fn = et.detection_ceiling(self.tmp.name)
        self.assertEqual((tp, fp, fn), (2, 0, 1))
        self.assertAlmostEqual(moda, 2 / 3)

    def test_nms_once_then_threshold_equals_threshold_then_nms(self):
        rng = random.Random(7)
        gt, dets = [], []
        for frame in range(1, 30):
            for pid in range(6):
                gt.append(person(frame, pid, rng.randint(0, 300), rng.randint(0, 200)))
            for _ in range(25):
                dets.append(det(frame, rng.randint(0, 300), rng.randint(0, 200),
                                round(rng.random(), 3), rng.randint(10, 30), rng.randint(40, 80)))
        write_run(self.tmp.name, {'s': (gt, dets)})
        got = et.detection_ceiling(self.tmp.name)
        g = et.load_rows(os.path.join(self.tmp.name, 'gt', 's', 'gt', 'gt.txt'))
        d = et.load_rows(os.path.join(self.tmp.name, 'detections', 's.txt'))
        best = None
        for s in et.CEILING_SCORES:
            for n in et.CEILING_NMS:
                tp = fp = n_gt = 0
                for frame in set(g) | set(d):
                    scored, ignored = et.split_gt(g.get(frame, []))
                    n_gt += len(scored)
                    kept = [b for b in d.get(frame, []) if b[6] >= s]
                    kept = [kept[i] for i in et.greedy_nms(kept, n)]
                    t, f = et.frame_counts(kept, scored, ignored)
                    tp += t
                    fp += f
                cand = (1.0 - (fp + n_gt - tp) / n_gt, s, n, tp, fp, n_gt - tp)
                best = cand if best is None or cand > best else best
        self.assertEqual(got, best)

    def test_a_folder_without_ground_truth_is_refused_by_name(self):
        with self.assertRaises(SystemExit) as e:
            et.detection_ceiling(self.tmp.name)
        self.assertIn(self.tmp.name, str(e.exception))


if __name__ == '__main__':
    unittest.main()
