"""SUMO: the session (cosim.sumo.session, the only package that imports libsumo), the SUMO
installation, background demand, scripted actors, traffic-light stress, log-replayed traffic
and reproducible network builds and imports.
"""
