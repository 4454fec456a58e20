"""Pair distribution g_ij(x, y) in the flow-gradient plane from accumulated run-file histograms.

A run file (written with :class:`polysusp.sim.pairhist.PairHistogram`) holds ``pair_hist``
(pair, hx, hy): counts of ordered pairs (reference of the first species, partner of the
second) whose separation falls in cell (hx, hy) with |dz| < a_unit, summed over the
post-transient samples; and ``pair_norm`` (pair): the ideal-gas expectation of one cell's
count summed over the same samples (N_ref * partner density * cell area * slab thickness).
Both add over runs, so for one case

    g(x, y) = sum_runs pair_hist / sum_runs pair_norm,

which is 1 for an uncorrelated system. Pairs ``ss`` small-small, ``ls`` large reference -
small partner, ``ll`` large-large. Cell centres ``hx``, ``hy`` are in units of ``a_unit``, the
small-particle radius (Pednekar et al. 2018, pair-distribution figure).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from ..errors import UserError


def accumulate(runs: list[xr.Dataset]) -> tuple[np.ndarray, np.ndarray, xr.Dataset]:
    """Sum ``pair_hist`` and ``pair_norm`` over runs of one case (identical cells required)."""
    if not runs:
        raise UserError("no run files to accumulate pair histograms from")
    ref = runs[0]
    if "pair_hist" not in ref or "pair_norm" not in ref:
        raise UserError("run file has no pair_hist/pair_norm; rerun polysusp simulate with pair "
                        "histograms enabled")
    hist = np.zeros(ref["pair_hist"].shape)
    norm = np.zeros(ref["pair_norm"].shape)
    for ds in runs:
        if ds["pair_hist"].shape != ref["pair_hist"].shape or not np.allclose(
            ds["hx"].values, ref["hx"].values
        ):
            raise UserError("pair histograms of one case have different cells; rerun with "
                            "identical pair-histogram settings")
        hist += ds["pair_hist"].values
        norm += ds["pair_norm"].values
    return hist, norm, ref


def pair_g(runs: list[xr.Dataset]) -> xr.DataArray:
    """g(pair, x, y) of one case from one or more runs; x, y in small-particle radii.

    Pair types with zero normalisation (no partners) are NaN.
    """
    hist, norm, ref = accumulate(runs)
    with np.errstate(invalid="ignore", divide="ignore"):
        g = np.where(norm[:, None, None] > 0, hist / np.where(norm > 0, norm, 1.0)[:, None, None],
                     np.nan)
    pairs = [str(p) for p in ref["pair"].values]
    return xr.DataArray(
        g,
        dims=("pair", "x", "y"),
        coords={"pair": pairs, "x": ref["hx"].values, "y": ref["hy"].values},
        attrs={"units": "1", "long_name": "pair distribution g_ij(x, y), slab |z| < a_s"},
    )
