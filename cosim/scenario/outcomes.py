"""The names of episode outcomes, in one place, most severe first.

Harness outcomes are derived from the metrics of any episode (cosim.metrics.outcome); the
family outcomes are the paper's names for a good episode of two families (cosim.scenario.families).
"""

HARNESS_OUTCOMES = (
    "error", "collides", "off_road", "ran_red_light", "ran_stop_sign", "stuck", "timeout", "passes",
)  # fmt: skip
FAMILY_OUTCOMES = ("slows_down", "recovers")
# The one family whose rule gives each family outcome (cosim.scenario.families.FAMILY_RULES).
FAMILY_OF_OUTCOME = {"slows_down": "slow_car", "recovers": "recover_perturbation"}
ALL_OUTCOMES = (*HARNESS_OUTCOMES[:-1], *FAMILY_OUTCOMES, "passes")
