"""Log-replayed traffic: `--record-traffic` writes SUMO FCD logs, `traffic = { replay = ... }`
plays them back on their poses, non-reactive, with the ego driven by the policy."""

from __future__ import annotations

import gzip
import json
from pathlib import Path

import numpy as np
import pytest

from cosim.cli import main
from cosim.loop.closed_loop import ClosedLoop
from cosim.metrics import evaluate
from cosim.policy.agents import AgentSpec, make_policy
from cosim.scenario.variations import load_scenarios
from cosim.sumo.replay import load_replay
from cosim.world.state import ActorKind, Snapshot
from tests.conftest import net

GRID = f"""
[[scenario]]
name = "grid"
net = "{net("grid_signalized")}"
warmup_s = 20.0
duration_s = 12.0
seed = 7
ego = {{ from_edge = "W1_J01", to_edge = "J31_E1", depart_pos_m = 20.0, depart_speed_mps = 8.0 }}
"""
GRID_ROUTES = Path(net("grid_signalized")).parent / "src/grid_signalized/grid_signalized.rou.xml"
GRID_TRAFFIC = f"""
traffic = {{ route_files = ["{GRID_ROUTES}"] }}
[[scenario.actor]]
kind = "crossing_pedestrian"
id = "walker"
edge = "W1_J01"
pos_m = 150
lateral_m = -3.0
to_lateral_m = 6.0
depart_s = 2.0
speed_mps = 1.4
"""  # fmt: skip
SLOW_CAR = f"""
[[scenario]]
name = "slow_car"
net = "{net("straight_road")}"
duration_s = 14.0
ego = {{ edges = ["road"], depart_pos_m = 10.0, depart_speed_mps = 10.0 }}
"""
SLOW_CAR_ACTOR = """
actor = [{ kind = "slow_vehicle", id = "slow_car", edge = "road", pos_m = 60.0, speed_mps = 3.0 }]
"""

Frames = list[Snapshot]


def _run(toml: Path, agent: str, out: Path, record: Path | None = None) -> tuple[Frames, object]:
    variation = load_scenarios(toml)[0]
    frames: Frames = []
    episode = ClosedLoop(
        variation,
        make_policy(AgentSpec(agent)),
        out,
        on_tick=lambda _k, snap, _ego: frames.append(snap),
        record_traffic_path=record,
    ).run()
    return frames, episode


def _poses(snap: Snapshot) -> dict[str, np.ndarray]:
    a = snap.actors
    return {str(i): np.array([*a.xy_m[k], a.heading_rad[k]]) for k, i in enumerate(a.ids)}


def _worst_difference_m(recorded: Frames, replayed: Frames) -> float:
    """Largest pose difference of any actor at any tick; every tick must show the same ids."""
    worst = 0.0
    for rec, rep in zip(recorded, replayed, strict=False):
        assert rec.time_s == pytest.approx(rep.time_s)
        a, b = _poses(rec), _poses(rep)
        assert set(a) == set(b), f"t={rec.time_s}: ids differ by {set(a) ^ set(b)}"
        for actor_id, pose in a.items():
            worst = max(worst, float(np.hypot(*(pose[:2] - b[actor_id][:2]))))
            turn = np.angle(np.exp(1j * (pose[2] - b[actor_id][2])))
            assert abs(turn) < 1e-3, (actor_id, rec.time_s)
    return worst


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def test_replaying_a_recording_with_the_same_agent_gives_the_same_poses(tmp_path: Path) -> None:
    fcd = tmp_path / "rec" / "traffic.fcd.xml"
    recorded, _ = _run(_write(tmp_path / "rec.toml", GRID + GRID_TRAFFIC), "idm", fcd.parent, fcd)
    assert fcd.is_file() and (tmp_path / "rec" / "traffic.vtypes.xml").is_file()
    replay_toml = _write(tmp_path / "rep.toml", GRID + f'traffic = {{ replay = "{fcd}" }}\n')
    replayed, episode = _run(replay_toml, "idm", tmp_path / "rep")
    assert len(replayed) == len(recorded) == 61
    assert _worst_difference_m(recorded, replayed) < 0.01
    kinds = {int(k) for snap in replayed for k in snap.actors.kind}
    assert kinds == {ActorKind.VEHICLE, ActorKind.PEDESTRIAN}  # the walker replays as a person
    assert max(len(s.actors) for s in replayed) > 20
    assert all("ego" not in s.actors.ids for s in replayed)
    assert episode.traffic["reactive"] is False


