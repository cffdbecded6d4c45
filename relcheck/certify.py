"""The certify pipeline: from a design to a certified (or refuted) output-feedback
controller, with every obligation's verdict and evidence.

Stages: abstractions → relation obligations (Defs. 2, 3, Sec. 3, side assumptions) →
synthesis of Ŝ_C → spec.asr, side.restrictive-rc, thm1 → observer → controller →
ctrl.nonblocking, thm2, thm3, thm4.  The overall verdict is that of thm4.closed-loop,
established by the theorem when every hypothesis holds, or directly (as for the paper,
whose output condition fails: READING.md, decision 6); the report says which.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

from .obligations.catalogue import run_obligations
from .obligations.context import CheckContext, Options
from .obligations.result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result

HYPOTHESES = ("c.acasr.monotone", "c.acasr.init", "c.acasr.step", "o.acsr.monotone", "o.acsr.init", "o.acsr.step",
              "o.output-consistency", "side.d-bar", "side.uniform-input-r", "side.uniform-input-rcheck",
              "spec.asr", "side.restrictive-rc")

PAPER = {"observer_states": 10, "controller_states": 27,
         "claims": {"c": "(0.005, 0.5, 0)-acASR", "o": "(0.05, 0.5, 0)-acSR", "closed_loop": "(0.055, 0.5, 0)-acASR"}}


@dataclass
class Certification:
    design: object
    ctx: CheckContext
    results: list = field(default_factory=list)
    synthesis: object = None
    sc: object = None
    controller: object = None
    verdict: str = UNKNOWN
    basis: str = ""
    sizes: dict = field(default_factory=dict)
    parameters: dict = field(default_factory=dict)
    extra: dict = field(default_factory=dict)
    seconds: float = 0.0

    def result(self, oid):
        return next((r for r in self.results if r.id == oid), None)


def _thm1(ctx, cert) -> Result:
    """Thm. 1: R_C(ε) (eq. R_C(epsilon)) is a (κ,β,λ)-acASR from S_C = Ŝ_C ×_{R̂_C} Ŝ to S.
    By Thm. 1 when spec.asr and c.acasr.* hold; otherwise the c-relation step is
    re-checked on S_C's reachable (state, input) pairs only."""
    t0 = time.perf_counter()
    res = _thm1_verdict(cert)
    res.seconds = time.perf_counter() - t0
    return res


def _thm1_verdict(cert) -> Result:
    from fractions import Fraction
    ref = "Thm. 1 (eq. R_C(epsilon))"
    hyp = [cert.result(i) for i in ("spec.asr", "c.acasr.init", "c.acasr.step", "c.acasr.monotone")]
    if all(h is not None and h.verdict == HOLDS for h in hyp):
        return Result("thm1.state-feedback", ref, "", HOLDS, 0, 0, "theorem",
                      "by Thm. 1: spec.asr and c.acasr.{monotone,init,step} hold")
    step = cert.result("c.acasr.step")
    if step is not None and step.verdict == VIOLATED and cert.sc is not None:
        ce = step.counterexample
        g = cert.ctx.relation("c").grid
        sid = g.state_id(ce.data["mode"], tuple(ce.data["cell"]["index"]))
        j = list(map(tuple, g.inputs)).index(tuple(Fraction(x) for x in ce.data["abstract_input"]))
        if sid in cert.sc.states and j in cert.sc.system().enabled(cert.sc.states.index(sid)):
            return Result("thm1.state-feedback", ref, "", VIOLATED, 0, 0, "symbolic",
                          "the c-relation counterexample lies on a reachable (state, input) pair of S_C",
                          Counterexample({**ce.data, "in_S_C": True}, "on S_C: " + ce.summary, replayed=ce.replayed))
    return Result("thm1.state-feedback", ref, "", UNKNOWN, 0, 0, "theorem",
                  reason="a hypothesis of Thm. 1 fails or is unknown and no counterexample on S_C was found")


