"""Compiled single-pass polyphase kernel for float64 refinement (optional numba).

- :func:`full_step_float` -- ``out[t] = sum_i a[t - m i] x[i]`` for a 1-D float64 array, one
  write per output; compiled with numba when it is installed, else ``None``.
- :data:`HAVE_NUMBA` -- whether the compiled kernel is in use.  Set the environment variable
  ``SUBDIV_NO_NUMBA=1`` to force the pure-numpy path of :mod:`subdiv.refine`.

Each output is computed independently in a fixed order, so results do not depend on the
number of threads.
"""

from __future__ import annotations

import os

import numpy as np

__all__ = ["HAVE_NUMBA", "full_step_float", "MIN_POINTS"]

#: below this many input points the numpy path is used (no dispatch overhead to amortise)
MIN_POINTS = 4096

full_step_float = None  # replaced below by the compiled kernel when numba is available
HAVE_NUMBA = False

if not os.environ.get("SUBDIV_NO_NUMBA"):
    try:
        import numba

        @numba.njit(cache=True, parallel=True, nogil=True, boundscheck=False)
        def _kernel(xp, phases, out2):  # pragma: no cover - compiled
            # out2[q, r] = sum_j phases[r, j] * xp[q + J - 1 - j]   (output t = m q + r)
            n_q, m = out2.shape
            n_j = phases.shape[1]
            for q in numba.prange(n_q):
                for r in range(m):
                    acc = 0.0
                    for j in range(n_j):
                        acc += phases[r, j] * xp[q + n_j - 1 - j]
                    out2[q, r] = acc

        def full_step_float(values: np.ndarray, coeffs: list, arity: int) -> np.ndarray:
            """Full convolution of a 1-D float64 array with the mask (compiled, one pass)."""
            length = len(coeffs)
            n_j = -(-length // arity)
            phases = np.zeros((arity, n_j))
            for idx, v in enumerate(coeffs):
                phases[idx % arity, idx // arity] = v
            n = values.shape[0]
            xp = np.zeros(n + 2 * (n_j - 1))
            xp[n_j - 1 : n_j - 1 + n] = values
            out2 = np.empty((n - 1 + n_j, arity))
            _kernel(xp, phases, out2)
            return out2.reshape(-1)[: arity * (n - 1) + length]

        HAVE_NUMBA = True
    except ImportError:  # pragma: no cover - depends on the environment
        full_step_float = None