def test_actuated_lights_replay_as_logged(tmp_path: Path) -> None:
    # The grid with actuated signals: with no traffic in SUMO they would switch differently.
    grid = Path(net("grid_signalized")).read_text()
    actuated = grid.replace('type="static"', 'type="actuated"').replace(
        '<phase duration="30"', '<phase duration="30" minDur="5" maxDur="60"'
    )
    assert actuated.count('type="actuated"') == 16
    scene = GRID.replace(net("grid_signalized"), str(_write(tmp_path / "act.net.xml", actuated)))
    fcd = tmp_path / "rec" / "traffic.fcd.xml"
    recorded, _ = _run(_write(tmp_path / "rec.toml", scene + GRID_TRAFFIC), "idm", fcd.parent, fcd)
    assert (tmp_path / "rec" / "traffic.tls.xml").is_file()
    replay_toml = _write(tmp_path / "rep.toml", scene + f'traffic = {{ replay = "{fcd}" }}\n')
    replayed, _ = _run(replay_toml, "idm", tmp_path / "rep")
    assert [s.lights.states for s in replayed] == [s.lights.states for s in recorded]
    assert len({s.lights.states["J11"] for s in recorded}) > 1  # the lights did switch
    assert _worst_difference_m(recorded, replayed) < 0.01


def test_a_deviating_policy_meets_the_same_logged_traffic_and_collides(tmp_path: Path) -> None:
    fcd = tmp_path / "rec" / "traffic.fcd.xml"
    recording = _write(tmp_path / "rec.toml", SLOW_CAR + SLOW_CAR_ACTOR)
    recorded, idm = _run(recording, "idm", fcd.parent, fcd)
    assert evaluate(idm.log).metrics["collisions"] == 0  # idm slows behind the slow car
    replay_toml = _write(tmp_path / "rep.toml", SLOW_CAR + f'traffic = {{ replay = "{fcd}" }}\n')
    replayed, cv = _run(replay_toml, "constant-velocity", tmp_path / "rep")
    # the ego drives differently (it keeps 10 m/s) ...
    gap_m = max(
        np.hypot(*(a.ego.xy_m - b.ego.xy_m))
        for a, b in zip(idm.log.ticks, cv.log.ticks, strict=False)
    )
    assert gap_m > 5.0
    # ... the logged car does not yield: same poses, and the contact is judged as usual
    assert _worst_difference_m(recorded, replayed) < 0.01
    result = evaluate(cv.log)
    assert result.outcome == "collides"
    hit = next(e for e in result.events if e.kind == "collision")
    assert hit.details["other_id"] == "slow_car" and hit.details["fault"] == "ego"


