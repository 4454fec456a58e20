"""Progress report of a run: a tqdm bar on a terminal, sparse log lines otherwise.

``Progress(total_strain, start_strain=0, enabled=True, stream=sys.stderr, every=0.05)``;
``update(strain, eta_r, n_steps)`` after each step; ``close()`` at the end.
On a TTY the bar shows the strain reached, the latest eta_r, steps per second and the time
left (tqdm's estimate). When ``stream`` is not a TTY one line is printed each time another
``every`` fraction (5 %) of the run is done, so batch logs stay short.
"""

from __future__ import annotations

import math
import os
import sys
import time


def _fmt_seconds(s: float) -> str:
    if math.isnan(s) or math.isinf(s):
        return "?"
    s = round(s)
    h, rem = divmod(s, 3600)
    m, sec = divmod(rem, 60)
    return f"{h:d}:{m:02d}:{sec:02d}" if h else f"{m:d}:{sec:02d}"


class Progress:
    """Report the advance of a run in strain (see module docstring)."""

    def __init__(self, total_strain: float, start_strain: float = 0.0, enabled: bool = True,
                 stream=None, every: float = 0.05, label: str = "simulate"):
        self.total = float(total_strain)
        self.stream = stream if stream is not None else sys.stderr
        self.enabled = bool(enabled) and self.total > 0
        self.every = float(every)
        self.label = label
        self._t0 = time.monotonic()
        self._s0 = float(start_strain)
        self._steps0 = None
        self._next_mark = None
        self._bar = None
        if not self.enabled:
            return
        isatty = getattr(self.stream, "isatty", lambda: False)()
        if isatty:
            from tqdm import tqdm

            try:  # a pseudo-terminal may report 0 columns; tqdm then draws nothing
                cols = os.get_terminal_size(self.stream.fileno()).columns
            except (OSError, AttributeError, ValueError):
                cols = 0
            self._bar = tqdm(total=self.total, initial=self._s0, unit="strain", file=self.stream,
                             desc=label, dynamic_ncols=cols > 0, ncols=None if cols > 0 else 100,
                             mininterval=0.5,
                             bar_format="{desc}: {percentage:3.0f}%|{bar}| strain {n:.3f}/{total:g}"
                                        " [{elapsed}<{remaining}{postfix}]")
        else:
            done = self._s0 / self.total
            self._next_mark = (int(done / self.every + 1e-9) + 1) * self.every

    def update(self, strain: float, eta_r: float, n_steps: int):
        """Report the current strain, latest eta_r and the engine's step counter."""
        if not self.enabled:
            return
        if self._steps0 is None:
            self._steps0 = int(n_steps)
        elapsed = time.monotonic() - self._t0
        rate = (int(n_steps) - self._steps0) / elapsed if elapsed > 0 else 0.0
        if self._bar is not None:
            self._bar.set_postfix_str(f"eta_r={eta_r:.4g}, {rate:.1f} steps/s", refresh=False)
            self._bar.update(min(float(strain), self.total) - self._bar.n)  # throttled redraw
            return
        frac = float(strain) / self.total
        if frac + 1e-9 >= self._next_mark:
            speed = (float(strain) - self._s0) / elapsed if elapsed > 0 else 0.0
            left = (self.total - float(strain)) / speed if speed > 0 else float("inf")
            print(f"{self.label}: {100 * frac:5.1f}%  strain {strain:.4g}/{self.total:g}  "
                  f"eta_r {eta_r:.5g}  {rate:.1f} steps/s  elapsed {_fmt_seconds(elapsed)}  "
                  f"left {_fmt_seconds(left)}", file=self.stream, flush=True)
            while self._next_mark <= frac + 1e-9:
                self._next_mark += self.every

    def close(self):
        """Finish the bar (no-op for log output)."""
        if self._bar is not None:
            self._bar.refresh()
            self._bar.close()
            self._bar = None
