"""Offline tools around cpg_core (not needed to run a robot): the paper's figures (`cpg_figures`), the
trajectory-based reference gait and the CPG mapping derived from it (`cpg_reference`), ERS-7 leg kinematics."""
