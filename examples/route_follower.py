"""A user's own policy: drive the route at its speed limit and stop before red lights."""

import numpy as np

from cosim import TICK_S, Observation, Policy, ScenarioContext, Trajectory


class RouteFollower(Policy):
    name = "route-follower"

    def reset(self, context: ScenarioContext) -> None:
        self.route = context.route  # the ego's lanes, speed limits and signals, in metres

    def act(self, obs: Observation) -> Trajectory:
        s, _, _ = self.route.project(obs.ego.xy_m)  # how far along the route the ego is
        speed = self.route.speed_limit_at(s)
        for line_s, link in self.route.links:  # the next signal's stop line ahead, if red
            if link.tls_id and line_s > s:
                if obs.snapshot.lights.letter(link.tls_id, link.link_index) in "rRu":
                    speed = min(speed, max(line_s - s - 4.0, 0.0) / 2.0)  # ~2 m before it
                break
        ahead = s + speed * TICK_S * np.arange(1, 11)  # ten waypoints, one tick apart
        xy = np.array([self.route.point_at(a) for a in ahead])
        heading = np.array([self.route.heading_at(a) for a in ahead])
        return Trajectory(xy, heading, np.full(10, speed), dt_s=TICK_S)
