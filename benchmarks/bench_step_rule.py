"""What limits the time step in dense frictional flow, and what a gap-based rule would cost.

Shears a bidisperse 1:1.4 suspension (N, phi = 0.55, mu = 0.2, kn = 2000) to strain 0.5,
then for ``--steps`` steps records V_max (largest non-affine speed), the largest contact
sliding speed, and the step a gap-relative rule would allow (relative normal speed of every
lubricated/contact pair at most ``c`` of (|h| + roughness abar) per step).
Usage: python benchmarks/bench_step_rule.py [--n 500] [--steps 200] [--c 0.1,0.2]
"""

from __future__ import annotations

import argparse

import numpy as np

from polysusp.psd import bidisperse_radii
from polysusp.sim.engine import Engine
from polysusp.sim.initial import random_configuration
from polysusp.sim.params import LFDEM_SCHEME, ModelParams


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--n", type=int, default=500)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--c", default="0.1,0.2")
    args = ap.parse_args()
    p = ModelParams(mu=0.2, kn=2000.0, kt=1000.0, **LFDEM_SCHEME)
    a, _ = bidisperse_radii(1.4, 0.5, args.n)
    x, box = random_configuration(a, 0.55, 1)
    e = Engine(x, a, box, p)
    while e.strain < 0.5:
        e.step()
    vmax, vslip, gap_rate = [], [], []
    for _ in range(args.steps):
        V, _ = e._solve()
        vmax.append(np.sqrt((V**2).sum(axis=1)).max())
        vslip.append(e.state.vslip_max)
        act = e.pairs.kind > 0
        dv = V[e.state.pj[act]] - V[e.state.pi[act]]
        dv[:, 0] += e.pairs.dvec[act, 1]
        vn = np.abs((dv * e.pairs.nvec[act]).sum(axis=1))
        abar = 0.5 * (e.a[e.state.pi[act]] + e.a[e.state.pj[act]])
        gap_rate.append((vn / (np.abs(e.pairs.gap[act]) + p.roughness * abar)).max())
        e.step()
    vmax, vslip, gap_rate = map(np.asarray, (vmax, vslip, gap_rate))
    dt_lfdem = p.disp_max / np.maximum(vmax, vslip)
    print(f"N={args.n}: mean V_max={vmax.mean():.2f}, mean sliding speed={vslip.mean():.2f}, "
          f"sliding speed limits dt in {100 * (vslip > vmax).mean():.0f}% of steps")
    print(f"LF_DEM rule: mean dt={dt_lfdem.mean():.3e} -> {1 / dt_lfdem.mean():.0f} steps/strain")
    for c in (float(v) for v in args.c.split(",")):
        dt = c / gap_rate
        print(f"gap rule c={c}: mean dt={dt.mean():.3e} -> {1 / dt.mean():.0f} steps/strain")


if __name__ == "__main__":
    main()
