"""Geometry and packings (no YADE): dense polydisperse disc packings and region selection."""
