"""What the policy is shown of the world each tick: the perception model (noise, misses,
latency, tracks), input ablation (what it must not see) and the history ring the raster reads.
"""
