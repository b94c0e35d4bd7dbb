"""The names of every value the metrics produce, known before anything runs (for `expect`).

tests/test_bad_inputs.py checks this list against what `evaluate` returns on a real episode.
"""

METRIC_NAMES: tuple[str, ...] = (
    "amber_entries",
    "amber_entries_stop_feasible",
    "collisions",
    "collisions_ego_fault",
    "completion_time_s",
    "lane_deviation_max_m",
    "lane_deviation_rms_m",
    "max_abs_accel_mps2",
    "max_abs_jerk_mps3",
    "max_abs_lateral_accel_mps2",
    "max_speed_excess_mps",
    "max_speed_mps",
    "min_ttc_s",
    "needless_stops_at_green",
    "off_road_max_m",
    "off_road_s",
    "progress_m",
    "red_light_violations",
    "route_complete",
    "route_completion",
    "speeding_s",
    "startup_delay_s",
    "stop_line_overshoot_m",
    "stop_sign_violations",
    "stuck_s",
    "sumo_collisions",
    "sumo_ego_collisions",
    "sumo_ego_lost_ticks",
    "sumo_ego_pose_mismatch_max_m",
    "sumo_emergency_braking",
    "sumo_teleports",
)

# min_ttc_s is capped here, also its value when nothing closes in (cosim.metrics.ttc).
TTC_CAP_S = 10.0

# The values every metric can take (counts, times, distances, magnitudes): an `expect` bound
# outside its range is one no run can meet. Unlisted metrics are in [0, inf).
METRIC_RANGES: dict[str, tuple[float, float]] = {
    "route_completion": (0.0, 1.0),
    "route_complete": (0.0, 1.0),
    "min_ttc_s": (0.0, TTC_CAP_S),
}
# Metrics that count time spent in the logged ticks (0 .. duration_s / tick, one tick each):
# none exceeds duration_s + one tick (ScenarioConfig refuses a `min` above that).
TIME_IN_RUN_METRICS = (
    "completion_time_s",
    "off_road_s",
    "speeding_s",
    "startup_delay_s",
    "stuck_s",
)


def metric_range(name: str) -> tuple[float, float]:
    return METRIC_RANGES.get(name, (0.0, float("inf")))
