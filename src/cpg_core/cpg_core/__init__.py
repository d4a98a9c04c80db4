"""Coupled amplitude-controlled phase oscillator (CPG) network for quadruped gaits: gaits, transitions, joint mapping. Pure Python + numpy."""
