"""`cosim average-weights`: the weighted mean of fine-tunes of one model, and its refusals."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import torch

from agent.checkpoint import load_model, load_state, raster_config_for, save_checkpoint
from agent.config import LossConfig, ModelConfig
from agent.model import ChauffeurNet
from agent.weight_average import average_states, parse_mix
from cosim.cli.command_line import main
from cosim.scenario.tomlschema import ConfigError

POLICY = {"past_motion": True, "stop_sign_state": False, "creep": False}


def _weights(path: Path, seed: int, cfg: ModelConfig | None = None) -> Path:
    torch.manual_seed(seed)
    cfg = cfg or ModelConfig.default()
    model = ChauffeurNet(cfg)
    for module in model.modules():  # running statistics that differ between the two files
        if isinstance(module, torch.nn.BatchNorm2d):
            module.running_mean.uniform_(-1.0, 1.0)
            module.num_batches_tracked.fill_(seed)
    save_checkpoint(
        path, model, raster_config_for(cfg), LossConfig(), {"seed": seed}, step=seed, policy=POLICY
    )
    return path


def test_the_mean_is_each_tensor_weighted_by_its_share(tmp_path, capsys):
    a, b = _weights(tmp_path / "a.pt", 1), _weights(tmp_path / "b.pt", 2)
    out = tmp_path / "mix.pt"
    assert main(["average-weights", str(a), str(b), "--mix", "0.25,0.75", "--out", str(out)]) == 0
    state_a, state_b = load_state(a)["model"], load_state(b)["model"]
    mixed = load_state(out)["model"]
    assert set(mixed) == set(state_a)
    for name, tensor in mixed.items():
        if tensor.is_floating_point():
            expected = 0.25 * state_a[name].double() + 0.75 * state_b[name].double()
            assert torch.allclose(tensor.double(), expected, atol=1e-6), name
        else:  # BatchNorm's counters: the first file's
            assert torch.equal(tensor, state_a[name]), name
    differ = [n for n, t in state_a.items() if t.is_floating_point() and not t.equal(state_b[n])]
    assert len(differ) > 20 and all(not mixed[name].equal(state_a[name]) for name in differ)
    model, _, meta = load_model(out)  # a working model: it loads against its own sidecar
    assert meta["policy"] == POLICY  # driven as the first file's weights are
    assert [part["share"] for part in meta["info"]["average_of"]] == [0.25, 0.75]
    assert "average-weights" in meta["info"]["command"]
    assert "wrote" in capsys.readouterr().out


def test_equal_shares_by_default_and_the_mean_of_one_file_twice_is_the_file():
    state = {"w": torch.tensor([1.0, 3.0]), "n": torch.tensor(4)}
    other = {"w": torch.tensor([3.0, 5.0]), "n": torch.tensor(9)}
    assert parse_mix(None, 2) == [0.5, 0.5]
    assert torch.equal(average_states([state, other], [0.5, 0.5])["w"], torch.tensor([2.0, 4.0]))
    assert torch.equal(average_states([state, state], [0.5, 0.5])["w"], state["w"])


@pytest.mark.parametrize(
    ("mix", "expected"),
    [
        ("0.5", "expected 2 shares"),
        ("0.7,0.7", "must sum to 1"),
        ("1.5,-0.5", "in [0, 1]"),
        ("half,half", "comma-separated numbers"),
        ("nan,0.5", "in [0, 1]"),
    ],
)
def test_bad_shares_are_refused(mix, expected):
    with pytest.raises(ConfigError, match=re.escape(expected)):
        parse_mix(mix, 2)


def test_bad_inputs_exit_2_with_the_file_and_nothing_written(tmp_path, capsys):
    a = _weights(tmp_path / "a.pt", 1)
    small = ModelConfig.from_dict({**ModelConfig.default().to_dict(), "agent_width": 8})
    other_model = _weights(tmp_path / "small.pt", 2, small)
    out = tmp_path / "mix.pt"
    cases = [
        ([str(a), str(tmp_path / "missing.pt")], "missing.pt: weights file not found"),
        ([str(a), str(other_model)], "small.pt: its 'model' settings differ"),
        ([str(a)], "two or more weights files"),
    ]
    for files, expected in cases:
        assert main(["average-weights", *files, "--out", str(out)]) == 2
        assert expected in capsys.readouterr().err
    assert main(["average-weights", str(a), str(a), "--out", str(tmp_path / "mix.bin")]) == 2
    assert "expected a .pt file" in capsys.readouterr().err
    json_only = tmp_path / "junk.pt"
    json_only.write_bytes(b"not torch")
    (tmp_path / "junk.json").write_text(json.dumps(json.loads((tmp_path / "a.json").read_text())))
    assert main(["average-weights", str(a), str(json_only), "--out", str(out)]) == 2
    assert "junk.pt: not a readable torch weights file" in capsys.readouterr().err
    # a value with a leading minus reaches the option's own check (argparse said "expected
    # one argument" of --mix itself)
    assert main(["average-weights", str(a), str(a), "--mix", "-1,2", "--out", str(out)]) == 2
    assert "--mix -1,2: every share must be a number in [0, 1]" in capsys.readouterr().err
    assert not out.exists() and not (tmp_path / "mix.json").exists()


def test_a_sidecar_older_than_a_setting_matches_one_that_has_its_default(tmp_path):
    a, b = _weights(tmp_path / "a.pt", 1), _weights(tmp_path / "b.pt", 2)
    older = json.loads((tmp_path / "a.json").read_text())
    del older["raster"]["trail_dwell_step"]  # written before the setting existed
    (tmp_path / "a.json").write_text(json.dumps(older))
    out = tmp_path / "mix.pt"
    assert main(["average-weights", str(a), str(b), "--out", str(out)]) == 0
    assert load_model(out)[1].trail_dwell_step == 0
