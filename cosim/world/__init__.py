"""The world as the harness knows it: state types of a tick, planar geometry, the road map,
the ego's route and the episode log. Pure data and geometry: nothing here talks to SUMO.
"""
