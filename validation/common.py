"""Shared helpers of the validation scripts: sampled runs and block averages."""

from __future__ import annotations

import numpy as np


def shear(eng, strain: float) -> None:
    """Advance ``eng`` by ``strain``, landing on it exactly, without samples."""
    target = eng.strain + strain
    while eng.strain < target - 1e-12:
        eng.step(max_dt=target - eng.strain)


def sampled_run(eng, strain: float, fields: tuple[str, ...], interval: float = 0.01) -> np.ndarray:
    """Advance ``eng`` to ``strain``, sampling every ``interval``; rows (strain, *fields)."""
    rows, nxt = [], eng.strain
    while True:
        if eng.strain >= nxt - 1e-12:
            s = eng.sample()
            rows.append((s.strain, *(getattr(s, f) for f in fields)))
            nxt += interval
        if eng.strain >= strain - 1e-12:
            break
        eng.step(max_dt=nxt - eng.strain)
    return np.array(rows)


def block_means(strain, values, start, block=1.0) -> np.ndarray:
    """Means of ``values`` (samples along axis 0, any trailing shape) over consecutive blocks
    of ``block`` strain from ``start``; blocks without samples are skipped."""
    keep = strain >= start
    s, v = strain[keep], values[keep]
    edges = np.arange(start, s.max() + 1e-12, block)
    return np.asarray([v[(s >= lo) & (s < lo + block)].mean(axis=0) for lo in edges
                       if ((s >= lo) & (s < lo + block)).sum()])


def block_mean(strain, values, start, block=1.0):
    """Mean over strain >= start and the standard error from block means (blocks of ``block``)."""
    means = block_means(strain, values, start, block)
    err = means.std(ddof=1) / np.sqrt(len(means)) if len(means) > 1 else np.nan
    return values[strain >= start].mean(), err, len(means)
