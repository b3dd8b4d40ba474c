"""Exception types of :mod:`subdiv`.

- :class:`SubdivError` -- base class of every error a *user* can cause (bad mask text,
  a mask that breaks the sum rules, too many levels, ...).  The CLI and the workflow
  scripts print such errors as one line and exit with status 2; anything else is a bug.
- :class:`MaskSyntaxError` -- a coefficient or mask string that does not parse.
- :class:`SumRuleError` -- a convergent scheme was required but the mask breaks (2.8).
- :class:`NotDivisibleError` -- exact division by ``(1+z+...+z^(m-1))^k`` failed.
- :class:`ResourceError` -- a request would exceed the configured memory budget.
"""

from __future__ import annotations

__all__ = ["SubdivError", "MaskSyntaxError", "SumRuleError", "NotDivisibleError", "ResourceError"]


class SubdivError(ValueError):
    """Base class of user-facing errors; ``str(err)`` is a single line."""


class MaskSyntaxError(SubdivError):
    """A coefficient or a mask string that cannot be read as an exact rational."""


class SumRuleError(SubdivError):
    """The mask breaks the basic sum rules (Pitolli eq. (2.8)) where convergence is needed."""


class NotDivisibleError(SubdivError):
    """The symbol is not divisible by the requested power of ``1+z+...+z^(m-1)``."""


class ResourceError(SubdivError):
    """The requested output would exceed the memory budget."""
