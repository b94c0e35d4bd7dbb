"""Property: any mutation of a valid scenario file is either still valid or refused with exit 2,
one `cosim: error:` message and nothing written; never a traceback.

Mutations: a value replaced by one of another type or an extreme one (nan, inf, huge, negative,
long strings, nested lists and tables), keys removed or added, values wrapped in more nesting,
and the file's bytes changed (a BOM, Latin-1, stray bytes, truncation). Each example stops after
validation (`cosim run --check`), so the property covers every check without simulating.
"""

from __future__ import annotations

import copy
import json
import math
import re
from pathlib import Path
from typing import Any

import pytest
from conftest import net
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from cosim.cli import main
from cosim.paths import NETS_DIR

ROUTES = str(NETS_DIR / "src" / "two_way_stop_straight" / "two_way_stop_straight.rou.xml")

VALID: list[dict[str, Any]] = [
    {
        "defaults": {"duration_s": 5.0, "seed": 2, "agent": "idm"},
        "scenario": [
            {
                "name": "follow",
                "net": net("two_way_stop_straight"),
                "ego": {"edges": ["main0", "main1"], "depart_pos_m": 10.0, "depart_speed_mps": 5.0},
                "stuck_after_s": 10.0,
                "traffic": {"route_files": [ROUTES], "random": {"period_s": 2.0, "seed": 3}},
                "perception": {"position_noise_m": 0.1, "latency_ticks": 1, "miss_prob": 0.1},
                "expect": {"outcome": "passes", "metrics": {"collisions": {"max": 0}}},
                "ablation": ["stop_signs"],  # the net has stop signs: not a no-op
                "actor": [
                    {"kind": "slow_vehicle", "edge": "main0", "pos_m": 80.0, "speed_mps": 3.0},
                    {"kind": "parked", "edge": "main1", "pos_m": 50.0, "lateral_m": -1.2},
                ],
                "vary": {"ego.depart_speed_mps": [4.0, 8.0], "actor.0.pos_m": [60.0, 90.0]},
            }
        ],
    },
    {
        "scenario": [
            {
                "name": "amber",
                "net": net("signalized_intersection"),
                "ego": {"from_edge": "w_in", "to_edge": "e_out", "depart_pos_m": 40.0},
                "duration_s": 6.0,
                "agent": "chauffeurnet",
                "agent_options": {"threads": 1, "limit_speed": True, "corridor_m": 2.0},
                "lights": {
                    "offset_s": 50.0,
                    "amber_s": 3.0,
                    "random_switch_period_s": 5.0,
                    "dilemma": {"time_to_line_s": 3.0, "state": "y"},
                },
                "vary": {"lights.dilemma.time_to_line_s": [1.5, 3.0]},
            }
        ],
    },
]


def toml_key(k: str) -> str:
    return k if re.fullmatch(r"[A-Za-z0-9_-]+", k) else json.dumps(k, ensure_ascii=False)


