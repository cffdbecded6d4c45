"""The catalogue of proof obligations: one row per condition of the paper.

Each row has a stable id, the paper reference, the statement with its quantifier order
(a template filled with the design's numbers) and its checker.  Adding an obligation is
adding a row.  The state-feedback, observer and closed-loop obligations (spec.asr,
side.restrictive-rc, thm1..thm4, ctrl.nonblocking) are rows of the certify pipeline
(:mod:`relcheck.pipeline.certify`) because they need the synthesised controller.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from ..model.numbers import fmt
from . import def2, def3, side
from .output_condition import output_consistency
from .relation import monotone
from .context import CheckContext
from .result import Result


EXPLICIT_MAX_STATES = 2 * 10 ** 7


def explicit_fits(ctx: CheckContext, role: str) -> bool:
    """Whether the explicit engine's transition table is small enough to build here."""
    g = ctx.relation(role).grid
    return g.ncells * len(g.plant.modes) <= EXPLICIT_MAX_STATES


def _step(kind: str):
    """Engine dispatch for the step conditions.  ``symbolic``: the SMT lattice encoding.
    ``explicit``: the exact per-cell engine.  ``auto``: symbolic for weighted ∞ and 1
    norms of exact maps; the explicit engine first for the 2-norm (quadratic), a
    polyhedral norm (2k disjuncts per query) or a sampled map (the enclosure term), where
    its closed forms are 10–30× faster; and the other engine whenever one answers
    *unknown* (a verdict is never upgraded to holds without a decision)."""
    def run(ctx: CheckContext) -> Result:
        from .explicit import explicit_acasr_step, explicit_acsr_step
        sym = def3.acasr_step if kind == "acASR" else def2.acsr_step
        explicit = explicit_acasr_step if kind == "acASR" else explicit_acsr_step

        def exp(ctx):
            return explicit(ctx, executor=ctx.executor)
        role = "c" if kind == "acASR" else "o"
        engine = ctx.options.engine
        if engine == "symbolic":
            return sym(ctx)
        if engine == "explicit":
            return exp(ctx)
        rm = ctx.relation(role)
        explicit_first = (rm.rel.norm == "2" or not rm.norm.diagonal
                          or any(m.radius is not None for m in rm.plant.maps.values()))
        first, second = (exp, sym) if explicit_first else (sym, exp)
        if not explicit_fits(ctx, role):     # never materialise a huge lattice behind the user's back
            first, second = sym, None
        res = first(ctx)
        if res.verdict == "unknown" and second is not None:
            other = second(ctx)
            if other.verdict != "unknown":
                other.reason = (f"{res.engine} engine: unknown ({res.reason}); decided by the {other.engine} engine. "
                                + other.reason).strip()
                return other
        return res
    return run


@dataclass(frozen=True)
class Obligation:
    """One row of the catalogue: the stable id, the paper's reference (``"Def. 3, cond. 2"``),
    the statement template with its quantifier order, and the checker."""

    id: str
    reference: str
    statement: str                          # template, filled by :meth:`render`
    check: Callable[[CheckContext], Result]
    role: str = ""                          # c | o | "" (which relation's numbers to substitute)
    needs: tuple[str, ...] = ("c", "o")     # the relations the condition speaks about

    def render(self, ctx: CheckContext) -> str:
        """The statement with the design's κ, β, λ, norm and radius filled in."""
        vals = {}
        for role in ctx.roles:
            r = ctx.relation(role).rel
            vals.update({f"{role}_kappa": fmt(r.kappa), f"{role}_beta": fmt(r.beta), f"{role}_lambda": fmt(r.lam),
                         f"{role}_norm": {"inf": "∞", "1": "1", "2": "2"}[r.norm]})
            # the conclusion's radius is ρ(κ + βε + λd) with ρ(x) = scale·x + offset (R_X(x))
            trivial = r.scale == 1 and r.offset == 0
            vals[f"{role}_rho_l"] = "" if trivial else f"{fmt(r.scale)}·("
            vals[f"{role}_rho_r"] = "" if trivial else (")" + (f" + {fmt(r.offset)}" if r.offset else ""))
        return self.statement.format(**vals)

    def run(self, ctx: CheckContext) -> Result:
        """Check the obligation on ``ctx``: the checker's result with this row's id, reference
        and rendered statement."""
        res = self.check(ctx)
        res.id = self.id
        res.reference = self.reference
        res.statement = self.render(ctx)
        return res


