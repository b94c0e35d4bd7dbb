"""The learned agent's options: every number option has a documented range, refused outside it
from any source (a scenario's agent_options, a weights sidecar); defaults as they were."""

from __future__ import annotations

import dataclasses
import math
import re
import typing

import pytest

from agent.policy import MAX_CORRIDOR_M, MAX_THREADS, PolicyOptions

CASES = [  # (option, values accepted, values refused)
    ("threads", [1, 2, MAX_THREADS], [0, -1, MAX_THREADS + 1, 10**8]),
    (
        "corridor_m",
        [1e-3, 1.5, MAX_CORRIDOR_M],
        [0.0, -1.0, MAX_CORRIDOR_M + 0.01, 1e300, math.inf, math.nan],
    ),
]


@pytest.mark.parametrize(("name", "good", "bad"), CASES, ids=[c[0] for c in CASES])
def test_a_number_option_is_refused_outside_its_range(name, good, bad) -> None:
    for value in good:
        assert getattr(PolicyOptions(**{name: value}), name) == value
    shown = PolicyOptions.LIMITS[name].describe()
    for value in bad:
        with pytest.raises(ValueError, match=rf"agent_options\.{name}: expected a number in"):
            PolicyOptions(**{name: value})
        with pytest.raises(ValueError, match=re.escape(shown)):  # a sidecar's, read the same
            PolicyOptions.from_dict({name: value})


def test_every_number_option_has_a_range() -> None:
    hints = typing.get_type_hints(PolicyOptions)
    numbers = {
        f.name
        for f in dataclasses.fields(PolicyOptions)
        if {int, float} & set(typing.get_args(hints[f.name]) or (hints[f.name],))
    }
    assert numbers == set(PolicyOptions.LIMITS) == {"threads", "corridor_m"}


def test_the_defaults_are_as_they_were() -> None:
    options = PolicyOptions()
    assert options.threads is None and options.corridor_m is None  # OMP_NUM_THREADS; no clamp
    assert PolicyOptions.LIMITS["threads"].describe() == "[1, 256]"
    assert PolicyOptions.LIMITS["corridor_m"].describe() == "(0, 50] m"
