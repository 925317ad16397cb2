"""Soil calibration: triaxial and shear-box tests in YADE and their strength summaries."""
