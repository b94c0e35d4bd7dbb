"""Suite runs (`cosim run`): every (variation, agent) job validated first, each run into its
record, locally in-process, on a pool of local worker processes, or on Ray.
"""
