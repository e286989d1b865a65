"""
Surviving mutants of ``make mutation`` that are equivalent, and why.

Each entry names the file and function (as mutmut names it: ``x_name`` for a
function, ``xǁClassǁname`` for a method) and the changed source lines, stripped
(``before``: the original lines, ``after``: the mutant's). ``why`` says why no
observable result changes within the documented accuracy. tools/mutation.py
matches survivors against these; one that matches none is reported as a gap.
"""

EQUIVALENT = [
]
