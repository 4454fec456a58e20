"""Shear-induced layering in run files: the layer structure factor along gradient and vorticity.

    python validation/layering.py results/runs/case~mono/phi~0.60/seed~1.nc [more run files]

For each stored configuration, S(k) = |sum_i exp(i k y_i)|^2 / N over the box's allowed wave
numbers k = 2 pi n / L_y with wavelength 1.3-2.3 <a> (one layer per particle diameter or a
little less), and the same along z. Randomly placed points give S ~ 1, but a dense liquid
already has S ~ 3 near this wavelength (first peak of its structure factor), and the largest of
a few exponentially distributed values is larger still: over the 87 default-tier runs the
largest post-transient S_y has median 4.1 and reaches 13 in runs without other signs of order.
Found with it (default tier, N = 200, phi = 0.6): the monodisperse run reaches S_y = 20 at
strain 2 (11 at 4; wavelength 1.86), the largest of all runs, while its eta_r (block means)
drops from 400-1200 to about 200 after strain 2: shear-induced layering. See the issue-5 closing
note. Runs written since then carry S_y at every sample (series ``layer_order``, from
polysusp.sim.structure); its post-transient mean is ``layer_order`` in rheology.nc.
"""

from __future__ import annotations

import argparse

import xarray as xr

from polysusp.sim.structure import layer_structure_factor


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", help="run files (results/runs/...nc)")
    args = parser.parse_args(argv)
    for path in args.runs:
        with xr.open_dataset(path) as ds:
            box = (ds.attrs["box_ly"], ds.attrs["box_lz"])
            for k, strain in enumerate(ds["snapshot_strain"].values):
                pos = ds["snapshot_x"].values[k]
                (sy, ly), (sz, lz) = (layer_structure_factor(pos[:, 1], box[0]),
                                      layer_structure_factor(pos[:, 2], box[1]))
                print(f"{path}  strain {strain:5.2f}  S_y {sy:6.1f} (wavelength {ly:.2f})"
                      f"  S_z {sz:6.1f} (wavelength {lz:.2f})")


if __name__ == "__main__":
    main()
