"""DEM pair kernels in numba that need no YADE (called by the YADE-side hooks)."""
