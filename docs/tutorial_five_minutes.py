"""Analyse your own ternary mask in five minutes (run by tests/test_docs.py)."""

from fractions import Fraction

import subdiv

# 1. the mask: here an interpolatory ternary mask, R_A(psi0 = 0) of Alshammari et al. (symbol (8))
mask = subdiv.parse_mask("-4/81 -5/81 0 30/81 60/81 1 60/81 30/81 0 -5/81 -4/81", offset=-5)
print(mask)  # a(z) = (1/81)(-4z^-5 - 5z^-4 + 30z^-2 + 60z^-1 + 81 + 60z + 30z^2 - 5z^4 - 4z^5), arity 3
assert eval(repr(mask), vars(subdiv)) == mask
assert mask == subdiv.alshammari_symbol(Fraction(0))

# 2. the algebra
assert mask.satisfies_sum_rules() and mask.is_symmetric() and mask.is_interpolatory()
print("factor power:", mask.factor_power())  # 4
print("reproduces polynomials up to degree", subdiv.reproduction_degree(mask))

# 3. smoothness: a certificate from one side, the Hölder exponent from both
certificate = subdiv.certify_smoothness(mask, max_L=8)
print(f"certified C^{certificate.certified_k} with L = {certificate.L}")
regularity = subdiv.holder_regularity(mask)
print(f"{regularity.alpha_lower:.6f} <= alpha <= {regularity.alpha_upper:.6f}")
assert regularity.alpha_lower <= regularity.alpha_upper
assert certificate.certified_k < regularity.alpha_upper  # the certificate never claims too much

# 4. refinement and exact limit values
data = [0, 1, 8, 27, 64, 125, 216]  # samples of j^3
fine = subdiv.refine(mask, data, steps=2)
print("lam^2 has", len(fine), "determined values at", fine.points()[:3], "...")
limit = subdiv.limit_values(mask, data, level=1)
assert all(v == x**3 for x, v in zip(limit.points(), limit.values))  # cubics are reproduced exactly

# 5. figures (deterministic files: the same bytes on every run)
subdiv.plot_basic_limit_function(mask, "phi.png", level=5)
square = [[0, 0], [1, 0], [1, 1], [0, 1]]
subdiv.plot_limit_curve(mask, square, "curve.png", closed=True, level=4)
print("wrote phi.png and curve.png")
