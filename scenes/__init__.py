"""Scene families (the composition layer): each builds a YADE scene from a resolved spec, with
the DEM pieces of :mod:`yade_scripts`, the SPH fluid of :mod:`sph_plugin` and the coupling of
:mod:`coupling`; the runner (:mod:`scenes.runner`) steps any of them. Families are registered by
being defined (:mod:`scenes.registry`); scenes are data in ``config/``.
"""
