"""Gait tuning with Optuna on the simulated robot: tuning file (space), trial evaluation, study, outputs, CLI."""
