"""The config schema's defaults agree with the Python values they mirror.

The schema (workflow/schemas/config.schema.yaml) is YAML and cannot import Python, so a
default owned by the package appears there a second time; this test names every such key and
fails on the first that drifts. (A test rather than generating those schema entries: the
schema stays one hand-written, commented file, and a generated copy would need the same
check to stay current.) Owners: ``polysusp.sim.params.ModelParams`` (model parameters and
their choices), ``polysusp.sim.run.RunSpec`` (run-driver defaults), ``polysusp.psd.sampling``
(truncation window, resolution) and ``polysusp.analysis.campaign.CONFIG_DEFAULTS`` (the keys
the campaign reads from configs that were not validated).
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml

from polysusp.analysis import campaign
from polysusp.psd import sampling
from polysusp.sim import params
from polysusp.sim.params import ModelParams
from polysusp.sim.run import RunSpec

SCHEMA = yaml.safe_load((Path(__file__).resolve().parents[2] / "workflow" / "schemas"
                         / "config.schema.yaml").read_text())


def node(path: str) -> dict:
    """Schema of the config key ``a.b.c``."""
    out = SCHEMA
    for key in path.split("."):
        out = out["properties"][key]
    return out


def field_default(cls, name):
    return {f.name: f.default for f in dataclasses.fields(cls)}[name]


MODEL = ["mu", "tc", "disp_max", "step_kn", "springs", "solver", "solver_tol"]
RUN = ["sample_interval", "checkpoint_every", "transient", "target_error", "max_strain"]


@pytest.mark.parametrize("key", MODEL)
def test_model_defaults_are_model_params_defaults(key):
    assert node(f"simulation.model.{key}")["default"] == field_default(ModelParams, key)


def test_model_keys_of_the_schema_are_model_params_fields():
    """Every model key the config may set is a ModelParams field; kn has no default there
    (polysusp simulate's phi-dependent rule applies when it is absent)."""
    keys = set(node("simulation.model")["properties"])
    assert keys == {*MODEL, "kn"}
    assert keys <= {f.name for f in dataclasses.fields(ModelParams)}
    assert "default" not in node("simulation.model.kn")


def test_model_choices_are_model_params_choices():
    assert tuple(node("simulation.model.solver")["enum"]) == params.SOLVERS
    assert tuple(node("simulation.model.springs")["enum"]) == params.SPRINGS


@pytest.mark.parametrize("key", RUN)
def test_run_defaults_are_run_spec_defaults(key):
    assert node(f"simulation.{key}")["default"] == field_default(RunSpec, key)


def test_campaign_defaults_mirror_the_schema():
    """Every entry of campaign.CONFIG_DEFAULTS (simulation section included) is the schema's
    default of that key; the simulation section mirrors every schema default but model's."""

    def leaves(d, prefix=""):
        for k, v in d.items():
            if isinstance(v, dict):
                yield from leaves(v, f"{prefix}{k}.")
            else:
                yield f"{prefix}{k}", v

    mirrored = dict(leaves(campaign.CONFIG_DEFAULTS))
    for path, value in mirrored.items():
        assert node(path)["default"] == value, path
    sim = node("simulation")["properties"]
    in_schema = {f"simulation.{k}" for k, v in sim.items() if "default" in v
                 and v.get("type") != "object"}
    in_schema |= {f"simulation.cost.{k}" for k in sim["cost"]["properties"]}
    assert in_schema == {p for p in mirrored if p.startswith("simulation.")}


def test_psd_defaults_are_sampling_constants():
    assert node("psd.max_size_ratio")["default"] == sampling.MAX_SIZE_RATIO
    assert node("psd.max_truncated_mass")["default"] == sampling.MAX_TRUNCATED_MASS
    assert node("psd.resolution")["default"] == sampling.RESOLUTION


def test_schema_defaults_reach_the_command_line_unchanged():
    """With the schema's model defaults filled in, the campaign passes exactly the
    ModelParams defaults to polysusp simulate."""
    model = {k: node(f"simulation.model.{k}")["default"] for k in MODEL}
    assert campaign.model_args(model) == " ".join(
        f"--{k.replace('_', '-')} {field_default(ModelParams, k)}" for k in MODEL)
    assert campaign.model_args({}) == ""