def certify(design, options: Options | None = None, progress=None, tightest: bool = True, jobs: int = 1) -> Certification:
    from .controller import build_controller
    from .obligations import closed_loop as cl
    from .obligations.finite import check_restrictive_rc, check_spec_asr
    from .synthesis import build_sc, load_controller, synthesize_spec
    from .executor import make_executor
    ex = make_executor(jobs)
    t0 = time.perf_counter()
    say = progress or (lambda *a, **k: None)
    ctx = CheckContext(design, options or Options())
    cert = Certification(design, ctx)
    say("building abstractions", stage="abstractions")
    grids = ctx.grids
    cg = ctx.relation("c").grid
    say("relation obligations", stage="obligations")
    cert.results += run_obligations(ctx, progress=lambda i: say(i))
    if tightest:
        from .obligations.tightest import tightest_parameters
        say("tightest κ", stage="parameters")
        cert.parameters = tightest_parameters(ctx)
    say("Ŝ_C", stage="synthesis")
    spec = design.controller.specification
    if design.controller.automaton:
        cert.sc = load_controller(design.controller.automaton, cg)
        cert.extra["sc_source"] = design.controller.automaton
    elif spec is not None:
        cert.synthesis = synthesize_spec(cg, spec)
        cert.sc = build_sc(cg, cert.synthesis)
        cert.extra["sc_source"] = f"synthesised ({spec.kind})"
    stat = {r.id: r for r in cert.results}
    if cert.sc is None or cert.sc.n_states == 0:
        why = "no specification or automaton" if cert.sc is None else \
            f"the specification is unrealisable from the initial states (losing: {cert.synthesis.losing_initial.tolist()})"
        cert.results.append(Result("spec.asr", "Thm. 1 hyp.", "", UNKNOWN, 0, 0, "finite", "", reason=why))
        cert.verdict, cert.basis = UNKNOWN, why
        cert.seconds = time.perf_counter() - t0
        return cert
    for f in (check_spec_asr, check_restrictive_rc):
        say(f.__name__, stage="synthesis")
        cert.results.append(f(cert.sc, cg))
    cert.results.append(_thm1(ctx, cert))
    say("observer and controller", stage="output feedback")
    K = build_controller(ctx, cert.sc)
    cert.controller = K
    say("ctrl.nonblocking", stage="closed loop")
    cert.results.append(cl.ctrl_nonblocking(ctx, K))
    say("thm2.observer", stage="closed loop")
    cert.results.append(cl.thm2_observer(ctx, K.observer, executor=ex))
    say("thm3.bold-rc", stage="closed loop")
    cert.results.append(cl.thm3_bold_rc(ctx, K))
    say("thm4.closed-loop", stage="closed loop")
    t4 = cl.thm4_closed_loop(ctx, K, executor=ex)
    cert.results.append(t4)
    if t4.verdict == HOLDS:
        say("thm4 for every ε", stage="closed loop")
        t4all = cl.thm4_closed_loop(ctx, K, band=False, executor=ex)
        cert.extra["thm4_every_epsilon"] = {"verdict": t4all.verdict,
                                            "counterexample": t4all.counterexample.to_json() if t4all.counterexample else None,
                                            "reason": t4all.reason}
        t2all = cl.thm2_observer(ctx, K.observer, band=False, executor=ex)
        cert.extra["thm2_every_epsilon"] = {"verdict": t2all.verdict,
                                            "counterexample": t2all.counterexample.to_json() if t2all.counterexample else None}
    nb = cert.result("ctrl.nonblocking")
    hyp_ok = all(cert.result(h) is not None and cert.result(h).verdict == HOLDS for h in HYPOTHESES)
    if t4.verdict == HOLDS and nb.verdict == HOLDS:
        cert.verdict = "certified"
        cert.basis = ("by Thm. 4: every hypothesis holds" if hyp_ok else
                      "directly: thm4.closed-loop was checked on the reachable controller because a hypothesis fails ("
                      + ", ".join(h for h in HYPOTHESES if cert.result(h) and cert.result(h).verdict != HOLDS) + ")")
    elif t4.verdict == VIOLATED or nb.verdict == VIOLATED:
        cert.verdict = VIOLATED
        cert.basis = "thm4.closed-loop is violated" if t4.verdict == VIOLATED else "the controller blocks (ctrl.nonblocking)"
    else:
        cert.verdict, cert.basis = UNKNOWN, t4.reason or "thm4.closed-loop could not be decided"
    obs_used = sorted({b for _, b in K.states})
    cert.sizes = {
        "c_abstraction_states": cg.system.n_states, "c_abstraction_transitions": cg.system.n_transitions,
        "o_abstraction_states": ctx.relation("o").grid.system.n_states,
        "spec_states": cert.sc.n_states, "spec_transitions": cert.sc.n_transitions,
        "winning_states": cert.synthesis.n_winning if cert.synthesis is not None else None,
        "observer_states": len(obs_used), "observer_states_all_inputs": None,
        "controller_states": len(K.states),
        "max_observer_candidates": max(len(K.observer.beliefs[b]) for b in obs_used),
        "max_controller_candidates": max(len(c) for c, _ in K.states),
    }
    cert.seconds = time.perf_counter() - t0
    return cert
