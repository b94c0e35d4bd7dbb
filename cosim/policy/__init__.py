"""The policy side of the seam: the API a policy implements (cosim.policy.api), how the
harness calls one safely (guard), users' own policies by reference or entry point (plugins) and
the reference agents (agents).
"""
