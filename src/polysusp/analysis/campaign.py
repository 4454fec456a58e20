"""The simulation campaign: config -> job grid (pure functions, no I/O).

A config (the dict of ``config/*.yaml``) has a ``simulation`` section (defaults for every run:
``n_particles``, ``strain``, ``transient``, ``seeds``, ``sample_interval``, cost model) and a
``campaign`` section whose ``groups`` (a list, so that a tier file replaces it as a whole
when Snakemake merges config files) each name the cases one figure needs and the volume
fractions ``phi`` at which to run them::

    campaign:
      groups:
        - {name: eta_vs_zeta, bidisperse: {delta: [2, 3, 4], zeta: [0, 0.5, 1]}, phi: [0.6]}
        - {name: poly, normal: {alpha: [0.1, 0.2]}, equivalent: true, phi: [0.56, 0.6]}
        - {name: finite_size, normal: {alpha: [0.2]}, phi: [0.6], n_particles: 2000}

A group may override ``n_particles``, ``strain``, ``transient``, ``seeds``, ``target_error``
and ``max_strain``, and name in ``claims`` the claims (keys of the claims table) its runs
decide (:func:`claim_keys`, :meth:`CampaignRules.claim_files`: the per-claim targets). With ``target_error`` a job is precision-targeted (``polysusp simulate
--target-error``): ``strain`` is its least length, ``max_strain`` its cap (and what the
scheduler is asked for). The union of all
groups, deduplicated, is the job list; each job is one run file
``results/runs/case~{case}/phi~{phi:.2f}/seed~{seed}.nc``. Case names are
:class:`polysusp.case.Case` (``mono``, ``bi_d2_z0.65``, ``eqbi_normal_a0.20``, ...), with a
``_N{n}`` suffix when a group's particle number differs from ``simulation.n_particles``.
Bidisperse cases whose box would be shorter than the engine allows (4.04 largest radii) at
the default N run with the smallest N that fits (:func:`min_particles_bidisperse`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, replace

import numpy as np

from ..case import CASE_PATTERN, POLY_FAMILIES, Case  # noqa: F401 (CASE_PATTERN: rules)
from ..errors import UserError

#: Defaults of the config keys read here, for configs that did not pass the workflow's schema
#: validation (``polysusp campaign``, unit tests); validation fills in the same values from
#: workflow/schemas/config.schema.yaml, and tests/workflow/test_schema_defaults.py checks that
#: every entry equals the schema's default. ``simulation.model`` has none here: keys a config
#: leaves out are not passed to ``polysusp simulate``, whose defaults are
#: ``polysusp.sim.params.ModelParams`` (the schema's model defaults are checked against those).
SIMULATION_DEFAULTS = {
    "n_particles": 1000,
    "strain": 30.0,
    "transient": 2.0,
    "sample_interval": 0.01,
    "seeds": [1, 2],
    "snapshots": 2,
    "threads": 1,
    "checkpoint_every": 300.0,
    "target_error": None,
    "max_strain": None,
    "cost": {
        "overhead_s": 10.0,
        "seconds_per_particle_step": 1.9e-5,
        "steps_per_strain": 6300.0,
        "safety": 2.0,
        "mem_base_mb": 600.0,
        "mem_per_particle_mb": 0.3,
    },
}
CONFIG_DEFAULTS = {
    "simulation": SIMULATION_DEFAULTS,
    "psd": {"n_particles": 1000},
    "campaign": {"particle_stress": {"phi": 0.6}, "pair_distribution": {"delta": 2, "phi": 0.6}},
}


def _setting(config: dict, *path: str):
    """``config[path[0]][path[1]]...``, or the entry of :data:`CONFIG_DEFAULTS` if absent."""
    node, default = config, CONFIG_DEFAULTS
    for key in path:
        default = default[key]
        node = (node or {}).get(key) if isinstance(node, dict) else None
    return default if node is None else node

@dataclass(frozen=True)
class Job:
    """One simulation: a run file. ``strain``/``transient`` in strain units."""

    case: str
    phi: float
    seed: int
    n_particles: int
    strain: float
    transient: float
    group: str
    target_error: float | None = None
    max_strain: float | None = None

    @property
    def strain_cap(self) -> float:
        """Longest the run may go [strain] (what its resources are sized for)."""
        return self.strain if self.target_error is None else float(self.max_strain)

    @property
    def phi_str(self) -> str:
        return format_phi(self.phi)

    @property
    def path(self) -> str:
        return run_path(self.case, self.phi, self.seed)

    def as_dict(self) -> dict:
        return asdict(self)


def format_phi(phi: float) -> str:
    """Volume fraction as printed in paths (``.2f``); UserError if more digits are given."""
    s = f"{float(phi):.2f}"
    if abs(float(s) - float(phi)) > 1e-9:
        raise UserError(f"volume fraction {phi} has more than two decimals; use e.g. {s}")
    if not 0.0 < float(phi) < 0.74:
        raise UserError(f"volume fraction {phi} is outside (0, 0.74); pick a flowable phi")
    return s


def run_path(case: str, phi: float | str, seed: int, root: str = "results/runs") -> str:
    """Path of a run file, ``{root}/case~{case}/phi~{phi}/seed~{seed}.nc``."""
    phi_s = phi if isinstance(phi, str) else format_phi(phi)
    return f"{root}/case~{case}/phi~{phi_s}/seed~{int(seed)}.nc"


def simulation_settings(config: dict) -> dict:
    """The ``simulation`` section with defaults filled in (``cost`` merged by key; ``model``
    as given, see :data:`SIMULATION_DEFAULTS`)."""
    sim = dict(SIMULATION_DEFAULTS)
    user = dict(config.get("simulation") or {})
    cost = dict(SIMULATION_DEFAULTS["cost"])
    cost.update(user.pop("cost", None) or {})
    sim["cost"] = cost
    sim["model"] = dict(user.pop("model", None) or {})
    sim.update(user)
    if sim["transient"] >= sim["strain"]:
        raise UserError(
            f"simulation.transient ({sim['transient']}) must be shorter than simulation.strain "
            f"({sim['strain']})"
        )
    return sim


def radius_source(case: str, n_particles: int, psd_n: int = 1000) -> dict:
    """How ``polysusp simulate`` gets the radii of a case.

    mono -> ``{"args": "--mono --n N"}``; bidisperse -> ``--bidisperse DELTA ZETA --n N``;
    polydisperse and equivalent cases -> ``{"file": "results/psd/<name>.nc"}`` where the psd
    stage's name carries ``_N<n>`` when N differs from ``psd.n_particles`` (``psd_n``).
    """
    c = Case.parse(case)
    if c.family == "mono":
        return {"args": f"--mono --n {int(n_particles)}"}
    if c.family == "bidisperse":
        return {"args": f"--bidisperse {c.delta:g} {c.zeta:.2f} --n {int(n_particles)}"}
    return {"file": f"results/psd/{c.with_n(int(n_particles), psd_n).name}.nc"}


def model_args(model: dict) -> str:
    """Command-line options of ``polysusp simulate`` for the ``simulation.model`` settings."""
    out = []
    for key in ("mu", "kn", "tc", "disp_max", "step_kn", "springs", "solver", "solver_tol"):
        val = model.get(key)
        if val is not None:
            out.append(f"--{key.replace('_', '-')} {val}")
    return " ".join(out)


def stop_args(job: Job, sim: dict) -> str:
    """Options of ``polysusp simulate`` for a precision-targeted job: its target and cap
    (empty for a fixed-length job)."""
    if job.target_error is None:
        return ""
    return f"--target-error {job.target_error} --max-strain {job.max_strain}"


def _group_cases(name: str, group: dict, n: int, default_n: int) -> list[str]:
    cases: list[Case] = []
    if group.get("mono"):
        cases.append(Case("mono"))
    bi = group.get("bidisperse")
    if bi:
        for d in bi.get("delta", []):
            for z in bi.get("zeta", []):
                cases.append(Case("bidisperse", delta=float(d), zeta=float(z)))
    for fam in POLY_FAMILIES:
        spec = group.get(fam)
        if not spec:
            continue
        for a in spec.get("alpha", []):
            if group.get("poly", True):
                cases.append(Case(fam, alpha=float(a)))
            if group.get("equivalent", False):
                cases.append(Case("eqbi_" + fam, alpha=float(a)))
    if not cases:
        raise UserError(f"campaign group {name!r} names no case; add mono, bidisperse, normal "
                        "or lognormal")
    return list(dict.fromkeys(c.with_n(n, default_n).name for c in cases))


def expand_campaign(config: dict) -> list[Job]:
    """All jobs of the campaign, deduplicated, sorted by (case, phi, seed).

    The same (case, phi, seed) requested by two groups with different strain or transient is
    a config mistake (UserError); with identical settings it is simulated once.
    """
    sim = simulation_settings(config)
    groups = _groups(config)
    if not groups:
        raise UserError("config has no campaign.groups; name at least one group of cases")
    default_n = int(sim["n_particles"])
    jobs: dict[tuple, Job] = {}
    for k, group in enumerate(groups):
        gname = str(group.get("name", f"group {k}"))
        n = int(group.get("n_particles", default_n))
        strain = float(group.get("strain", sim["strain"]))
        transient = float(group.get("transient", sim["transient"]))
        seeds = group.get("seeds", sim["seeds"])
        if transient >= strain:
            raise UserError(f"campaign group {gname!r}: transient {transient} >= strain {strain}")
        target, cap = group.get("target_error", sim["target_error"]), group.get(
            "max_strain", sim["max_strain"])
        if target is not None:
            if not 0 < float(target) < 1:
                raise UserError(f"campaign group {gname!r}: target_error {target} is a relative "
                                "error in (0, 1), e.g. 0.05")
            if cap is None or float(cap) < strain:
                raise UserError(f"campaign group {gname!r}: target_error needs max_strain >= "
                                f"strain {strain} (got {cap})")
            target, cap = float(target), float(cap)
        else:
            cap = None  # max_strain only caps precision-targeted runs
        phis = group.get("phi") or []
        if not phis:
            raise UserError(f"campaign group {gname!r} has no phi values")
        for case in _group_cases(gname, group, n, default_n):
            for phi in phis:
                format_phi(phi)
                for seed in seeds:
                    job = Job(case, round(float(phi), 2), int(seed), n, strain, transient, gname,
                              target, cap)
                    key = (case, job.phi_str, int(seed))
                    old = jobs.get(key)
                    if old is None:
                        jobs[key] = job
                    elif _run_settings(old) != _run_settings(job):
                        raise UserError(
                            f"run {case} phi={job.phi_str} seed={seed} is requested by groups "
                            f"{old.group!r} and {gname!r} with different strain/transient/"
                            "target_error/max_strain; make them agree"
                        )
    out = _raise_small_boxes([jobs[k] for k in sorted(jobs)], default_n)
    _check_feasible(out, config.get("psd") or {})
    return out


def _groups(config: dict) -> list[dict]:
    """The campaign's groups as a list (a mapping name -> group is accepted too)."""
    groups = (config.get("campaign") or {}).get("groups") or []
    if isinstance(groups, dict):
        groups = [{"name": k, **v} for k, v in groups.items()]
    return list(groups)


