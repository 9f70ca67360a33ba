"""Everything that runs inside YADE: packings, materials, controllers, recorder, scene runner."""
