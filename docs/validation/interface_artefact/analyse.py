#!/usr/bin/python3
"""Interface-artefact metrics of runs made with run.sh (docs/validation/interface_artefact.md).

For each run directory: the depth excess over Ritter (m) at the SPH gauge 2 dx
downstream of x_i, at x_R = x_i + 0.30 and at the dam, as means over time
windows; the SWE discharge 0.1 m upstream of x_i, the SPH discharge at x_i + 2dx
and at x_R, against Ritter's q there; and the coupling ledger.
usage: analyse.py RUN_DIR... [--csv FILE]
"""
import json
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', '..', 'scripts'))
from validation import reference as R  # noqa: E402

D0 = 0.40
WINDOWS = [(1.5, 2.5), (3.5, 4.5), (5.5, 6.5)]


def ritter(x, t):
    h, u = R.stoker_profile(np.asarray(x, float), np.asarray(t, float), D0, 0.0)
    return np.asarray(h, float), np.asarray(u, float)


def read(path):
    with open(path) as f:
        names = f.readline().strip().split(',')
    return names, np.loadtxt(path, delimiter=',', skiprows=1, ndmin=2)


def gauge_positions(run):
    names = pos = None
    for line in open(os.path.join(run, 'run.prm')):
        s = line.split('#')[0].strip()
        if s.startswith('set Names') and names is None:
            names = [n.strip() for n in s.split('=', 1)[1].split(',')]
        if s.startswith('set Positions') and pos is None:
            pos = [float(v) for v in s.split('=', 1)[1].split(',')]
    return dict(zip(names, pos))


def metrics(run):
    pos = gauge_positions(run)
    gn, G = read(os.path.join(run, 'gauges.csv'))
    qn, Q = read(os.path.join(run, 'discharge.csv'))
    t = G[:, 0]
    out = {'run': os.path.basename(run.rstrip('/'))}
    try:
        out['wall_s'] = float(open(os.path.join(run, 'wall_seconds.txt')).read())
    except OSError:
        out['wall_s'] = float('nan')
    for key, g in (('xi', 'Xi2dx'), ('xR', 'Xi30'), ('dam', 'Dam'), ('swe', 'SWEm10')):
        k = gn.index(g)
        hr, _ = ritter(pos[g], t)
        ex = G[:, k] - hr
        for a, b in WINDOWS:
            m = (t >= a) & (t <= b)
            out['dh_%s_%g' % (key, b - 0.5)] = float(ex[m].mean())
    # discharges: mean over the last window, relative to Ritter's q at each station
    a, b = WINDOWS[-1]
    m = (Q[:, 0] >= a) & (Q[:, 0] <= b)
    for key, g in (('swe', 'SWEm10'), ('xi', 'Xi2dx'), ('xR', 'Xi30'), ('dam', 'Dam')):
        k = qn.index(g)
        hr, ur = ritter(pos[g], Q[m, 0])
        out['q_%s' % key] = float(Q[m, k].mean())
        out['q_%s_rel' % key] = float(Q[m, k].mean() / (hr * ur).mean() - 1.0)
    s = json.load(open(os.path.join(run, 'summary.json')))
    c = s['coupling']
    out['exchange_diff_kg'] = c['exchange']['difference']
    out['swe_to_sph_kg'] = c['exchange']['swe_to_sph']
    out['imbalance_rel'] = c['counted_once']['relative_imbalance']
    return out


def main():
    args = sys.argv[1:]
    csv = None
    if '--csv' in args:
        i = args.index('--csv')
        csv = args[i + 1]
        del args[i:i + 2]
    rows = [metrics(r) for r in args]
    cols = ['run', 'wall_s'] + [c for c in rows[0] if c.startswith('dh_')] + \
        ['q_swe_rel', 'q_xi_rel', 'q_xR_rel', 'q_dam_rel', 'exchange_diff_kg', 'imbalance_rel']
    w = max(len(r['run']) for r in rows)
    print('run'.ljust(w), ' '.join(c[:10].rjust(10) for c in cols[1:]))
    for r in rows:
        print(r['run'].ljust(w), ' '.join(('%10.4f' % r[c]) for c in cols[1:]))
    if csv:
        with open(csv, 'w') as f:
            f.write(','.join(cols) + '\n')
            for r in rows:
                f.write(','.join([r['run']] + ['%.6g' % r[c] for c in cols[1:]]) + '\n')


if __name__ == '__main__':
    main()