def claim_keys(config: dict) -> list[str]:
    """The claim keys named by the campaign's groups (``claims``), in order of appearance."""
    return list(dict.fromkeys(k for g in _groups(config) for k in g.get("claims") or []))


def claim_runs(config: dict, key: str, index: dict | None = None) -> list[Job]:
    """The jobs at the points (case, phi) of the groups that name claim ``key``: every seed
    the whole campaign runs at such a point, since a point's mean is over all of them (the
    campaign's :func:`job_index` may be given); UserError if no group names it."""
    groups = [g for g in _groups(config) if key in (g.get("claims") or [])]
    if not groups:
        raise UserError(f"no campaign group names the claim {key!r} (group key claims); "
                        f"claims named: {', '.join(claim_keys(config)) or 'none'}")
    index = job_index(expand_campaign(config)) if index is None else index
    points = {(j.case, j.phi_str) for g in groups for j in
              expand_campaign({**config, "campaign": {**config["campaign"], "groups": [g]}})}
    return [index[k] for k in sorted(index) if k[:2] in points]


def _run_settings(job: Job) -> tuple:
    return (job.strain, job.transient, job.n_particles, job.target_error, job.max_strain)


#: the engine refuses boxes shorter than this many (inflated) largest radii
#: (polysusp.sim.initial.random_configuration: 4 (1 + eps_max) a_max, eps_max = 0.01)
BOX_RADII = 4.0 * 1.01


