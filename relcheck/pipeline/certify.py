"""The certify pipeline: from a design to a certified (or refuted) output-feedback
controller, with every obligation's verdict and evidence.

Stages: abstractions → relation obligations (Defs. 2, 3, Sec. 3, side assumptions) →
synthesis of Ŝ_C → spec.asr, side.restrictive-rc, thm1 → observer → controller →
ctrl.nonblocking, thm2, thm3, thm4.  The overall verdict is that of thm4.closed-loop,
established by the theorem when every hypothesis holds, or directly (as for the paper,
whose output condition fails: docs/semantics.md §1.6); the report says which.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field

from ..obligations.catalogue import run_obligations
from ..obligations.context import CheckContext, Options
from ..obligations.plant_guarantee import check_plant_guarantee, plant_regions
from ..obligations.result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result
from .relations import Relations

HYPOTHESES = ("c.acasr.monotone", "c.acasr.init", "c.acasr.step", "o.acsr.monotone", "o.acsr.init", "o.acsr.step",
              "o.output-consistency", "side.d-bar", "side.uniform-input-r", "side.uniform-input-rcheck",
              "spec.asr", "side.restrictive-rc")

PAPER = {"observer_states": 10, "controller_states": 27,
         "claims": {"c": "(0.005, 0.5, 0)-acASR", "o": "(0.05, 0.5, 0)-acSR", "closed_loop": "(0.055, 0.5, 0)-acASR"}}


@dataclass
class Certification:
    """The outcome of :func:`certify`: the results in pipeline order, Ŝ_C, the controller,
    the overall verdict with its basis and failed stage (docs/semantics.md §5.5), sizes,
    tightest parameters, ``extra`` and the time (report.json: docs/report-schema.md)."""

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
    failed_stage: str | None = None      # "synthesis" | "construction" | "obligation"; None when certified
    figure_worker: object = field(default=None, repr=False)   # report_figures.FigureWorker, when started

    def result(self, oid):
        """The result of obligation ``oid`` (None when it was not run)."""
        return next((r for r in self.results if r.id == oid), None)


STATEMENTS = {
    "spec.asr": "R̂_C = {{(x̂_C, x̂, û_C, û) : x̂_C = x̂ ∧ û_C = û}} is an ASR from Ŝ_C to Ŝ: ∀(x̂_C, x̂) ∈ R̂_CX "
                "∀û_C ∈ Û_C(x̂_C) ∃û ∈ Û(x̂): (x̂_C, x̂, û_C, û) ∈ R̂_C ∧ ∀x̂' ∈ r̂(x̂, û) ∃x̂'_C ∈ r̂_C(x̂_C, û_C): (x̂'_C, x̂') ∈ R̂_CX",
    "side.restrictive-rc": "∀û_C ∈ Û_C ∃û ∈ Û ∀(x̂_C, x̂) ∈ R̂_CX: û_C ∈ Û_C(x̂_C) ⇒ (x̂_C, x̂, û_C, û) ∈ R̂_C",
    "thm1.state-feedback": "R_C(ε) = {{((x̂_C, x̂), x, (û_C, û), u) : (x̂, x, û, u) ∈ R(ε) ∧ (x̂_C, x̂) ∈ R̂_CX}} is a "
                           "({c_kappa}, {c_beta}, {c_lambda})-acASR from S_C = Ŝ_C ×_R̂C Ŝ to S",
    "ctrl.nonblocking": "every reachable controller state (bold-x̂_C, x̃) has û_C with r̂_C(x̂_C, û_C) ≠ ∅ for all x̂_C ∈ bold-x̂_C",
    "thm2.observer": "R'(ε) = {{(x, x̃, u, ǔ) : ∃x̌ ∈ x̃: (x, x̌, u, ǔ) ∈ Ř(ε)}} is a ({o_kappa}, {o_beta}, {o_lambda})-acSR "
                     "from (S, Y, H) to the reachable observer S̃, for ε ∈ [{o_kappa}, {eps2}]",
    "thm3.bold-rc": "bold-R_C(ε) is a ({k_sum}, {b_max}, {l_max})-acASR from bold-S_C to S̃ on the reachable controller",
    "thm4.closed-loop": "bar-R_C(ε) is a ({k_sum}, {b_max}, {l_max})-acASR from bar-S_C to (S, Y, H) on the reachable "
                        "controller, for ε1 ∈ [{c_kappa}, {eps1}], ε2 ∈ [{o_kappa}, {eps2}] (successors in the band)",
    "thm4.deployed": "bar-R_C(ε), relating x to a deployed state iff to one of its members, is a ({k_sum}, {b_max}, {l_max})-acASR "
                     "from the deployed controller to (S, Y, H), for ε1 ∈ [{c_kappa}, {eps1}], ε2 ∈ [{o_kappa}, {eps2}] "
                     "(successors in the band)",
    "ctrl.nonblocking.deployed": "every reachable deployed state applies an input û_C with r̂_C(x̂_C, û_C) ≠ ∅ for all "
                                 "candidates x̂_C of each of its members",
}


def _fill_statements(cert):
    from ..model.numbers import fmt
    c = cert.ctx.relation("c").rel
    o = cert.ctx.relation("o").rel if "o" in cert.ctx.roles else c      # (a state-feedback design: unused)
    K = cert.controller
    vals = {"c_kappa": fmt(c.kappa), "c_beta": fmt(c.beta), "c_lambda": fmt(c.lam), "o_kappa": fmt(o.kappa),
            "o_beta": fmt(o.beta), "o_lambda": fmt(o.lam), "k_sum": fmt(c.kappa + o.kappa),
            "b_max": fmt(max(c.beta, o.beta)), "l_max": fmt(max(c.lam, o.lam)),
            "eps1": fmt(K.eps1) if K else "?", "eps2": fmt(K.eps2) if K else "?"}
    for r in cert.results:
        if not r.statement and r.id in STATEMENTS:
            r.statement = STATEMENTS[r.id].format(**vals)


def certify(design, options: Options | None = None, progress=None, tightest: bool = True, jobs: int = 1,
            figures_dir=None, executor=None) -> Certification:
    """The whole pipeline (see the module docstring); ``jobs`` worker processes for the
    independent work (the tightest κ in the background, the closed-loop queries, and with
    ``figures_dir`` the report's figures, drawn there by a forked worker)."""
    pending: list = []           # forked helpers: the relation obligations, the figure worker
    try:
        cert = _certify(design, options, progress, tightest, jobs, pending, figures_dir, executor)
    except BaseException:        # an error or Ctrl-C: stop the helpers, do not wait for them
        for helper in pending:
            helper.cancel()
        raise
    for helper in pending:
        if isinstance(helper, Relations):
            helper.join()        # the relation results go first in cert.results
    return cert


def _certify(design, options, progress, tightest, jobs, pending_out, figures_dir=None, executor=None) -> Certification:
    from .output_feedback import output_feedback
    from ..obligations.finite import check_restrictive_rc, check_spec_asr
    from ..obligations.thm1 import composed_reachable, thm1_state_feedback
    from ..runtime.executor import make_executor, ships_tasks
    ex = executor or make_executor(jobs)       # executor: relcheck.runtime.executor.Executor (--executor)
    shards = ships_tasks(ex)                   # Dask: the sharded work goes there, nothing forks beside its client
    t0 = time.perf_counter()
    if shards and hasattr(ex, "prepare"):      # a LocalCluster's imports now, before the figure worker's fork
        ex.prepare()                           # (its start comes after that fork)
    say = progress or (lambda *a, **k: None)
    ctx = CheckContext(design, options or Options())
    cert = Certification(design, ctx)
    enclosures = {name: {"tau": str(m.source.tau), "width": str(m.source.width())}
                  for name, m in design.plant.maps.items() if m.source is not None}
    cert.extra.update({"enclosures": enclosures} if enclosures else {})    # docs/semantics.md §1.13
    say("building abstractions", stage="abstractions")
    ctx.grids   # build the abstractions now (progress reports the stage)
    cg = ctx.relation("c").grid
    say("relation obligations", stage="obligations")
    state_feedback = "o" not in ctx.roles         # no measurement channel: Thm. 1 is the conclusion
    # o.acsr.init decides whether the observer has an initial state: needed now
    init_o = None if state_feedback else run_obligations(ctx, only=["o.acsr.init"])[0]
    # on Dask a task sent once the cluster is up (relcheck.pipeline.relations)
    rel = Relations(cert, tightest, jobs, say, ex if shards else None)
    pending_out.append(rel)
    if jobs <= 1 and not shards:
        rel.join()
    say("Ŝ_C", stage="synthesis")
    spec = design.controller.specification
    _spec_controller(cert, ctx, cg, spec)
    if cert.sc is None or cert.sc.n_states == 0:
        why = "no specification or automaton" if cert.sc is None else \
            f"the specification is unrealisable from the initial states (losing: {cert.synthesis.losing_initial.tolist()})"
        cert.results.append(Result("spec.asr", "Thm. 1 hyp.", "", UNKNOWN, 0, 0, "finite", "", reason=why))
        cert.verdict, cert.basis, cert.failed_stage = UNKNOWN, why, "synthesis"
        cert.seconds = time.perf_counter() - t0
        return cert
    for f in (check_spec_asr, check_restrictive_rc):
        say(f.__name__, stage="synthesis")
        cert.results.append(f(cert.sc, cg))

    def thm1():                    # after the relation obligations are in (it uses c.acasr.*)
        tw = time.perf_counter()
        rel.join()
        if time.perf_counter() - tw > 0.2 and not shards:
            say(f"relation obligations: waited {time.perf_counter() - tw:.1f} s for the background worker",
                stage="obligations")
        i = next(k for k, r in enumerate(cert.results) if r.id == "side.restrictive-rc")
        cert.results.insert(i + 1, thm1_state_feedback(ctx, cert))
    if state_feedback:
        thm1()
        _plant_level(cert, ctx, spec, say)
        _state_feedback(cert, cg, composed_reachable)
        _plant_verdict(cert, spec)
        cert.seconds = time.perf_counter() - t0
        return cert
    say("observer and controller", stage="output feedback")
    if init_o.verdict == VIOLATED:
        thm1()
        return _no_initial_state(cert, init_o, t0)
    if figures_dir is not None and jobs > 1:
        from ..io.report_figures import FigureWorker
        cert.figure_worker = FigureWorker(cert, figures_dir)
        pending_out.append(cert.figure_worker)
    if shards:      # after the last fork: a LocalCluster starts in a helper thread while the controller is built
        ex.start(wait=False)
        rel.send()  # the relation obligations: a task sent by that thread once the cluster is up

    def with_relations(K):         # the figure worker gets the relation results with K
        thm1()
        if cert.figure_worker is not None:
            cert.figure_worker.send_beliefs(K, cert)

    def built(K):                  # on Dask, if the relations' task still runs, after thm4
        cert.controller = K
        if not shards or rel.ready():
            with_relations(K)
    K, closed = output_feedback(ctx, cert.sc, jobs=jobs, say=say, on_controller=built, executor=ex)
    cert.results += closed.values()
    if cert.result("thm1.state-feedback") is None:
        with_relations(K)
    t4 = closed["thm4.closed-loop"]
    if t4.verdict == HOLDS:
        say("thm4 for every ε", stage="closed loop")
        _every_epsilon(cert, K, ex, shards)
    nb = cert.result("ctrl.nonblocking")
    _plant_level(cert, ctx, spec, say)
    _fill_statements(cert)
    _verdict(cert, K, t4, nb)
    _plant_verdict(cert, spec)
    cert.sizes = _sizes(cert, K, cg, composed_reachable)
    if getattr(K, "deploy_stats", None):
        cert.extra["deployed"] = K.deploy_stats
    cert.seconds = time.perf_counter() - t0
    return cert


def _no_initial_state(cert, init_o, t0):
    """No o-abstract initial state is related to a plant initial state: the observer has
    no initial state, so bar-R_C's initial condition (Def. 3, cond. 1) fails."""
    cert.results.append(Result("thm4.closed-loop", "Thm. 4 (eq. def_bf_RCbar(epsilon))", "", VIOLATED, 0, 0, "exact",
                               "initial condition", Counterexample(init_o.counterexample.data,
                               "no initial controller state: " + init_o.counterexample.summary, replayed=True)))
    cert.verdict, cert.basis = VIOLATED, "the initial condition of thm4.closed-loop fails (o.acsr.init)"
    cert.failed_stage = "obligation"
    _fill_statements(cert)
    cert.seconds = time.perf_counter() - t0
    return cert


def _spec_controller(cert, ctx, cg, spec):
    """Ŝ_C: the design's automaton, or synthesised from the specification (on the regions
    shrunk by the certified bound when ``guarantee = "plant"``: docs/semantics.md §1.15)."""
    from ..obligations.plant_guarantee import effective_spec
    from ..synthesis.fixpoints import build_sc, load_controller, synthesize_spec
    if ctx.design.controller.automaton:
        cert.sc = load_controller(ctx.design.controller.automaton, cg)
        cert.extra["sc_source"] = ctx.design.controller.automaton
    elif spec is not None:
        cert.synthesis = synthesize_spec(cg, effective_spec(ctx, spec))
        cert.sc = build_sc(cg, cert.synthesis)
        cert.extra["sc_source"] = f"synthesised ({spec.kind})"


def _plant_level(cert, ctx, spec, say):
    """spec.plant and extra.plant_guarantee: what the specification's regions promise the
    real plant (relcheck.obligations.plant_guarantee)."""
    if spec is None or cert.synthesis is None:
        return
    say("the specification on the real plant", stage="closed loop")
    cert.extra["plant_guarantee"] = plant_regions(ctx, spec)
    r = check_plant_guarantee(ctx, cert, _closed_loop_run(ctx, cert) if cert.controller is not None else None)
    r.statement = ("every real closed-loop run meets the written regions of the specification "
                   f"(guarantee = {spec.guarantee!r}: the synthesis used the regions "
                   + ("shrunk by the certified bound)" if spec.guarantee == "plant" else "as written)"))
    # with the lattice guarantee the certificate does not claim spec.plant: it is advice
    # on what the regions mean for the real plant, never part of the verdict
    r.details["part_of_verdict"] = spec.guarantee == "plant"
    cert.results.append(r)


def _closed_loop_run(ctx, cert):
    """One exact run of the output-feedback closed loop per seed (relcheck.pipeline.simulate;
    every other seed with sensor dropouts), for spec.plant's search of a leaving run."""
    from .simulate import MonitorViolation, simulate

    def run(seed, steps):
        try:
            tr = simulate(ctx.design, cert.controller, steps=steps, seed=seed, dropout_rate=0.2 if seed % 2 else 0.0)
        except MonitorViolation:
            return None
        return [(r.mode, r.xi) for r in tr.records]
    return run


def _plant_verdict(cert, spec):
    """With ``guarantee = "plant"`` the certificate promises the written regions for the
    real plant: spec.plant is part of the verdict."""
    r = cert.result("spec.plant")
    if spec is None or spec.guarantee != "plant" or r is None or cert.verdict != "certified" or r.verdict == HOLDS:
        return
    cert.verdict = VIOLATED if r.verdict == VIOLATED else UNKNOWN
    cert.failed_stage = "obligation"
    cert.basis = f"spec.plant is {r.verdict}: " + (r.counterexample.summary if r.counterexample else r.reason)


def _state_feedback(cert, cg, composed_reachable):
    """The verdict of a state-feedback design (no o-relation): thm1.state-feedback, on
    S_C = Ŝ_C ×_R̂C Ŝ (docs/semantics.md §5.1)."""
    _fill_statements(cert)
    t1 = cert.result("thm1.state-feedback")
    how = "by Thm. 1" if t1.engine == "theorem" else "directly on S_C's reachable part"
    if t1.verdict == HOLDS:
        cert.verdict = "certified"
        cert.basis = f"state feedback (the design has no o-relation): thm1.state-feedback holds ({how})"
    else:
        cert.verdict = VIOLATED if t1.verdict == VIOLATED else UNKNOWN
        cert.failed_stage = "obligation"
        cert.basis = f"state feedback: thm1.state-feedback is {t1.verdict}" + (f" ({t1.reason})" if t1.reason else "")
    cert.sizes = {
        "c_abstraction_states": cg.system.n_states, "c_abstraction_transitions": cg.system.n_transitions,
        "spec_states": cert.sc.n_states, "spec_transitions": cert.sc.n_transitions,
        "composed_states": composed_reachable(cert.sc, cg)[2],
        "winning_states": cert.synthesis.n_winning if cert.synthesis is not None else None,
    }


def _every_epsilon(cert, K, ex, shards):
    """thm4 and thm2 without the band (report.json's extra.thm4_every_epsilon and
    extra.thm2_every_epsilon); on Dask thm2's shards are sent from a thread meanwhile."""
    from ..obligations import thm2, thm4
    from ..runtime.executor import Threaded
    ctx = cert.ctx
    t2bg = None
    if shards:
        K.observer.close()         # (closed already) nothing changes it while thm2 runs beside thm4
        t2bg = Threaded(lambda: thm2.thm2_observer(ctx, K.observer, band=False, executor=ex))
    t4all = thm4.thm4_closed_loop(ctx, K, band=False, executor=ex)
    cert.extra["thm4_every_epsilon"] = {"verdict": t4all.verdict,
                                        "counterexample": t4all.counterexample.to_json() if t4all.counterexample else None,
                                        "reason": t4all.reason}
    t2all = t2bg.result() if t2bg is not None else thm2.thm2_observer(ctx, K.observer, band=False, executor=ex)
    cert.extra["thm2_every_epsilon"] = {"verdict": t2all.verdict,
                                        "counterexample": t2all.counterexample.to_json() if t2all.counterexample else None}


def _sizes(cert, K, cg, composed_reachable) -> dict:
    """report.json's sizes (docs/report-schema.md)."""
    obs_used = sorted({b for _, b in K.states})
    return {
        "c_abstraction_states": cg.system.n_states, "c_abstraction_transitions": cg.system.n_transitions,
        "o_abstraction_states": cert.ctx.relation("o").grid.system.n_states,
        "spec_states": cert.sc.n_states, "spec_transitions": cert.sc.n_transitions,
        "composed_states": composed_reachable(cert.sc, cg)[2],
        "winning_states": cert.synthesis.n_winning if cert.synthesis is not None else None,
        "observer_states": len(obs_used), "observer_states_all_inputs": None,
        "controller_states": len(K.states),
        "deployed_controller_states": K.deployed.n_states if getattr(K, "deployed", None) is not None else None,
        "max_observer_candidates": max(len(K.observer.beliefs[b]) for b in obs_used),
        "max_controller_candidates": max(len(c) for c, _ in K.states),
    }


DEPLOYED = ("thm4.deployed", "ctrl.nonblocking.deployed")


def _verdict(cert, K, t4, nb):
    """The overall verdict (docs/semantics.md §5.5): certified when thm4.closed-loop,
    ctrl.nonblocking and, for the deployed controller, thm4.deployed and
    ctrl.nonblocking.deployed hold; a lost belief game is a failure of the construction
    (``failed_stage``), with its witness in ``extra.belief_game``."""
    from ..obligations.nonblocking import belief_game_witness
    failing = [r.id for r in cert.results if r.id not in ("thm4.closed-loop", "spec.plant") and r.verdict != HOLDS]
    deployed = [cert.result(i) for i in DEPLOYED]
    witness = belief_game_witness(K)
    if witness is not None:
        cert.extra["belief_game"] = witness
        cert.verdict, cert.failed_stage = VIOLATED, "construction"
        cert.basis = witness["summary"] + (" (witness in extra.belief_game; ctrl.nonblocking is violated on the "
                                           "controller that plays the losing inputs)" if nb.verdict == VIOLATED else
                                           " (witness in extra.belief_game)")
        return
    final = [t4, nb] + deployed
    if all(r is not None and r.verdict == HOLDS for r in final):
        cert.verdict = "certified"
        cert.basis = ("by Thm. 4: every hypothesis and intermediate theorem instance holds, and the conclusion was also "
                      "checked directly" if not failing else
                      "directly: thm4.closed-loop was checked on the reachable controller because these do not hold: "
                      + ", ".join(f"{i} ({cert.result(i).verdict})" for i in failing))
        cert.basis += "; the deployed controller is certified by thm4.deployed"
        return
    cert.failed_stage = "obligation"
    bad = next((r for r in final if r is not None and r.verdict == VIOLATED), None)
    if bad is not None:
        cert.verdict = VIOLATED
        cert.basis = {"thm4.closed-loop": "thm4.closed-loop is violated",
                      "ctrl.nonblocking": "the controller blocks (ctrl.nonblocking)",
                      "thm4.deployed": "thm4.deployed is violated (the deployed controller)",
                      "ctrl.nonblocking.deployed": "the deployed controller blocks (ctrl.nonblocking.deployed)"}[bad.id]
        return
    undecided = next((r for r in final if r is not None and r.verdict != HOLDS), None)
    cert.verdict = UNKNOWN
    cert.basis = (undecided.reason or f"{undecided.id} could not be decided") if undecided is not None else \
        "the deployed controller was not built"