def test_converted_trajectory_data_at_10_hz_replays_and_the_ego_stops_behind_it(
    tmp_path: Path,
) -> None:
    # A truck logged at 10 Hz, no types, sizes on the elements: it stops at x = 100 m by t = 4 s.
    steps = []
    for k in range(0, 141):
        t = k * 0.1
        front_x = 100.0 - 0.5 * 2.5 * max(4.0 - t, 0.0) ** 2  # braking at 2.5 m/s^2
        speed = 2.5 * max(4.0 - t, 0.0)
        steps.append(
            f'<timestep time="{t:.1f}"><vehicle id="truck" x="{front_x:.3f}" y="48.40" '
            f'angle="90.00" speed="{speed:.3f}" length="12.0" width="2.5"/></timestep>'
        )
    log = _write(
        tmp_path / "truck.fcd.xml", "<fcd-export>\n" + "\n".join(steps) + "\n</fcd-export>\n"
    )
    replay = load_replay(log)
    truck = replay.actors_at(0.2 + 2.0)  # log time 2.0 s, see cosim.sumo.replay
    assert truck.ids.tolist() == ["truck"] and truck.length_m[0] == 12.0
    assert truck.xy_m[0] == pytest.approx([100.0 - 5.0 - 6.0, 48.40])  # front 95 m, centre 6 m back
    toml = _write(tmp_path / "s.toml", SLOW_CAR + f'traffic = {{ replay = "{log}" }}\n')
    _, episode = _run(toml, "idm", tmp_path / "run")
    result = evaluate(episode.log)
    assert result.metrics["collisions"] == 0
    assert episode.log.ticks[-1].ego.speed_mps < 0.5
    assert episode.log.ticks[-1].ego.xy_m[0] < 100.0 - 12.0 - 2.0  # behind the truck's rear


def test_off_grid_samples_are_interpolated_and_long_gaps_are_absences(tmp_path: Path) -> None:
    # 0.5 s samples; heading crosses north (359 -> 1 compass degrees); absent from 2 s to 3.5 s
    rows = {0.0: (0.0, 359.0), 0.5: (1.0, 1.0), 1.0: (2.0, 1.0), 2.0: (4.0, 1.0), 3.5: (7.0, 1.0)}
    text = "<fcd-export>" + "".join(
        f'<timestep time="{t}"><vehicle id="v" x="{x}" y="0" angle="{a}" type="DEFAULT_VEHTYPE"/>'
        "</timestep>"
        for t, (x, a) in rows.items()
    ) + "</fcd-export>"  # fmt: skip
    replay = load_replay(_write(tmp_path / "v.fcd.xml", text))
    at_02 = replay.actors_at(0.2 + 0.2)
    front_x = 0.4  # interpolated front bumper; the centre is half the 5 m length behind ...
    heading = np.radians(90.0 - 359.8)  # ... along the interpolated heading (through north)
    assert at_02.xy_m[0] == pytest.approx([front_x - 2.5 * np.cos(heading), -2.5 * np.sin(heading)])
    assert at_02.speed_mps[0] == pytest.approx(2.0)  # no speed logged: from the motion
    assert len(replay.actors_at(0.2 + 1.8)) == 1  # 1.0 s -> 2.0 s: a 1 s gap is interpolated
    assert len(replay.actors_at(0.2 + 2.6)) == 0  # 2.0 s -> 3.5 s: absent in between
    assert len(replay.actors_at(0.2 + 3.6)) == 0 and len(replay.actors_at(0.0)) == 0
    packed = tmp_path / "v2.fcd.xml.gz"  # SUMO writes compressed outputs named *.gz
    packed.write_bytes(gzip.compress(text.encode()))
    assert load_replay(packed).actors_at(0.4).xy_m.tolist() == at_02.xy_m.tolist()


@pytest.mark.slow
def test_record_traffic_on_the_command_line_and_the_results_say_non_reactive(
    tmp_path: Path,
) -> None:
    rec = _write(tmp_path / "rec.toml", SLOW_CAR + SLOW_CAR_ACTOR)
    args = ["--agent", "idm", "--workers", "0"]
    assert main(["run", str(rec), *args, "--out", str(tmp_path / "a"), "--record-traffic"]) == 0
    log = tmp_path / "a" / "runs" / "idm" / "slow_car" / "traffic.fcd.xml"
    assert log.is_file() and (log.parent / "traffic.vtypes.xml").is_file()
    first = json.loads((tmp_path / "a" / "results.json").read_text())["results"][0]
    assert first["traffic"] == {
        "reactive": True,
        "recording": "$OUT/runs/idm/slow_car/traffic.fcd.xml",
    }
    replay = 'traffic = { replay = "a/runs/idm/slow_car/traffic.fcd.xml" }\n'  # beside the file
    rep = _write(tmp_path / "rep.toml", SLOW_CAR + replay)
    assert main(["run", str(rep), *args, "--out", str(tmp_path / "b")]) == 0
    second = json.loads((tmp_path / "b" / "results.json").read_text())["results"][0]
    assert second["traffic"] == {"reactive": False, "replay": str(log)}
    assert "non-reactive" in (tmp_path / "b" / "report.html").read_text()