CATALOGUE: tuple[Obligation, ...] = (
    Obligation("c.acasr.monotone", "Def. 3", "R(ε) ⊆ R(ε') for all {c_kappa} ≤ ε ≤ ε'",
               lambda ctx: monotone(ctx, "c", "c.acasr.monotone"), "c", ("c",)),
    Obligation("c.acasr.init", "Def. 3, cond. 1", "∀x̂0 ∈ X̂0 ∃x0 ∈ X0: (x̂0, x0) ∈ R_X({c_kappa})",
               def3.acasr_init, "c", ("c",)),
    Obligation("c.acasr.step", "Def. 3, cond. 2",
               "∀ε ≥ {c_kappa} ∀(x̂, x) ∈ R_X(ε) ∀û ∈ Û(x̂) ∃u ∈ U(x): (x̂, x, û, u) ∈ R(ε) ∧ "
               "∀x' ∈ r(x, u) ∃x̂' ∈ r̂(x̂, û): ‖x̂' − x'‖_{c_norm} ≤ {c_rho_l}{c_kappa} + {c_beta}·ε + {c_lambda}·d(û, u){c_rho_r}",
               _step("acASR"), "c", ("c",)),
    Obligation("o.acsr.monotone", "Def. 2", "Ř(ε) ⊆ Ř(ε') for all {o_kappa} ≤ ε ≤ ε'",
               lambda ctx: monotone(ctx, "o", "o.acsr.monotone"), "o"),
    Obligation("o.acsr.init", "Def. 2, cond. 1", "∀x0 ∈ X0 ∃x̌0 ∈ X̌0: (x0, x̌0) ∈ Ř_X({o_kappa})",
               def2.acsr_init, "o"),
    Obligation("o.acsr.step", "Def. 2, cond. 2",
               "∀ε ≥ {o_kappa} ∀(x, x̌) ∈ Ř_X(ε) ∀u ∈ U(x) ∃ǔ ∈ Ǔ(x̌): (x, x̌, u, ǔ) ∈ Ř(ε) ∧ "
               "∀x' ∈ r(x, u) ∃x̌' ∈ ř(x̌, ǔ): ‖x' − x̌'‖_{o_norm} ≤ {o_rho_l}{o_kappa} + {o_beta}·ε + {o_lambda}·ď(u, ǔ){o_rho_r}",
               _step("acSR"), "o"),
    Obligation("o.output-consistency", "Sec. 3, output condition",
               "∀ε ≥ {o_kappa} ∀x1, x2 ∈ X ∀x̌ ∈ X̌: (x1, x̌) ∈ Ř_X(ε) ∧ (x2, x̌) ∈ Ř_X(ε) ⇒ H(x1) = H(x2)",
               output_consistency, "o"),
    Obligation("side.d-bar", "eq. assum_map", "∀û ∈ Û ∀u ∈ U ∀ǔ ∈ Ǔ: d̄(û, ǔ) ≥ d(û, u) + ď(u, ǔ)", side.d_bar),
    Obligation("side.uniform-input-r", "eq. assum_R(epsilon)",
               "∀ε ≥ {c_kappa} ∀û ∈ Û ∃u ∈ U ∀(x̂, x) ∈ R_X(ε): û ∈ Û(x̂) ⇒ (x̂, x, û, u) ∈ R(ε)", side.uniform_input_r,
               "", ("c",)),
    Obligation("side.uniform-input-rcheck", "eq. assum_Rcheck(epsilon)",
               "∀ε ≥ {o_kappa} ∀u ∈ U ∃ǔ ∈ Ǔ ∀(x, x̌) ∈ Ř_X(ε): u ∈ U(x) ⇒ (x, x̌, u, ǔ) ∈ Ř(ε)",
               side.uniform_input_rcheck),
)

BY_ID = {o.id: o for o in CATALOGUE}


def run_obligations(ctx: CheckContext, only=None, progress=None) -> list[Result]:
    """Run the catalogue's obligations (or those in ``only``) in order."""
    out = []
    for ob in CATALOGUE:
        if only and ob.id not in only:
            continue
        if not set(ob.needs) <= set(ctx.roles):     # a state-feedback design has no o-relation
            continue
        if progress:
            progress(ob.id)
        out.append(ob.run(ctx))
    return out