def toml_value(v: Any) -> str:
    """TOML text of a value, written inline (tables as inline tables)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{ " + ", ".join(f"{toml_key(k)} = {toml_value(x)}" for k, x in v.items()) + " }"


def toml_text(doc: dict[str, Any]) -> str:
    return "".join(f"{toml_key(k)} = {toml_value(v)}\n" for k, v in doc.items())


def _is_tables(v: Any) -> bool:
    return isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v)


def _pairs(table: dict[str, Any], skip: set[str] = frozenset()) -> list[str]:
    return [f"{toml_key(k)} = {toml_value(v)}" for k, v in table.items() if k not in skip]


def toml_text_with_headers(doc: dict[str, Any]) -> str:
    """The same document as people write it: [defaults], [[scenario]], [[scenario.actor]]."""
    defaults = isinstance(doc.get("defaults"), dict)
    scenarios = _is_tables(doc.get("scenario"))
    skip = {k for k, header in (("defaults", defaults), ("scenario", scenarios)) if header}
    lines = _pairs(doc, skip)  # plain keys come before the first header
    if defaults:
        lines += ["[defaults]", *_pairs(doc["defaults"])]
    for table in doc["scenario"] if scenarios else []:
        actors = table["actor"] if _is_tables(table.get("actor")) else []
        lines += ["[[scenario]]", *_pairs(table, {"actor"} if actors else set())]
        for actor in actors:
            lines += ["[[scenario.actor]]", *_pairs(actor)]
    return "\n".join(lines) + "\n"


# TOML strings hold Unicode scalar values only: no lone surrogates
text = st.text(st.characters(exclude_categories=("Cs",)), max_size=20)
scalars = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0, -1, 1, 2**31, 2**63 - 1, -(2**63), 10**400, 1e9, 1e-300, -0.0]),
    st.integers(),  # TOML allows 64 bits; tomllib reads any length
    st.booleans(),
    text,
    st.sampled_from(["..", "", "ego", "main0", "w_in", "x" * 300, "a,b", "idm", "*"]),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=3),
        st.dictionaries(text.filter(bool), inner, max_size=3),
    ),
    max_leaves=6,
)


def _paths(node: Any, prefix: tuple = ()) -> list[tuple]:
    """Every (key or index) path to a value inside node."""
    out = []
    items = node.items() if isinstance(node, dict) else enumerate(node)
    for key, child in items:
        out.append((*prefix, key))
        if isinstance(child, (dict, list)):
            out.extend(_paths(child, (*prefix, key)))
    return out


def mutate(doc: dict[str, Any], data: st.DataObject) -> dict[str, Any]:
    doc = copy.deepcopy(doc)
    for _ in range(data.draw(st.integers(1, 3), label="mutations")):
        path = data.draw(st.sampled_from(_paths(doc)), label="path")
        parent = doc
        for key in path[:-1]:
            parent = parent[key]
        last = path[-1]
        action = data.draw(st.sampled_from(["replace", "delete", "add_key", "nest"]))
        if action == "replace":
            parent[last] = data.draw(values, label="value")
        elif action == "delete":
            del parent[last]
        elif action == "add_key" and isinstance(parent, dict):
            parent[data.draw(text.filter(bool), label="key")] = data.draw(values)
        else:
            parent[last] = data.draw(st.sampled_from([[parent[last]], {"x": parent[last]}]))
        if not doc:
            break
    return doc


def mutate_bytes(text: str, data: st.DataObject) -> bytes:
    raw = text.encode()
    how = data.draw(st.sampled_from(["none", "bom", "latin1", "insert", "truncate"]))
    if how == "bom":
        return b"\xef\xbb\xbf" + raw
    if how == "latin1":
        return text.encode("latin-1", errors="replace")
    at = data.draw(st.integers(0, len(raw)), label="offset")
    if how == "insert":
        return raw[:at] + data.draw(st.binary(min_size=1, max_size=8), label="bytes") + raw[at:]
    if how == "truncate":
        return raw[:at]
    return raw


@pytest.mark.slow
@settings(
    max_examples=500,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(data=st.data())
def test_mutated_scenario_files_are_valid_or_refused_cleanly(data, tmp_path_factory, capsys):
    base = data.draw(st.sampled_from(VALID), label="base")
    doc = mutate(base, data) if data.draw(st.booleans(), label="mutate doc") else base
    folder = tmp_path_factory.mktemp("prop")
    path = folder / "s.toml"
    write = toml_text_with_headers if data.draw(st.booleans(), label="headers") else toml_text
    path.write_bytes(mutate_bytes(write(doc), data))
    out = folder / "out"
    try:
        code = main(["run", str(path), "--check", "--out", str(out), "--workers", "0"])
    except SystemExit as exc:  # argparse only: the arguments here are always valid
        code = exc.code
    err = capsys.readouterr().err
    event(f"exit {code}")
    assert code in (0, 2), err
    if code == 2:
        assert err.startswith("cosim: error: ") and err.count("\n") == 1, err
        assert str(path) in err
    assert not out.exists()


def test_the_valid_bases_are_valid(tmp_path: Path, capsys):
    for i, doc in enumerate(VALID):
        path = tmp_path / f"{i}.toml"
        for write in (toml_text, toml_text_with_headers):
            path.write_text(write(doc))
            assert main(["run", str(path), "--check", "--out", str(tmp_path / "out")]) == 0
