"""Scenarios: the scenario file's tables and their schema, variations, validation before
anything runs, the outcomes an episode can have and those of the paper's families, and the
generator of route suites on any network.
"""
