"""The arguments of the learned agent's commands (`cosim train`, `eval-open-loop`, `datagen`),
free of torch so the command line starts fast; `cosim.cli.command_line.COMMANDS` names them."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path

from cosim.cli import arg_types as cli_types
from cosim.cli.options import add_out, add_seed, add_workers

_count = cli_types.int_in(1, 10**9)
_threads = cli_types.int_in(1, 256)
_accel_mps2 = cli_types.float_in(0.0, 5.0)
_share = cli_types.float_in(0.0, 1.0, lo_open=False)


def _add_example_share(p: argparse.ArgumentParser, flag: str, help_text: str) -> None:
    """An example option of `cosim train` drawn for a share P of the examples (off: 0)."""
    p.add_argument(flag, type=_share, default=0.0, metavar="P", help=help_text)


def _range_of(parse_one: Callable[[str], float], what: str) -> Callable[[str], tuple[float, float]]:
    """A LOW,HIGH parser: two values each read by parse_one, LOW <= HIGH."""

    def parse(text: str) -> tuple[float, float]:
        parts = text.split(",")
        if len(parts) != 2:
            raise argparse.ArgumentTypeError(f"expected LOW,HIGH (two {what}), got {text!r}")
        low, high = (parse_one(part.strip()) for part in parts)
        if low > high:
            raise argparse.ArgumentTypeError(f"expected LOW <= HIGH, got {low} > {high}")
        return (low, high)

    return parse


_accel_range = _range_of(_accel_mps2, "accelerations in (0, 5] m/s^2")
_seconds_range = _range_of(cli_types.float_in(0.0, 3600.0, lo_open=False), "times in [0, 3600] s")


_emphasis = cli_types.float_in(0.0, 1000.0)


def train(p: argparse.ArgumentParser) -> None:
    p.add_argument("--preset", default="m4", help="paper model M0..M4 (default m4)")
    p.add_argument("--data", type=Path, required=True, help="a `cosim datagen` folder")
    add_out(p, required=True, help="folder for the checkpoints and the training log")
    p.add_argument("--model", choices=["default", "paper"], default="default")
    p.add_argument("--steps", type=_count, default=2000)
    p.add_argument(
        "--minutes",
        type=cli_types.float_in(0.0, 1e6),
        default=None,
        help="stop after this wall time",
    )
    p.add_argument("--batch", type=cli_types.int_in(1, 4096), default=16)
    p.add_argument("--lr", type=cli_types.float_in(0.0, 10.0), default=1e-3)
    add_seed(p, default=0, help="seed of the model's initialisation and the sampling (default: 0)")
    p.add_argument("--threads", type=_threads, default=2, help="torch threads for the model")
    p.add_argument(
        "--loader-workers",
        type=cli_types.int_in(0, 64),
        default=1,
        help="processes rendering examples",
    )
    p.add_argument("--checkpoint-every", type=_count, default=100)
    p.add_argument(
        "--keep-checkpoints",
        action="store_true",
        help="keep each checkpoint's weights as OUT/checkpoints/step_NNNNNN.pt (drivable)",
    )
    p.add_argument(
        "--ema-decay",
        type=cli_types.float_in(0.0, 0.9999),
        default=None,
        metavar="D",
        help="model.pt (and each kept checkpoint, under OUT/checkpoints/ema/) holds the moving "
        "average of the weights, W_ema <- D W_ema + (1 - D) W after every step "
        "(agent.weight_ema; off by default)",
    )
    p.add_argument("--resume", action="store_true", help="continue from OUT/last.pt")
    p.add_argument(
        "--init",
        type=Path,
        default=None,
        help="start from these weights (fine-tuning: step 0, a fresh lr schedule)",
    )
    p.add_argument(
        "--keep-plans-of",
        type=Path,
        default=None,
        metavar="WEIGHTS",
        help="hold the model near these weights' plans: add the KL divergence from their "
        "waypoint distributions to the model's to the imitation terms (agent.keep_plans; "
        "a training loss only, the driver is the trained model alone)",
    )
    p.add_argument(
        "--keep-plans-weight",
        type=cli_types.float_in(0.0, 100.0),
        default=None,  # None: not given (1 with --keep-plans-of)
        metavar="L",
        help="the weight of --keep-plans-of's term (default 1)",
    )
    p.add_argument(
        "--emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks whose future brakes, starts or turns this many times as often",
    )
    p.add_argument(
        "--junction-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks 40 m before a signal's or stop sign's line this many times as often",
    )
    p.add_argument(
        "--start-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks where the ego drives off after a stand (on green, after a stop sign, "
        "behind a queue) this many times as often",
    )
    p.add_argument(
        "--interaction-emphasis",
        type=float,
        default=1.0,
        help="draw ticks with a vehicle close ahead, or a future off the route centre "
        "(following, braking for or passing a car) this many times as often",
    )
    p.add_argument(
        "--fast-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks whose 2 s future averages 9 m/s or more this many times as often",
    )
    p.add_argument(
        "--passing-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw ticks whose 2 s future leaves the route centre by more than 0.6 m (moving "
        "over around a parked car) this many times as often",
    )
    p.add_argument(
        "--nudge-emphasis",
        type=_emphasis,
        default=1.0,
        help="draw the ticks of --passing-emphasis that have a standing vehicle from 15 m "
        "behind to 40 m ahead, within 3.5 m of the ego's axis, this many times as often (the "
        "move around a parked car with the car in view; not the expert's line through turns "
        "and lane changes)",
    )
    p.add_argument(
        "--minor-green-emphasis",
        type=cli_types.float_in(0.01, 1000.0, lo_open=False),
        default=1.0,
        help="draw ticks from 40 m before to 25 m past a signal's line whose link of the "
        "route shows a minor green 'g' (a turn that gives way) this many times as often; "
        "below 1, less often",
    )
    p.add_argument(
        "--keep-stopped-s",
        type=cli_types.float_in(0.0, 600.0, lo_open=False),
        default=3.0,  # agent.dataset.KEEP_STOPPED_S (not imported here: it would load torch)
        metavar="S",
        help="of a stop longer than this, the ticks past its first S seconds are left out, "
        "but for those whose 2 s future moves again (default: %(default)s; past 8 s of "
        "standing the past-poses trail is the current pose alone)",
    )
    _add_example_share(
        p,
        "--steady-lights",
        "a share P of the examples shows every lights frame as the current one (the light "
        "held its state for all of T_scene; agent.dataset.hold_lights)",
    )
    _add_example_share(
        p,
        "--mirror",
        "a share P of the examples is flipped left to right about the ego's axis, scene "
        "and future together: right-hand traffic seen as left-hand (agent.mirror)",
    )
    _add_example_share(
        p,
        "--lag-perturbation",
        "a share P of the examples places the ego up to 1 s behind or ahead of the expert "
        "on its own path, with a future that catches up with the logged one 4 s later "
        "(agent.lag; examples shifted under 0.3 m or over 2 m stay as logged)",
    )
    p.add_argument(
        "--min-box-m",
        type=cli_types.float_in(0.0, 5.0),
        default=None,
        metavar="M",
        help="draw pedestrians and cyclists at least M metres long and wide (default 0.4, one "
        "pixel of the default model; the weights' sidecar records it, the policy draws with it)",
    )
    p.add_argument(
        "--trail-dwell-step",
        type=cli_types.int_in(0, 191),
        default=None,
        metavar="N",
        help="draw the past-poses trail so that it shows how long the ego stood: the dots of a "
        "stand of k ticks read 255 - N x (k - 1), down to 64 (default 0: every dot at 255; a "
        "moving ego's trail is the same; the weights' sidecar records it, the policy draws "
        "with it)",
    )
    p.add_argument(
        "--no-signal-stop-lines",
        action="store_true",
        help="leave the signals' stop lines out of the roadmap, as the paper's roadmap does (the "
        "lights channel alone shows where a signal holds; the weights' sidecar records it, the "
        "policy draws with it)",
    )


def eval_open_loop(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--weights",
        type=Path,
        required=True,
        action="append",
        help="weights to evaluate (repeatable: one bar group each)",
    )
    p.add_argument("--data", type=Path, required=True, help="a `cosim datagen` folder")
    add_out(p, required=True, help="folder for the JSON and the plot")
    p.add_argument("--split", default="val")
    p.add_argument("--examples", type=_count, default=400, help="examples per set")
    add_seed(p, default=0, help="seed of the examples drawn (default: 0)")
    p.add_argument("--threads", type=_threads, default=2)


def average_weights(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "weights", type=Path, nargs="+", help="two or more weights files of the same model"
    )
    p.add_argument(
        "--mix",
        default=None,
        metavar="SHARES",
        help="comma-separated share of each file, in [0, 1], summing to 1 (default: equal)",
    )
    p.add_argument(
        "--out",
        type=cli_types.path,
        required=True,
        help="the averaged weights, a .pt file (its .json sidecar is written beside it)",
    )


def datagen(p: argparse.ArgumentParser) -> None:
    from agent.datagen import DEFAULT_NETS, EXPERTS  # no torch there either
    from controllers.tracker import LATERAL_LAWS

    add_out(p, required=True, help="the data folder (re-running resumes it)")
    p.add_argument("--episodes", type=cli_types.int_in(1, 1_000_000), default=60)
    p.add_argument("--duration-s", type=cli_types.float_in(0.0, 3600.0), default=60.0)
    add_seed(p, default=1, help="seed of the first episode (default: 1)")
    p.add_argument("--nets", default=None, help=f"comma list (default: {','.join(DEFAULT_NETS)})")
    p.add_argument("--holdout-nets", default="", help="networks used only for validation")
    add_workers(p, default=2, least=1, help="processes, one SUMO each (default: 2)")
    p.add_argument(
        "--expert",
        choices=sorted(EXPERTS),
        default="idm",
        help="idm: the reference planner, driven as in closed loop (nudges); sumo: SUMO's driver",
    )
    p.add_argument(
        "--lateral-law",
        choices=sorted(LATERAL_LAWS),
        default=None,
        help="the tracker's lateral law the idm expert is driven with, for a driver that is to "
        "be driven with it (agent.lateral_law; default: the tracker's, preview)",
    )
    p.add_argument(
        "--max-reaction-s",
        type=cli_types.float_in(0.0, 5.0, lo_open=False),  # 0: none, as the default
        default=0.0,
        help="the planner waits a delay drawn in [0, this] before it drives off from a stand "
        "(agent.reaction; 0: none)",
    )
    p.add_argument(
        "--start-accel-mps2",
        type=_accel_range,
        default=None,
        metavar="LOW,HIGH",
        help="each drive-off from a stand accelerates at a rate drawn in [LOW, HIGH] m/s^2 "
        "(agent.gentle_start; default: the planner's own)",
    )
    p.add_argument(
        "--quiet-share",
        type=_share,
        default=0.0,
        help="the share of episodes with no background traffic (their situations stay)",
    )
    p.add_argument(
        "--learner",
        type=cli_types.path,
        default=None,
        metavar="WEIGHTS",
        help="a learned driver (chauffeurnet weights) drives each episode until a drawn "
        "handover, then the expert takes over; only the ticks from the handover on are "
        "examples (agent.handover)",
    )
    p.add_argument(
        "--handover-s",
        type=_seconds_range,
        default=None,  # None: not given (agent.datagen.DEFAULT_HANDOVER_S)
        metavar="LOW,HIGH",
        help="the learner's time at the wheel, drawn per episode in [LOW, HIGH] s "
        "(default: 5,40; only with --learner)",
    )
    p.add_argument(
        "--intervene-m",
        type=cli_types.float_in(0.0, 50.0),
        default=None,
        metavar="M",
        help="the expert also takes the wheel before the drawn handover once the learner's "
        "plan and its own put the car more than M metres apart at the plans' end for 1 s "
        "(agent.handover; default: off; only with --learner)",
    )
    p.add_argument(
        "--intervene-share",
        type=cli_types.float_in(0.0, 10.0, lo_open=False),
        default=0.0,
        metavar="S",
        help="with --intervene-m: the plans part only where they are also more than S times "
        "the expert's own planned move apart (default: 0, the gap alone)",
    )
    p.add_argument(
        "--amber-share",
        type=_share,
        default=0.0,
        help="the share of episodes whose signals on the route turn amber when the ego is a "
        "drawn 1-6 s from their line (the light stress's dilemma switch)",
    )
