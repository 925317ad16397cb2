"""Rendering engine inputs from templates and running YADE and LIGGGHTS as subprocesses."""
