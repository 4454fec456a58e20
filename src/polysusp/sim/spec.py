"""The one place a :class:`~polysusp.sim.run.RunSpec` is built from user-level settings.

``polysusp simulate`` (:func:`polysusp.sim.cli.build_spec`) and the Python interface
(:func:`polysusp.simulate`) both call :func:`run_spec`, so the production rules are the same
for both:

* the contact stiffness: ``kn`` not given -> :func:`polysusp.sim.stiffness.initial_stiffness`
  (phi), raised during the transient by the tuner (unless ``tune_kn=False`` or strain 0);
  recorded as the run attribute ``kn_rule``;
* the transient: ``transient=None`` -> :data:`DEFAULT_TRANSIENT` (2 strain units, as
  Pednekar et al. 2018 discard), or half the run when the run is not longer than that (with a
  note on stderr);
* the model: ``model`` holds :class:`polysusp.sim.params.ModelParams` fields; an unknown name
  is a one-line :class:`~polysusp.errors.UserError` listing the valid ones.

Units: lengths in a_ref, strain dimensionless, kn/kt in 6 pi eta0 a_ref gammadot.
"""

from __future__ import annotations

import dataclasses
import sys

import numpy as np

from ..errors import UserError
from .params import ModelParams
from .run import RunSpec


def field_default(cls, name: str):
    """Default of dataclass field ``name`` of ``cls`` (the one place each default is set)."""
    for f in dataclasses.fields(cls):
        if f.name == name:
            if f.default is dataclasses.MISSING:
                raise KeyError(f"{cls.__name__}.{name} has no default")
            return f.default
    raise KeyError(f"{cls.__name__} has no field {name!r}")


#: strain discarded by default (RunSpec.transient: Pednekar et al. 2018 discard 2 strain units)
DEFAULT_TRANSIENT = field_default(RunSpec, "transient")

#: ModelParams fields a caller may set (``extra`` is internal)
MODEL_FIELDS = tuple(f.name for f in dataclasses.fields(ModelParams) if f.name != "extra")


def model_params(phi: float, strain: float, model: dict | None = None, tune_kn: bool = True
                 ) -> tuple[ModelParams, bool, str]:
    """(ModelParams, whether kn is tuned, kn rule) from the fields ``model`` (``kn`` None or
    absent: the production rule of the module docstring)."""
    from .stiffness import initial_stiffness

    model = dict(model or {})
    unknown = sorted(set(model) - set(MODEL_FIELDS))
    if unknown:
        raise UserError(f"unknown model parameter {', '.join(map(repr, unknown))}; valid ones: "
                        f"{', '.join(MODEL_FIELDS)}")
    kn = model.pop("kn", None)
    tune = kn is None and bool(tune_kn) and strain > 0
    if kn is None:
        kn = initial_stiffness(phi)
        rule = "sim.stiffness.initial_stiffness(phi)" + (
            " + StiffnessTuner during the transient" if tune else "")
    else:
        rule = "given"
    return ModelParams(kn=kn, **model), tune, rule


def default_transient(strain: float, transient: float | None, note=None) -> float:
    """``transient`` or, if None, the default rule of the module docstring; ``note`` (a
    callable taking one line, default: print to stderr) hears about a shortened transient."""
    if transient is not None:
        return transient
    if strain > DEFAULT_TRANSIENT:
        return DEFAULT_TRANSIENT
    transient = 0.5 * strain
    if strain > 0:
        (note or _stderr)(f"simulate: short run: transient set to {transient:g} "
                          "(half the run)")
    return transient


def _stderr(line: str) -> None:
    print(line, file=sys.stderr)


def run_spec(a, phi: float, strain: float, *, model: dict | None = None, tune_kn: bool = True,
             transient: float | None = None, metadata: dict | None = None, note=None,
             **run_options) -> RunSpec:
    """The RunSpec of a run of radii ``a`` [a_ref] at volume fraction ``phi`` for ``strain``.

    ``model``: ModelParams fields (``kn`` absent or None: initial_stiffness(phi) and, with
    ``tune_kn``, tuning during the transient); ``transient`` [strain] (None: the default
    rule); ``metadata``: extra run attributes (``kn_rule`` is added); ``note``: where the
    short-run note goes (default stderr); ``run_options``: the other RunSpec fields (seed,
    sample_interval, x, box, strain0, snapshots, target_error, max_strain,
    checkpoint_every, write_config, ...). Bad settings raise UserError.
    """
    phi = float(phi)
    if not (0.0 < phi < 0.74):
        raise UserError(f"phi must lie in (0, 0.74) (got {phi:g}).")
    strain = float(strain)
    params, tune, rule = model_params(phi, strain, model, tune_kn)
    meta = dict(metadata or {})
    meta["kn_rule"] = rule
    return RunSpec(a=np.asarray(a, dtype=np.float64), phi=phi, strain=strain, params=params,
                   transient=default_transient(strain, transient, note), metadata=meta,
                   tune_kn=tune, **run_options)
