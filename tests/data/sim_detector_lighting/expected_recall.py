#!/usr/bin/env python3
"""Expected sim-detector recall (the mean detection probability over class-1 gt rows) in the dark
frames (1-120) and the lit frames (151-240, after the auto-exposure settled) of a dataset written by
`ldtrack generate` from office_dark_ae.yaml / office_dark_no_ae.yaml, for the image model of
tracker/detection/sim_detector.h (defaults copied here: keep them in step) and, for comparison, the
old frame-lighting model. Usage: expected_recall.py DATASET_DIR [c_mid=7 c_scale=1 snr_mid=1.5 ...]"""
import csv, math, sys, glob, os, statistics as st

def S(x): return 1/(1+math.exp(-max(-60,min(60,x))))

P = dict(p_max=0.98, vis_mid=0.2, vis_scale=0.04, h_mid=25, h_scale=5, l_mid=0.2, l_scale=0.04,
         c_mid=7.0, c_scale=1.0, snr_mid=1.5, snr_scale=0.3, floor=0.5)
for a in sys.argv[2:]:
    k, v = a.split('='); P[k] = float(v)

def p_new(r):
    c, n = r['contrast'], r['noise']
    I = S((c-P['c_mid'])/P['c_scale'])*S((c/max(n,P['floor'])-P['snr_mid'])/P['snr_scale'])
    return P['p_max']*S((r['vis']-P['vis_mid'])/P['vis_scale'])*S((r['h']-P['h_mid'])/P['h_scale'])*I, I
def p_old(r):
    return P['p_max']*S((r['vis']-P['vis_mid'])/P['vis_scale'])*S((r['h']-P['h_mid'])/P['h_scale'])*S((r['light']-P['l_mid'])/P['l_scale'])

root = sys.argv[1]
rows = []
for seq in sorted(glob.glob(os.path.join(root, '*', 'gt', 'gt.txt'))):
    d = os.path.dirname(seq)
    gt = {}
    for l in open(seq):
        f = l.strip().split(',')
        if len(f) < 9: continue
        gt[(int(f[0]), int(f[1]))] = (float(f[5]), int(f[7]), float(f[8]))
    for r in csv.DictReader(open(os.path.join(d, 'extra.csv'))):
        k = (int(r['frame']), int(r['id']))
        h, cls, vis = gt[k]
        rows.append(dict(seq=os.path.basename(os.path.dirname(d)), frame=k[0], h=h, cls=cls, vis=vis,
                         light=float(r['lighting']), lum=float(r['luminance']), bg=float(r['background_luminance']),
                         contrast=float(r['contrast']), noise=float(r['noise'])))

def summary(name, sel):
    sel = [r for r in sel if r['cls'] == 1]
    if not sel: print(name, 'none'); return
    pn = [p_new(r)[0] for r in sel]; po = [p_old(r) for r in sel]
    good = [r for r in sel if r['vis'] > 0.9 and r['h'] > 80]
    print(f"{name}: n={len(sel)} recall_new={st.mean(pn):.3f} recall_old={st.mean(po):.3f} "
          f"light={st.mean(r['light'] for r in sel):.3f}")
    for key in ('lum', 'bg', 'contrast', 'noise'):
        v = sorted(r[key] for r in sel)
        print(f"   {key:8s} p5={v[len(v)//20]:.1f} p25={v[len(v)//4]:.1f} med={v[len(v)//2]:.1f} p75={v[3*len(v)//4]:.1f}")
    snr = sorted(r['contrast']/max(r['noise'], P['floor']) for r in sel)
    print(f"   snr      p5={snr[len(snr)//20]:.2f} p25={snr[len(snr)//4]:.2f} med={snr[len(snr)//2]:.2f}")
    if good:
        print(f"   well-visible tall (vis>0.9,h>80): n={len(good)} mean p_new={st.mean(p_new(r)[0] for r in good):.3f} "
              f"min I={min(p_new(r)[1] for r in good):.3f} mean I={st.mean(p_new(r)[1] for r in good):.4f}")

lo, hi = 120, 150  # step at 4 s = frame 121; AE settles within ~1 s
summary('dark frames (1-120)', [r for r in rows if r['frame'] <= lo])
summary('lit frames (151-240)', [r for r in rows if r['frame'] > hi])