def min_particles_bidisperse(delta: float, zeta: float, phi: float, step: int = 10) -> int:
    """Smallest N (a multiple of ``step``) whose cubic box at ``phi`` is at least
    :data:`BOX_RADII` largest radii long, for the bidisperse radius set of polysusp.psd."""
    from ..psd import bidisperse_radii
    from ..psd.moments import solid_volume

    n = max(step, 2)
    while n < 100000:
        a, _ = bidisperse_radii(delta, zeta, n)
        side = (solid_volume(a) / phi) ** (1.0 / 3.0)
        if side >= BOX_RADII * float(a.max()):
            return n
        n += step
    raise UserError(f"no particle number up to 1e5 fits delta={delta}, zeta={zeta} at phi={phi}")


def _raise_small_boxes(jobs: list[Job], default_n: int) -> list[Job]:
    """Bidisperse cases at the default N whose box would be too small get the smallest N that
    fits at their largest phi (same N at every phi and seed; no ``_N`` suffix, the dataset's
    ``n_particles`` coordinate records it)."""
    need: dict[str, int] = {}
    for j in jobs:
        c = Case.parse(j.case)
        if c.family != "bidisperse" or j.case in need:
            continue
        phi_max = max(k.phi for k in jobs if k.case == j.case)
        n_min = min_particles_bidisperse(c.delta, c.zeta, phi_max)
        if c.n is not None:  # N named explicitly: refuse, do not change it
            if j.n_particles < n_min:
                raise UserError(
                    f"case {j.case}: N={j.n_particles} particles give a box shorter than "
                    f"{BOX_RADII:.2f} large radii at phi={phi_max:.2f}; use at least {n_min} "
                    "particles (n_particles of its campaign group)")
            need[j.case] = j.n_particles
            continue
        need[j.case] = n_min
    out = []
    for j in jobs:
        n = max(j.n_particles, need.get(j.case, 0))
        out.append(j if n == j.n_particles else replace(j, n_particles=n))
    return out