GOOD_STEP = '<timestep time="0.00"><vehicle id="v" x="10" y="48.4" angle="90" type="DEFAULT_VEHTYPE"/></timestep>'  # noqa: E501


@pytest.mark.parametrize(
    ("log", "message"),
    [
        (None, "replay file not found"),
        ("not xml at all", "not valid XML"),
        ("<routes/>", "not an FCD file (root <routes>, expected <fcd-export>)"),
        ("<fcd-export/>", "no <timestep>"),
        (f'<fcd-export>{GOOD_STEP}<timestep time="0.00"/></fcd-export>', "times must rise"),
        ('<fcd-export><timestep time="0"><vehicle id="v" x="1" y="2"/></timestep></fcd-export>',
         ":1: <vehicle> without 'angle'"),
        ('<fcd-export><timestep time="0"><vehicle id="v" x="1" y="2" angle="0" type="truck"/>'
         "</timestep></fcd-export>", "vehicle 'v' of type 'truck': its size is unknown"),
        ('<fcd-export><timestep time="0"><vehicle id="v" lon="13.4" lat="52.5" angle="0"/>'
         "</timestep></fcd-export>", "geo-coordinates"),
        ('<fcd-export><timestep time="0"/><timestep time="5"/><timestep time="10"/></fcd-export>',
         "too coarse"),
    ],
)  # fmt: skip
def test_a_bad_replay_file_exits_2_before_anything_runs(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], log: str | None, message: str
) -> None:
    fcd = tmp_path / "bad.fcd.xml"
    if log is not None:
        fcd.write_text(log)
    toml = _write(tmp_path / "s.toml", SLOW_CAR + f'traffic = {{ replay = "{fcd}" }}\n')
    assert main(["run", str(toml), "--workers", "0", "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert "traffic.replay" in err and str(fcd) in err and message in err
    assert not (tmp_path / "out" / "runs").exists()


def test_replay_with_sumo_traffic_or_a_clashing_actor_is_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fcd = _write(tmp_path / "ok.fcd.xml", f"<fcd-export>{GOOD_STEP}</fcd-export>")
    both = SLOW_CAR + f'traffic = {{ replay = "{fcd}", random = {{ period_s = 2.0 }} }}\n'
    assert main(["run", str(_write(tmp_path / "a.toml", both)), "--out", str(tmp_path)]) == 2
    assert "drop route_files and random" in capsys.readouterr().err
    clash = (
        SLOW_CAR
        + f'traffic = {{ replay = "{fcd}" }}\n'
        + 'actor = [{ kind = "parked", id = "v", edge = "road", pos_m = 50.0 }]\n'
    )
    assert main(["run", str(_write(tmp_path / "b.toml", clash)), "--out", str(tmp_path)]) == 2
    assert "id 'v' is also an actor of the replayed log" in capsys.readouterr().err


def test_logged_lights_of_another_network_are_refused(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    fcd = _write(tmp_path / "ok.fcd.xml", f"<fcd-export>{GOOD_STEP}</fcd-export>")
    _write(
        tmp_path / "ok.tls.xml",
        '<tlsStates><tlsState time="0.00" id="J11" programID="0" phase="0" state="GGrr"/>'
        "</tlsStates>",
    )
    toml = _write(tmp_path / "s.toml", SLOW_CAR + f'traffic = {{ replay = "{fcd}" }}\n')
    assert main(["run", str(toml), "--out", str(tmp_path / "out")]) == 2
    assert "ok.tls.xml: light 'J11' is not a light of" in capsys.readouterr().err
