"""The closed loop: one episode's world (the Simulation: session, perception, ablation,
history), the ego's start and its motion over a tick (tracker + bicycle model), the loop that
hands each observation to the policy, and the callbacks it tells of the start, each tick and the
end.
"""