def _check_feasible(jobs: list[Job], psd: dict) -> None:
    """Refuse at parse time what a job would refuse later (one UserError naming the case):
    a polydisperse alpha outside the configured truncation window (polysusp.psd.sampling),
    and a monodisperse box shorter than :data:`BOX_RADII` radii (polysusp.sim.initial).
    Bidisperse N is sized by :func:`_raise_small_boxes`; a polydisperse sample's largest
    radius is only known after sampling, so its box is checked by the simulate job."""
    from ..psd.moments import solid_volume
    from ..psd.sampling import MAX_SIZE_RATIO, MAX_TRUNCATED_MASS, RESOLUTION, make_grid

    ratio = float(psd.get("max_size_ratio", MAX_SIZE_RATIO))
    mass = float(psd.get("max_truncated_mass", MAX_TRUNCATED_MASS))
    checked: set[tuple] = set()
    for j in jobs:
        c = Case.parse(j.case)
        if c.from_psd:
            key = (c.poly_family, c.alpha)
            if key not in checked:
                checked.add(key)
                try:
                    make_grid(key[0], key[1], RESOLUTION, ratio, mass)
                except UserError as exc:
                    raise UserError(f"case {j.case}: {exc}") from None
        elif c.family == "mono":
            side = (solid_volume(np.ones(j.n_particles)) / j.phi) ** (1.0 / 3.0)
            if side < BOX_RADII:
                raise UserError(
                    f"case {j.case} at phi={j.phi_str} with N={j.n_particles} particles gives a "
                    f"box of {side:.2f} radii, shorter than {BOX_RADII:.2f}; use more particles "
                    "(simulation.n_particles)")


def job_index(jobs: list[Job]) -> dict[tuple[str, str, int], Job]:
    """Lookup table keyed by the wildcards (case, phi string, seed)."""
    return {(j.case, j.phi_str, j.seed): j for j in jobs}


def cases_of(jobs: list[Job], families: tuple[str, ...] | None = None) -> list[str]:
    """Sorted distinct case names, optionally only those of the given families."""
    out = {j.case for j in jobs if families is None or Case.parse(j.case).family in families}
    return sorted(out)


def psd_cases(jobs: list[Job]) -> dict[str, int]:
    """Cases whose radii come from ``results/psd/<case>.nc``: {case: n_particles}.

    These are the polydisperse samples and their equivalent bidisperse systems.
    """
    return {j.case: j.n_particles for j in jobs if Case.parse(j.case).from_psd}


def run_seconds(n_particles: int, strain: float, cost: dict) -> float:
    """Modelled CPU seconds of one run, ``overhead_s + N * strain * steps_per_strain *
    seconds_per_particle_step`` (constants from ``simulation.cost``, measured with the
    simulator; no safety factor)."""
    return cost["overhead_s"] + (
        n_particles * strain * cost["steps_per_strain"] * cost["seconds_per_particle_step"])


