"""unjam analysis: load run and ensemble directories written by the C++ program, aggregate
them over piles (SPEC §6), draw the paper's Figs. 2–15 (SPEC §7) and compare with the numbers
the paper states.

Modules: columns (series column names), io (load runs and ensembles), aggregate (ensemble
statistics, branch split, slide averages, writers), paper (the paper's numbers and ours),
figures (Figs. 2–15), report (`python3 -m unjam.report ENSEMBLE_DIR`).
"""
