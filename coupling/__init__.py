"""SPH-DEM coupling: the bridge that exchanges an interface band between our numba SPH fluid
(:mod:`sph_plugin`, no YADE) and YADE's DEM bodies, and the small coupled test cases."""