def estimate_resources(n_particles: int, strain: float, cost: dict, threads: int = 1) -> dict:
    """Scheduler requests for one run: ``runtime`` [minutes] and ``mem_mb`` [MB].

    runtime = safety * :func:`run_seconds` / threads**0.5 (threads help sublinearly), rounded
    up to whole minutes, at least 2.
    """
    secs = run_seconds(n_particles, strain, cost)
    runtime = max(2, math.ceil(cost["safety"] * secs / max(1, threads) ** 0.5 / 60.0))
    mem = math.ceil(cost["mem_base_mb"] + cost["mem_per_particle_mb"] * n_particles)
    return {"runtime": int(runtime), "mem_mb": int(mem)}


def dataset_runs(jobs: list[Job], dataset: str, config: dict) -> list[Job]:
    """Runs that feed a dataset: ``rheology`` (all), ``particle_stress``, ``pair_distribution``.

    ``campaign.particle_stress`` = {phi}: polydisperse cases and their equivalents at that phi.
    ``campaign.pair_distribution`` = {delta, phi}: bidisperse cases of that delta at that phi.
    """
    if dataset == "rheology":
        return list(jobs)
    if dataset == "particle_stress":
        phi = format_phi(_setting(config, "campaign", "particle_stress", "phi"))
        return [j for j in jobs if j.phi_str == phi and Case.parse(j.case).from_psd]
    if dataset == "pair_distribution":
        phi = format_phi(_setting(config, "campaign", "pair_distribution", "phi"))
        delta = float(_setting(config, "campaign", "pair_distribution", "delta"))
        return [
            j for j in jobs
            if j.phi_str == phi and Case.parse(j.case).family == "bidisperse"
            and Case.parse(j.case).delta == delta
        ]
    raise UserError(f"unknown dataset {dataset!r}; use rheology, particle_stress or pair_distribution")


class CampaignRules:
    """What the Snakemake rules of the simulate/aggregate stages ask of the campaign.

    Built once from the config; its methods are the rules' input, params and resources
    functions (taking Snakemake's ``wildcards``), so no logic lives in the .smk files.
    """

    def __init__(self, config: dict):
        self.config = config
        self.sim = simulation_settings(config)
        self.jobs = expand_campaign(config)
        self.index = job_index(self.jobs)
        self.psd_n = int(_setting(config, "psd", "n_particles"))

    @property
    def run_files(self) -> list[str]:
        return [j.path for j in self.jobs]

    def job(self, wildcards) -> Job:
        """The job named by the wildcards ``case``, ``phi``, ``seed``."""
        key = (wildcards.case, wildcards.phi, int(wildcards.seed))
        if key not in self.index:
            raise ValueError(f"run case={key[0]} phi={key[1]} seed={key[2]} is not in the "
                             "campaign (config campaign.groups)")
        return self.index[key]

    def radius_input(self, wildcards) -> dict:
        """``{"radii": psd file}`` for polydisperse/equivalent cases, else ``{}``."""
        j = self.job(wildcards)
        src = radius_source(j.case, j.n_particles, self.psd_n)
        return {"radii": src["file"]} if "file" in src else {}

    def params(self, wildcards) -> dict:
        """Every value the ``polysusp simulate`` command of the job uses."""
        j = self.job(wildcards)
        src = radius_source(j.case, j.n_particles, self.psd_n)
        return {
            "radius_args": src.get("args") or f"--radii {src['file']}",
            "n_particles": j.n_particles,
            "strain": j.strain,
            "transient": j.transient,
            "sample_interval": self.sim["sample_interval"],
            "snapshots": self.sim["snapshots"],
            "checkpoint_every": self.sim["checkpoint_every"],
            "model_args": model_args(self.sim["model"]),
            "stop_args": stop_args(j, self.sim),
        }

    def resources(self, wildcards, attempt: int = 1) -> dict:
        """``runtime`` [min] and ``mem_mb`` of the job, scaled by the attempt number."""
        j = self.job(wildcards)
        res = estimate_resources(j.n_particles, j.strain_cap, self.sim["cost"],
                                 self.sim["threads"])
        return {k: v * int(attempt) for k, v in res.items()}

    def claim_files(self, wildcards) -> list[str]:
        """Input function of rule claim_row: run files of the claim ``wildcards.key``."""
        return [j.path for j in claim_runs(self.config, wildcards.key, self.index)]

    def dataset_files(self, dataset: str):
        """Input function: run files of one dataset; UserError (only when asked) if none."""

        def runs(wildcards=None):
            files = [j.path for j in dataset_runs(self.jobs, dataset, self.config)]
            if not files:
                where = "groups" if dataset == "rheology" else dataset
                raise UserError(f"the campaign has no runs for {dataset}.nc; add its cases "
                                 f"(campaign.{where})")
            return files

        return runs
