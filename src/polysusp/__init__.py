"""polysusp: reproduce Pednekar, Chun & Morris (2018, J. Rheol. 62:513) with a fast LF-DEM.

Units throughout: lengths in units of the number-mean radius <a> (a_ref), time in 1/gammadot
(time = strain), stresses in eta_0 gammadot unless a docstring says "simulation units"
(6 pi eta_0 gammadot). Axes: x flow, y velocity gradient, z vorticity.
"""

__version__ = "0.1.0"
