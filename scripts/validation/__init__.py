"""Helpers of scripts/validate: the validation suite of the seed paper's comparisons.

plan.py       which runs make up a resolution (cases, overrides, end times)
runner.py     runs them (in parallel where cores allow), reuses finished runs
reference.py  exact solutions and reference numbers (Ritter, Stoker, Montes, Chanson)
measure.py    reads a run directory and measures what the paper measures
figures.py    the figures (paper's Figs. 4, 5, 6, 8, 9, 10 and the extra experiments)
report.py     writes docs/validation/README.md
"""
