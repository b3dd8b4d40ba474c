"""``python -m subdiv.repro.claims <id>``: the command that ``results/errata.md`` prints for
recomputing one ledger row, kept under this name.  The ledger engine is
:mod:`subdiv.repro.ledger`, the checkers are the ``subdiv.repro.checks_*`` modules.

- :func:`main` -- :func:`subdiv.repro.ledger.main`.
"""

from __future__ import annotations

from .ledger import main

__all__ = ["main"]

if __name__ == "__main__":
    raise SystemExit(main())
