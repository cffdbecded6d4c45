"""The explicit engine: an independent exact per-cell checker of the step conditions of
Defs. 2 and 3 for affine plants and grid abstractions.

It shares no encoding with the symbolic engine (:mod:`..def2`, :mod:`..def3`): the abstract
successors are read from the *built* finite system (:mod:`.tables`), and the plant side is
computed in closed form.  That independence is what the differential tests rely on.  The
quantifier order is the one of the definitions, with ρ(x) = scale·x + offset the radius of
R_X(x)::

    Def. 3 (acASR, from Ŝ to S), per mode m and abstract input û:
      ∀ε ∈ [κ, ε_max] ∀x̂ with û ∈ Û(x̂) ∀ξ: ‖W(ξ − x̂)‖ ≤ ρ(ε) ⇒ ∃u matched to û:
        ∀ plant edge e (target t) ∀w ∈ W ∃x̂' ∈ r̂(x̂, û) in mode t:
          ‖W(x̂' − (A_e ξ + B_e u + c_e + E_e w))‖ ≤ ρ(κ + βε + λ d(û, u))
    Def. 2 (acSR, from S to Š), per mode m and plant input u:
      ∀ε ∀x̌ ∀ξ: ‖W(ξ − x̌)‖ ≤ ρ(ε) ⇒ ∃ǔ matched to u with ǔ ∈ Ǔ(x̌):
        ∀e ∀w ∃x̌' ∈ ř(x̌, ǔ) in mode t: ‖W(A_e ξ + B_e u + c_e + E_e w − x̌')‖ ≤ ρ(κ' + β'ε + λ' ď(u, ǔ))

The modules, in the order of a check:

- :mod:`.tables`: successor tables and exact residuals (ξ = x̂ + δ; the problem of one cell
  depends on the cell only through its residuals);
- :mod:`.engine`: the per-group checker (expanding maps, failures that do not depend on ξ,
  one successor at a time, the rest jointly);
- :mod:`.closed_inf`, :mod:`.closed_one`, :mod:`.closed_two`: one successor in the ∞-norm
  (closed form), the 1-norm (vertex enumeration) and the 2-norm (exact NRA);
- :mod:`.closed_poly`: one successor for a polyhedral ∞-norm ‖v‖ = max_i |t_i·v| or an
  enclosed (sampled) map, per norm row, with the enclosure term d bounded under the
  symbolic engine's relaxation |ξ_j| ≤ M_j + e_j ρ(ε) (so both engines decide the same
  condition; a witness of the relaxation alone is undecided);
- :mod:`.expanding`: the expanding direction of a map whose induced norm exceeds β (for a
  polyhedral norm or an enclosure: the largest growth over the unit ball's vertices);
- :mod:`.joint`: several successors or matched inputs, one real-only query per signature;
- :mod:`.api`: :func:`explicit_acasr_step`, :func:`explicit_acsr_step` and the replay of
  every violation;
- :mod:`.tightest`: the closed-form tightest κ.

A model with algebraic numbers is moved to nearby rationals (δ scaled slightly inward, ε
and w clamped) and only reported once it replays exactly.  The enclosure term of a witness
is replayed with its exact bound (relcheck.obligations.replay); when only the relaxation
fails there, other witnesses are tried and then queries at single cells with the exact
bound, and otherwise the group is undecided.
"""
from .api import ROUTE_INF, ROUTE_LRA, ROUTE_NRA, ROUTE_ONE, ROUTE_POLY, explicit_acasr_step, explicit_acsr_step
from .errors import ExplicitUnsupported
from .tightest import explicit_tightest_kappa

__all__ = ["ExplicitUnsupported", "ROUTE_INF", "ROUTE_LRA", "ROUTE_NRA", "ROUTE_ONE", "ROUTE_POLY", "explicit_acasr_step",
           "explicit_acsr_step", "explicit_tightest_kappa"]
