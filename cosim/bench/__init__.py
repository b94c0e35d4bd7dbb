"""Benchmarks of the harness (`cosim bench loop|raster|model`): a scene recorded once as the
policy met it, then stage times per tick; background traffic of a chosen size for the loop.
"""
