#!/usr/bin/env bash
# The grid-convergence index of the validation report (scripts/validation/gci.py,
# Celik et al. 2008 with non-constant refinement ratios): it reproduces the worked
# example of Celik et al. (2008, Table 1), recovers a manufactured order and limit,
# flags oscillatory and diverging series, and the error-norm order.
set -u
source "$(dirname "$0")/../tools/cli_common.sh"
PYTHONPATH="$src/scripts" /usr/bin/python3 - <<'PY' || fails=$((fails+1))
import math, sys
from validation import gci
bad = 0
def check(name, ok):
    global bad
    print(("ok   " if ok else "FAIL ") + name)
    bad += 0 if ok else 1
# Celik et al. (2008) Table 1, phi = dimensionless reattachment length, N = 18000, 8000, 4500
h = [n ** -0.5 for n in (18000, 8000, 4500)]
r = gci.gci(h, [6.063, 5.972, 5.863])
check("Celik example: p = 1.53 (got %.3f)" % r["p"], abs(r["p"] - 1.53) < 0.01)
check("Celik example: phi_ext = 6.1685 (got %.4f)" % r["phi_ext"], abs(r["phi_ext"] - 6.1685) < 5e-4)
check("Celik example: e_a = 1.5 %% (got %.2f %%)" % (100 * r["e_a"]), abs(r["e_a"] - 0.0150) < 2e-4)
check("Celik example: GCI_fine = 2.2 %% (got %.2f %%)" % (100 * r["gci"]), abs(r["gci"] - 0.0217) < 3e-4)
# manufactured phi = 2 + 0.3 h^1.7 on non-constant ratios (1.5, 1.333)
hs = [0.04, 0.02666666667, 0.02]
r = gci.gci(hs, [2 + 0.3 * x ** 1.7 for x in hs])
check("manufactured order 1.7 (got %.6f)" % r["p"], abs(r["p"] - 1.7) < 1e-6)
check("manufactured limit 2 (got %.8f)" % r["phi_ext"], abs(r["phi_ext"] - 2.0) < 1e-8)
check("the exact error lies inside the GCI band", abs(r["phi1"] - 2.0) <= r["band"])
check("monotone series is monotone", r["status"] == "monotone")
r = gci.gci(hs, [2.0 + 0.04, 2.0 - 0.02, 2.0 + 0.01])  # coarse to fine
check("oscillatory series flagged (%s)" % r["status"], r["status"] == "oscillatory")
r = gci.gci([0.01, 0.02, 0.04], [2.0 + 0.04, 2.0 + 0.02, 2.0 + 0.01])
check("diverging series gives no order (%s)" % r["status"], r["p"] is None and r["status"] == "diverging")
r = gci.gci([0.01, 0.02, 0.04], [1.0, 1.0, 1.2])
check("flat fine pair gives no order (%s)" % r["status"], r["p"] is None)
p = gci.error_order([0.01, 0.02, 0.04], [1e-3, 4e-3, 1.6e-2])
check("error-norm order 2 (got %.6f)" % p, abs(p - 2.0) < 1e-9)
sys.exit(1 if bad else 0)
PY
echo "$fails failures"
[ $fails -eq 0 ]
