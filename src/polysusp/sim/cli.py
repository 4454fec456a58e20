"""``polysusp simulate``: one LF-DEM run from the command line (option names are used by scripts).

Radii from exactly one of ``--radii FILE`` (psd-stage netCDF with a ``radius`` variable, or a
text file with one radius per line), ``--bidisperse DELTA ZETA`` (mean radius 1) or ``--mono``
(a = 1), with ``--n`` and ``--phi``; or a given configuration ``--init-config FILE`` (LF_DEM
text format, whose radii and box take the place of the radius options, --n and --phi).
Writes the run file ``-o FILE.nc`` (see :mod:`polysusp.sim.run`). Exit 2 on bad options,
3 on a numerical failure (no run file then).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from ..errors import UserError
from ..psd.moments import solid_volume
from . import spec as spec_rules
from .params import LUBRICATION_MODELS, ROT_STRESSLETS, SOLVERS, SPRINGS, ModelParams
from .run import RunSpec
from .spec import field_default

#: the ModelParams fields set by options of the same name (``--disp-max`` -> disp_max)
MODEL_OPTIONS = ("mu", "kn", "kt", "tc", "disp_max", "step_kn", "sd_coeff", "lubrication",
                 "rot_stresslet", "solver", "springs", "solver_tol")
#: strain discarded by default (Pednekar et al. 2018 discard 2 strain units)
DEFAULT_TRANSIENT = spec_rules.DEFAULT_TRANSIENT


def register(subparsers) -> None:
    """Add the ``simulate`` sub-command."""
    p = subparsers.add_parser(
        "simulate", help="run one LF-DEM simulation and write its run file (netCDF)",
        description="Shear a suspension of rigid spheres (lubrication + frictional contacts, "
                    "Lees-Edwards cell) and write time series, per-particle stresses and pair "
                    "histograms to a netCDF run file.")
    src = p.add_argument_group("radii and configuration (give exactly one radius source, or --init-config)")
    src.add_argument("--radii", metavar="FILE",
                     help="radius set: psd-stage netCDF (variable 'radius') or text, one radius per line")
    src.add_argument("--bidisperse", nargs=2, type=float, metavar=("DELTA", "ZETA"),
                     help="bidisperse radii: size ratio a_l/a_s and large-particle volume fraction "
                          "phi_l/phi (mean radius 1)")
    src.add_argument("--mono", action="store_true", help="monodisperse, radius 1")
    src.add_argument("--n", type=int, help="number of particles (with --bidisperse / --mono)")
    src.add_argument("--phi", type=float, help="volume fraction, in (0, 0.74)")
    src.add_argument("--init-config", metavar="FILE",
                     help="start from this LF_DEM configuration file (its radii and box replace "
                          "the radius options, --n and --phi)")
    src.add_argument("--seed", type=int, default=field_default(RunSpec, "seed"),
                     help="seed of the random initial configuration (%(default)s)")

    run = p.add_argument_group("run")
    run.add_argument("--strain", type=float, required=True,
                     help="run length in strain units; 0 computes only the stress of the initial "
                          "configuration")
    run.add_argument("--transient", type=float, default=None,
                     help="strain discarded from the per-particle and pair averages and used for "
                          f"kn tuning; must be < --strain (default {DEFAULT_TRANSIENT:g}, or half "
                          f"the run if --strain <= {DEFAULT_TRANSIENT:g})")
    run.add_argument("--target-error", type=float, metavar="REL",
                     help="stop once the relative standard error of the mean eta_r "
                          "(polysusp.stats) is <= REL (e.g. 0.05) with a decidable error, "
                          "checked every 0.5 strain after --strain, which becomes the least "
                          "run length; needs --max-strain")
    run.add_argument("--max-strain", type=float, metavar="S",
                     help="with --target-error: the longest the run may go [strain]")
    run.add_argument("--sample-interval", type=float,
                     default=field_default(RunSpec, "sample_interval"),
                     help="strain between samples (%(default)s)")
    run.add_argument("--snapshots", type=int, default=field_default(RunSpec, "snapshots"),
                     help="number of configuration snapshots stored in the run file (%(default)s)")
    run.add_argument("--threads", type=int, default=1,
                     help="numba threads for this run (default 1: campaigns run one job per "
                          "core; > 1 uses the parallel solver)")
    run.add_argument("--no-progress", action="store_true", help="no progress bar or log lines")

    mod = p.add_argument_group("model (docs/model.md; units 6 pi eta0 a gammadot)")
    mod.add_argument("--mu", type=float, default=field_default(ModelParams, "mu"),
                     help="friction coefficient (%(default)s)")
    mod.add_argument("--kn", type=float,
                     help="normal spring constant (default: polysusp.sim.stiffness.initial_stiffness"
                          "(phi), then raised during the transient until max overlaps < "
                          f"{field_default(RunSpec, 'overlap_target'):g} of the mean radius)")
    mod.add_argument("--no-kn-tune", action="store_true",
                     help="keep the default kn fixed (no tuning during the transient)")
    mod.add_argument("--kt", type=float, help="tangential spring constant (default kn/2)")
    mod.add_argument("--tc", type=float, default=field_default(ModelParams, "tc"),
                     help="normal contact relaxation time in strain (%(default)s; <= 0: "
                          "lubrication at contact)")
    mod.add_argument("--disp-max", type=float, default=field_default(ModelParams, "disp_max"),
                     help="largest non-affine displacement per step, in a_ref, at kn up to "
                          "--step-kn (%(default)s)")
    mod.add_argument("--step-kn", type=float, default=field_default(ModelParams, "step_kn"),
                     help="stiffness above which the step shrinks as step-kn / (kn g), g the "
                          "radii's pair rate factor (1 for equal spheres), keeping the stiff "
                          "springs resolved (%(default)s; inf: LF_DEM's fixed bound)")
    mod.add_argument("--springs", choices=SPRINGS, default=field_default(ModelParams, "springs"),
                     help="tangential springs of sticking contacts: linearly implicit over "
                          "the step bound (stable at --disp-max 0.002), explicit in the "
                          "predictor-corrector as in LF_DEM (with --disp-max 0.001 --solver-tol "
                          "1e-6), or implicit over half the step (docs/simulator.md) "
                          "(%(default)s)")
    mod.add_argument("--sd-coeff", type=float, default=field_default(ModelParams, "sd_coeff"),
                     help="one-body Stokes drag factor (%(default)s)")
    mod.add_argument("--lubrication", choices=LUBRICATION_MODELS,
                     default=field_default(ModelParams, "lubrication"),
                     help="lubrication model (%(default)s)")
    mod.add_argument("--rot-stresslet", choices=ROT_STRESSLETS,
                     default=field_default(ModelParams, "rot_stresslet"),
                     help="rotational stresslet: LF_DEM's Y^M or Jeffrey's Y^H (%(default)s)")
    mod.add_argument("--solver", choices=SOLVERS, default=field_default(ModelParams, "solver"),
                     help="linear solver: block-Jacobi or D-ILU preconditioned CG, or sparse "
                          "LU (%(default)s)")
    mod.add_argument("--solver-tol", type=float,
                     default=field_default(ModelParams, "solver_tol"),
                     help="relative residual of the CG solves in the time steps; stress "
                          "samples are solved to 1e-10 (%(default)s)")

    out = p.add_argument_group("output and restarts")
    out.add_argument("-o", "--output", required=True, metavar="FILE.nc", help="run file to write")
    out.add_argument("--write-config", metavar="FILE",
                     help="also write the final configuration in LF_DEM format")
    out.add_argument("--checkpoint", metavar="FILE", help="checkpoint file (default <output>.ckpt)")
    out.add_argument("--checkpoint-every", type=float,
                     default=field_default(RunSpec, "checkpoint_every"), metavar="SECONDS",
                     help="wall seconds between checkpoints (%(default)s)")
    out.add_argument("--resume", action="store_true",
                     help="continue from the checkpoint if a valid one exists")
    out.add_argument("--keep-checkpoint", action="store_true",
                     help="keep a final checkpoint after success (a resume then rewrites a "
                          "lost run file without stepping)")
    p.set_defaults(func=main)


def _radius_set(args) -> tuple[np.ndarray, float, dict]:
    """(radii, phi, metadata) from the radius options."""
    sources = [name for name, given in (("--radii", args.radii is not None),
                                        ("--bidisperse", args.bidisperse is not None),
                                        ("--mono", args.mono)) if given]
    if len(sources) != 1:
        raise UserError("give exactly one of --radii FILE, --bidisperse DELTA ZETA, --mono, or "
                        f"--init-config FILE (got {', '.join(sources) or 'none'}).")
    if args.phi is None:
        raise UserError("--phi is required (volume fraction, e.g. --phi 0.55).")
    if args.n is not None and args.n < 2:
        raise UserError(f"--n must be at least 2 (got {args.n}).")
    meta: dict = {}
    if args.radii is not None:
        from .io import read_radius_file

        a = read_radius_file(args.radii)
        if args.n is not None and args.n != a.size:
            raise UserError(f"--n {args.n} disagrees with the {a.size} radii in {args.radii}; "
                            f"drop --n or use a matching radius file.")
        meta.update(radius_source=f"file:{Path(args.radii).name}", family="file")
    else:
        if args.n is None:
            raise UserError(f"--n is required with {sources[0]} (number of particles).")
        if args.mono:
            a = np.ones(args.n)
            meta.update(radius_source="mono", family="mono")
        else:
            from ..psd import bidisperse_radii

            delta, zeta = args.bidisperse
            a, zeta_real = bidisperse_radii(delta, zeta, args.n)
            meta.update(radius_source="bidisperse", family="bidisperse", delta=float(delta),
                        zeta=float(zeta), zeta_realised=float(zeta_real))
    return np.asarray(a, dtype=np.float64), float(args.phi), meta


def _init_config(args):
    """(radii, phi, x, box, strain0, metadata) from --init-config."""
    path = Path(args.init_config)
    if not path.is_file():
        raise UserError(f"configuration file {path} does not exist.")
    from . import io as sim_io
    conf = sim_io.read_lfdem_config(path)
    x, a, box = conf["x"], conf["a"], conf["box"]
    phi = float(solid_volume(np.asarray(a, dtype=float)) / np.prod(box))
    ignored = [o for o, g in (("--radii", args.radii), ("--bidisperse", args.bidisperse),
                              ("--mono", args.mono or None), ("--n", args.n),
                              ("--phi", args.phi)) if g is not None]
    if ignored:
        print(f"simulate: {', '.join(ignored)} ignored: radii and box come from {path.name}",
              file=sys.stderr)
    meta = {"radius_source": f"config:{path.name}", "family": "config",
            "init_config": path.name}
    box = tuple(float(b) for b in box)
    strain0 = (float(conf.get("disp", 0.0)) % box[0]) / box[1]  # LE offset = strain0 * Ly
    return np.asarray(a, dtype=np.float64), phi, np.asarray(x, dtype=np.float64), box, strain0, meta


def build_spec(args):
    """RunSpec from parsed options (raises UserError on bad options); the rules (kn, transient)
    are :func:`polysusp.sim.spec.run_spec`'s, shared with :func:`polysusp.simulate`."""
    x = box = None
    strain0 = 0.0
    if args.init_config:
        a, phi, x, box, strain0, meta = _init_config(args)
    else:
        a, phi, meta = _radius_set(args)
    return spec_rules.run_spec(
        a, phi, args.strain, model={k: getattr(args, k) for k in MODEL_OPTIONS},
        tune_kn=not args.no_kn_tune, transient=args.transient, metadata=meta, seed=args.seed,
        sample_interval=args.sample_interval, x=x, box=box, snapshots=args.snapshots,
        checkpoint_every=args.checkpoint_every, write_config=args.write_config,
        strain0=strain0, target_error=args.target_error, max_strain=args.max_strain)


def main(args: argparse.Namespace) -> int:
    """Entry point of ``polysusp simulate``."""
    from .run import run_simulation
    from .threads import thread_count

    thread_count(args.threads)  # fail before reading inputs; the engine sets the count
    spec = build_spec(args)
    out = Path(args.output)
    if out.suffix != ".nc":
        raise UserError(f"-o/--output must end in .nc (got {out}).")
    path = run_simulation(spec, out, checkpoint_path=args.checkpoint, resume=args.resume,
                          keep_checkpoint=args.keep_checkpoint, threads=args.threads,
                          progress=not args.no_progress)
    print(f"simulate: wrote {path}", file=sys.stderr)
    return 0
