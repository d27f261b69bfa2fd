"""Forced heave and pitch of the default vessel at its calm waterline (zero trim) at Fn 1.14 in the
nonlinear march, against the linear 2.5D theory and the linear theory + the quasi-steady
interaction (nonlinear and linear steady flow): does ΔC/ω² capture the interaction?
(docs/validation.md §4, issue 18). Run from the repository root:
``python3 docs/scripts/forced_level.py 4.97`` (ω√(L/g); 1–4 minutes a frequency).
"""

import math
import sys
import time
import warnings

import numpy as np

from seakeep.hydro import Hull, solve
from seakeep.hydro.twofive.forced import forced_coefficients

warnings.simplefilter("ignore")
hull = Hull.default()
L, T = hull.length, hull.draft
u = 1.14 * math.sqrt(9.81 * L)
nd = float(sys.argv[1])
w = nd * math.sqrt(9.81 / L)
t0 = time.time()
fc = [
    forced_coefficients(
        hull, forward_speed=u, omega=w, amplitudes=(a * T, math.radians(p)), rho=1025.0, n_stations=21
    )
    for a, p in ((0.05, 0.25), (0.1, 0.5))
]
print(f"w sqrt(L/g) = {nd}: forced {time.time() - t0:.0f} s", flush=True)
lin = solve(hull, forward_speed=u, omega=[w], theory="2.5d-linear", dofs=("Heave", "Pitch"))
out = {"forced a1": fc[0], "forced a2": fc[1]}
for k, f in out.items():
    print(f"  {k}: A {np.round(f.added_mass, 2).tolist()} B {np.round(f.damping, 1).tolist()}")
A, B = lin.added_mass.values[0], lin.radiation_damping.values[0]
print(f"  linear: A {np.round(A, 2).tolist()} B {np.round(B, 1).tolist()}")
for st in ("linear", "nonlinear"):
    q = solve(
        hull,
        forward_speed=u,
        omega=[w],
        theory="2.5d-linear",
        dofs=("Heave", "Pitch"),
        interaction="quasi-steady",
        steady_theory=st,
    )
    # the forced A holds -C_dyn/omega^2 with C_dyn = K (the steady flow's restoring); the linear
    # theory's A holds -S/omega^2 in the pitch column: A_lin - dC/w^2 = A_lin - (K - S)/w^2
    aq = A - q.interaction_stiffness.values / w**2
    print(f"  linear + quasi-steady ({st} steady): A {np.round(aq, 2).tolist()}")
