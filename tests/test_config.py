"""polysusp.config.config_error: one line per kind of schema violation, on the real schema."""

from __future__ import annotations

from pathlib import Path

import pytest

from polysusp.config import config_error, key_path, load_schema

SCHEMA = load_schema(Path(__file__).resolve().parents[1] / "workflow" / "schemas"
                     / "config.schema.yaml")


def _cfg(**sections) -> dict:
    return {"tier": "smoke", **sections}


def test_valid_config_has_no_error():
    assert config_error(_cfg(), SCHEMA) is None
    assert config_error(_cfg(psd={"n_particles": 200}), SCHEMA) is None


def test_missing_required_key_says_top_level():
    assert config_error({}, SCHEMA) == "config key <top level>: 'tier' is a required property"


def test_key_path_dots_names_and_brackets_indices():
    assert key_path([]) == ""
    assert key_path(["psd"]) == "psd"
    assert key_path(["campaign", "groups", 0, "phi", 1]) == "campaign.groups[0].phi[1]"


def test_unknown_top_level_key_names_it_and_the_allowed_keys():
    msg = config_error(_cfg(tire="smoke", aaa=1), SCHEMA)
    allowed = ", ".join(sorted(SCHEMA["properties"]))
    assert msg == f"unknown config key aaa, tire; allowed here: {allowed}"


def test_unknown_nested_key_is_named_with_its_full_path():
    msg = config_error(_cfg(psd={"n_particle": 10}), SCHEMA)
    allowed = ", ".join(sorted(SCHEMA["properties"]["psd"]["properties"]))
    assert msg == f"unknown config key psd.n_particle; allowed here: {allowed}"


def test_unknown_key_inside_a_list_item_has_the_index_in_its_path():
    cfg = _cfg(campaign={"groups": [{"name": "g", "mono": True, "phi": [0.5], "colour": 1}]})
    msg = config_error(cfg, SCHEMA)
    assert msg.startswith("unknown config key campaign.groups[0].colour; allowed here: ")
    assert "phi" in msg.split("allowed here: ")[1].split(", ")


@pytest.mark.parametrize("cfg, expected", [
    ({"tier": "huge"}, "config key tier: 'huge' is not one of ['smoke', 'default', 'decide', 'paper']"),
    (_cfg(psd={"n_particles": "many"}), "config key psd.n_particles: 'many' is not of type "),
    (_cfg(psd={"hist_alpha": 0.5}), "config key psd.hist_alpha: 0.5 is greater than the maximum "),
    (_cfg(psd={"cases": {"normal": [0.1, -0.2]}}),
     "config key psd.cases.normal[1]: -0.2 is less than or equal to the minimum of 0"),
])
def test_bad_value_names_the_key_path_and_the_violation(cfg, expected):
    assert config_error(cfg, SCHEMA).startswith(expected)


def test_bad_top_level_value_says_top_level():
    assert config_error(["not", "a", "mapping"], SCHEMA).startswith(
        "config key <top level>: ['not', 'a', 'mapping'] is not of type 'object'")


def test_error_is_one_line():
    for cfg in ({"tier": "huge"}, {}, _cfg(x=1), _cfg(psd={"n_particle": 10}), [1]):
        assert "\n" not in config_error(cfg, SCHEMA)
