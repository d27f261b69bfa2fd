"""seakeep.hydro.section2d — the 2D section solver of the strip theories (zero speed, per frequency).

greens
    The free-surface Green function's special functions (e^x E1(x) and its expansions).
panels
    Closed-form integrals of log and angle kernels over straight panels (also used by the 2.5D
    cross-plane solver).
solver
    Added mass, damping and wave-excitation potentials of half-sections by a source
    distribution with the free-surface Green function: :func:`solve_sections`.
"""

from seakeep.hydro.section2d.solver import SectionSolution, solve_sections

__all__ = ["SectionSolution", "solve_sections"]
