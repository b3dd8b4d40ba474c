"""subdiv -- exact and high-precision analysis of stationary subdivision schemes.

The numerical core of the *ternary-repro* harness, which reproduces
Pitolli, "Ternary shape-preserving subdivision schemes" (Math. Comput. Simul., 2014) and
Alshammari et al., "A ternary shape-preserving refinement algorithm with fourth order
accuracy" (2025).

Modules
-------
rational      exact rationals from and to text
laurent       exact Laurent polynomials (symbols)
mask          :class:`Mask`: sum rules, symmetry, bell shape, factor power, difference masks
families      named masks of both papers (b_N, a(gamma,zeta,eta), a_{gamma,N}, (5.5), R_A, ...)
refine        refinement of sequences and polygons (float64, Fraction, mpmath)
limit         exact values of limit functions and their derivatives
smoothness    C^k certification, parameter intervals, spectral lower bounds
polynomials   polynomial generation/reproduction, approximation order
shape         sign preservation of differences (monotonicity, convexity, ...)
analysis      the full property report used by ``subdiv analyse``
cli           the ``subdiv`` command
"""

from .errors import MaskSyntaxError, NotDivisibleError, ResourceError, SubdivError, SumRuleError
from .laurent import Laurent, box
from .mask import Mask, parse_mask
from .rational import format_rational, parse_rational

__version__ = "0.1.0"

__all__ = [
    "Laurent",
    "Mask",
    "MaskSyntaxError",
    "NotDivisibleError",
    "ResourceError",
    "SubdivError",
    "SumRuleError",
    "box",
    "format_rational",
    "parse_mask",
    "parse_rational",
    "__version__",
]
