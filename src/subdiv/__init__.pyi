"""Types of the ``subdiv`` top level, including the names that ``__init__.py`` loads lazily
(PEP 562 ``__getattr__``): each is re-exported from the module that defines it, so that a type
checker sees ``subdiv.certify_smoothness`` as that function, not ``Any``.

``tests/test_typing.py`` checks that this stub lists exactly the names of ``subdiv.__all__``
and that the lazy ones are those of ``subdiv._LAZY``.
"""

from .analysis import MaskProperties as MaskProperties

# the lazily loaded names (subdiv._LAZY)
from .analysis import analyse as analyse
from .analysis import format_report as format_report
from .analysis import holder_exponent as holder_exponent
from .analysis import mask_properties as mask_properties
from .analysis import symbol_factorisation as symbol_factorisation
from .derivative import limit_derivative as limit_derivative
from .errors import MaskSyntaxError as MaskSyntaxError
from .errors import NotDivisibleError as NotDivisibleError
from .errors import ResourceError as ResourceError
from .errors import SubdivError as SubdivError
from .errors import SumRuleError as SumRuleError
from .families import FAMILIES as FAMILIES
from .families import a_gamma_n_coefficients as a_gamma_n_coefficients
from .families import a_gamma_n_symbol as a_gamma_n_symbol
from .families import a_tilde as a_tilde
from .families import alshammari_rules as alshammari_rules
from .families import alshammari_symbol as alshammari_symbol
from .families import bspline as bspline
from .families import deslauriers_dubuc as deslauriers_dubuc
from .families import four_point_ternary as four_point_ternary
from .families import make_mask as make_mask
from .families import mask_from_rules as mask_from_rules
from .families import pitolli_abc as pitolli_abc
from .families import rules_from_mask as rules_from_mask
from .laurent import Laurent as Laurent
from .laurent import box as box
from .limit import basic_limit_at_integers as basic_limit_at_integers
from .limit import basic_limit_function as basic_limit_function
from .limit import limit_values as limit_values
from .mask import Mask as Mask
from .mask import parse_mask as parse_mask
from .plotting import new_figure as new_figure
from .plotting import plot_basic_limit_function as plot_basic_limit_function
from .plotting import plot_limit_curve as plot_limit_curve
from .plotting import plot_refinement as plot_refinement
from .plotting import save_figure as save_figure
from .polynomials import approximation_order as approximation_order
from .polynomials import generation_degree as generation_degree
from .polynomials import reproduces as reproduces
from .polynomials import reproduction_degree as reproduction_degree
from .rational import format_rational as format_rational
from .rational import parse_rational as parse_rational
from .refine import Sequence as Sequence
from .refine import refine as refine
from .refine import refine_polygon as refine_polygon
from .regularity import Regularity as Regularity
from .regularity import holder_regularity as holder_regularity
from .regularity import regularity_bounds as regularity_bounds
from .rules import format_rules as format_rules
from .rules import parse_rules as parse_rules
from .shape import shape_preservation_order as shape_preservation_order
from .smoothness import SmoothnessCertificate as SmoothnessCertificate
from .smoothness import certify_smoothness as certify_smoothness
from .supremum import SampledFunction as SampledFunction
from .supremum import SupremumResult as SupremumResult
from .supremum import max_limit_error as max_limit_error
from .supremum import power_function as power_function

__version__: str
__all__: list[str]
_LAZY: dict[str, str]

def __dir__() -> list[str]: ...
