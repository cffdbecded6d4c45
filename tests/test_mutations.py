"""Mutation check (issue 7): the shipped designs, mutated automatically, and the obligation
that must catch each mutation.

Each row takes a shipped design (relcheck/designs/*.toml), applies one mutation — a TOML
text edit, a ``dataclasses.replace`` on the loaded Design, or (for the missing-edge row) an
abstraction built from a plant with one edge removed — and runs the obligation that must
notice it.  ``flip`` rows assert that the obligation holds on the original and is violated
(with a replayed counterexample) on the mutant; ``fixes`` rows the reverse; ``stays`` rows
are mutations that must *not* change the verdict (a checker that flags everything is as
useless as one that flags nothing), each with the reason.
"""
from __future__ import annotations

import dataclasses
import re
from fractions import Fraction as F
from functools import lru_cache

import pytest

from relcheck.systems.abstraction import build_abstraction
from relcheck.model.design import Box, Edge, InitialState, InputMatching, Output
from relcheck.io.loader import _embedded_text, load_design, parse_design
from relcheck.obligations.catalogue import BY_ID, run_obligations
from relcheck.obligations.context import CheckContext, Options

PAPER, QUANT = "mizoguchi-ushio-2016", "quantized-inputs"


@lru_cache(maxsize=None)
def original(name):
    return load_design(name)


@lru_cache(maxsize=None)
def baseline(name) -> dict:
    return {r.id: r.verdict for r in run_obligations(CheckContext(original(name)))}


def test_baselines():
    """The unmutated verdicts the table starts from."""
    for name in (PAPER, QUANT):
        b = baseline(name)
        assert {k for k, v in b.items() if v != "holds"} == {"o.output-consistency"}, (name, b)


# --------------------------------------------------------------------- mutation helpers
def text_edit(pattern, repl, section):
    """A TOML text edit inside ``[section]`` (first match of ``pattern`` after its header)."""
    def mutate(name):
        text = _embedded_text(name)
        head = text.index(f"[{section}]")
        body = text[head:]
        new, n = re.subn(pattern, repl, body, count=1, flags=re.M)
        assert n == 1, (pattern, section)
        return CheckContext(parse_design(text[:head] + new, source=f"{name} (mutated)"))
    return mutate


def on_design(f):
    return lambda name: CheckContext(f(original(name)))


def rel(role, **kw):
    return on_design(lambda d: dataclasses.replace(d, relations={**d.relations, role: dataclasses.replace(d.relations[role], **kw)}))


def rel_f(role, f):
    return on_design(lambda d: dataclasses.replace(d, relations={**d.relations, role: f(d.relations[role])}))


def absn(role, f):
    def g(d):
        name = d.relations[role].abstraction
        return dataclasses.replace(d, abstractions={**d.abstractions, name: f(d.abstractions[name])})
    return on_design(g)


def plant(f):
    return on_design(lambda d: dataclasses.replace(d, plant=f(d.plant)))


def shift_initial(a):
    """Move every abstract initial state one lattice step (2η) along axis 0."""
    return dataclasses.replace(a, initial=tuple((m, (p[0] + 2 * a.eta[0],) + tuple(p[1:])) for m, p in a.initial))


def disturb_all(p):
    """Add an unmodelled disturbance w ∈ [−0.001, 0.001]ⁿ to every map."""
    n = p.n
    eye = tuple(tuple(F(int(i == j)) for j in range(n)) for i in range(n))
    box = Box((F(-1, 1000),) * n, (F(1, 1000),) * n)
    return dataclasses.replace(p, maps={k: dataclasses.replace(m, E=eye, W=box) for k, m in p.maps.items()})


def scale_A(factor):
    return lambda p: dataclasses.replace(p, maps={k: dataclasses.replace(m, A=tuple(tuple(a * factor for a in row) for row in m.A))
                                                  for k, m in p.maps.items()})


def abstraction_without_edge(edge: Edge):
    """The plant keeps every edge; both abstractions are built from a copy of the plant
    without ``edge``: a plant edge with no abstract counterpart (cannot be written in a
    design file, since the builder uses the plant's own edges).  Run undecomposed: the
    per-coordinate split of the step query assumes the abstraction has a successor for
    every plant edge, which holds for every abstraction built from a design."""
    def mutate(name):
        d = original(name)
        assert edge in d.plant.edges
        reduced = dataclasses.replace(d, plant=dataclasses.replace(d.plant, edges=tuple(e for e in d.plant.edges if e != edge)))
        ctx = CheckContext(d, Options(decompose=False, engine="symbolic"))
        ctx.__dict__["grids"] = {n: build_abstraction(reduced, n) for n in sorted({r.abstraction for r in d.relations.values()})}
        return ctx
    return mutate


def by_mode_swap(mode):
    """Explicit pairs: the identity on the plant's inputs, swapped in ``mode``."""
    def f(r):
        vals = [(F(4, 125),), (F(8, 125),)]
        ident = tuple((v, v) for v in vals)
        return dataclasses.replace(r, matching=InputMatching("pairs", ident, {mode: ((vals[0], vals[1]), (vals[1], vals[0]))}))
    return f


FLIP, STAYS, FIXES = "flip", "stays", "fixes"
E00_11 = Edge("00", "11", "lost")

# (design, mutation, obligation, expectation, mutate)
MUTATIONS = [
    # κ, β too small (TOML text edits)
    (PAPER, "c: κ 0.005 → 0.0049 (text)", "c.acasr.step", FLIP, text_edit(r"^kappa = 0\.005$", "kappa = 0.0049", "relations.c")),
    (PAPER, "o: κ' 0.05 → 0.049 (text)", "o.acsr.step", FLIP, text_edit(r"^kappa = 0\.05$", "kappa = 0.049", "relations.o")),
    (QUANT, "c: κ 0.005 → 0.0049 (text)", "c.acasr.step", FLIP, text_edit(r"^kappa = 0\.005$", "kappa = 0.0049", "relations.c")),
    (QUANT, "o: κ' 0.025 → 0.024 (text)", "o.acsr.step", FLIP, text_edit(r"^kappa = 0\.025$", "kappa = 0.024", "relations.o")),
    (PAPER, "c: β 0.5 → 0.4", "c.acasr.step", FLIP, rel("c", beta=F(2, 5))),
    (PAPER, "o: β' 0.5 → 0.4", "o.acsr.step", FLIP, rel("o", beta=F(2, 5))),
    (QUANT, "c: β 0.6 → 0.5", "c.acasr.step", FLIP, rel("c", beta=F(1, 2))),
    (QUANT, "o: β' 0.6 → 0.5", "o.acsr.step", FLIP, rel("o", beta=F(1, 2))),
    (PAPER, "plant: A × 1.1 (‖A‖∞ = 0.55 > β)", "c.acasr.step", FLIP, plant(scale_A(F(11, 10)))),
    (PAPER, "plant: A × 1.1 (‖A‖∞ = 0.55 > β')", "o.acsr.step", FLIP, plant(scale_A(F(11, 10)))),
    # norm: κ = η needs the ∞-norm (docs/semantics.md §1.1)
    (PAPER, "c: norm ∞ → 2", "c.acasr.step", FLIP, rel("c", norm="2")),
    (PAPER, "o: norm ∞ → 2", "o.acsr.step", FLIP, rel("o", norm="2")),
    # domain semantics
    (PAPER, "c-abstraction: block → drop", "c.acasr.step", FLIP, absn("c", lambda a: dataclasses.replace(a, out_of_domain="drop"))),
    # stays: the acSR step holding under block means no o-cell ever blocks (a blocked (x̌, ǔ) is
    # itself a violation, at ξ = x̌), so drop removes nothing.
    (PAPER, "o-abstraction: block → drop", "o.acsr.step", STAYS, absn("o", lambda a: dataclasses.replace(a, out_of_domain="drop"))),
    # stays: one mode and one edge, so a successor leaving the domain is the only successor
    # and drop disables the input exactly as block does.
    (QUANT, "c-abstraction: block → drop", "c.acasr.step", STAYS, absn("c", lambda a: dataclasses.replace(a, out_of_domain="drop"))),
    # tie rules
    # stays: rounding to the nearest lattice point costs at most η in the ∞-norm under every
    # tie rule; at the domain edges the paper's dynamics never produce a tie that changes blocking
    # in a way an acASR (∀ enabled û) or this acSR can notice.
    (PAPER, "c-abstraction ties: half-up → half-down", "c.acasr.step", STAYS, absn("c", lambda a: dataclasses.replace(a, ties="half-down"))),
    (PAPER, "o-abstraction ties: half-up → half-even", "o.acsr.step", STAYS, absn("o", lambda a: dataclasses.replace(a, ties="half-even"))),
    # dynamics the abstraction misses; a plant edge without an abstract counterpart
    (PAPER, "plant: unmodelled disturbance |w| ≤ 0.001", "c.acasr.step", FLIP, plant(disturb_all)),
    (PAPER, "plant: unmodelled disturbance |w| ≤ 0.001", "o.acsr.step", FLIP, plant(disturb_all)),
    (QUANT, "plant: unmodelled disturbance |w| ≤ 0.001", "c.acasr.step", FLIP, plant(disturb_all)),
    (QUANT, "plant: unmodelled disturbance |w| ≤ 0.001", "o.acsr.step", FLIP, plant(disturb_all)),
    (PAPER, "abstractions built without the edge 00 → 11", "c.acasr.step", FLIP, abstraction_without_edge(E00_11)),
    (PAPER, "abstractions built without the edge 00 → 11", "o.acsr.step", FLIP, abstraction_without_edge(E00_11)),
    # stays: removing a channel edge from the design removes it from the plant and from both
    # abstractions alike; the relations are still as claimed (a smaller channel automaton).
    (PAPER, "plant and abstractions without the edge 00 → 11", "c.acasr.step", STAYS,
     plant(lambda p: dataclasses.replace(p, edges=tuple(e for e in p.edges if e != E00_11)))),
    (PAPER, "plant and abstractions without the edge 00 → 11", "o.acsr.step", STAYS,
     plant(lambda p: dataclasses.replace(p, edges=tuple(e for e in p.edges if e != E00_11)))),
    # monotonicity
    (PAPER, "c: radius 1 − ε (scale −1, offset 1)", "c.acasr.monotone", FLIP, rel("c", scale=F(-1), offset=F(1))),
    (PAPER, "o: radius 1 − ε (scale −1, offset 1)", "o.acsr.monotone", FLIP, rel("o", scale=F(-1), offset=F(1))),
    (QUANT, "c: radius 1 − ε (scale −1, offset 1)", "c.acasr.monotone", FLIP, rel("c", scale=F(-1), offset=F(1))),
    (QUANT, "o: radius 1 − ε (scale −1, offset 1)", "o.acsr.monotone", FLIP, rel("o", scale=F(-1), offset=F(1))),
    # initial states
    (PAPER, "c-abstraction: initial state one cell off", "c.acasr.init", FLIP, absn("c", shift_initial)),
    (PAPER, "o-abstraction: initial state one cell off", "o.acsr.init", FLIP, absn("o", shift_initial)),
    (QUANT, "c-abstraction: initial state one cell off", "c.acasr.init", FLIP, absn("c", shift_initial)),
    (QUANT, "o-abstraction: initial state one cell off", "o.acsr.init", FLIP, absn("o", shift_initial)),
    (PAPER, "plant: starts in channel mode 10", "c.acasr.init", FLIP,
     plant(lambda p: dataclasses.replace(p, initial=(InitialState("10", point=(F(0), F(0))),)))),
    (PAPER, "plant: starts in channel mode 10", "o.acsr.init", FLIP,
     plant(lambda p: dataclasses.replace(p, initial=(InitialState("10", point=(F(0), F(0))),)))),
    (PAPER, "plant: ξ0 = (0.02, 0) (c-abstraction keeps x̂0 = 0)", "c.acasr.init", FLIP,
     plant(lambda p: dataclasses.replace(p, initial=(InitialState("00", point=(F(1, 50), F(0))),)))),
    # stays: |0.02| ≤ κ' = 0.05.
    (PAPER, "plant: ξ0 = (0.02, 0) (within κ' of x̌0 = 0)", "o.acsr.init", STAYS,
     plant(lambda p: dataclasses.replace(p, initial=(InitialState("00", point=(F(1, 50), F(0))),)))),
    # input matching and d̄
    (PAPER, "c: inputs swapped in mode 10 (by_mode)", "side.uniform-input-r", FLIP, rel_f("c", by_mode_swap("10"))),
    (PAPER, "o: inputs swapped in mode 01 (by_mode)", "side.uniform-input-rcheck", FLIP, rel_f("o", by_mode_swap("01"))),
    (PAPER, "c: d(û, u) = |û − u| with d̄ ≡ 0", "side.d-bar", FLIP, rel_f("c", lambda r: dataclasses.replace(r, d=dataclasses.replace(r.d, scale=F(1))))),
    (QUANT, "d̄ ≡ 0.2 → 0.19 (text)", "side.d-bar", FLIP, text_edit(r"offset = 0\.2 ", "offset = 0.19 ", "controller")),
    # the output map
    (PAPER, "H constant (= 0) in every mode", "o.output-consistency", FIXES,
     plant(lambda p: dataclasses.replace(p, outputs={m: Output.constant([0]) for m in p.modes}))),
    (QUANT, "H constant (= 0)", "o.output-consistency", FIXES,
     plant(lambda p: dataclasses.replace(p, outputs={m: Output.constant([0]) for m in p.modes}))),
]


def test_every_relation_obligation_is_caught_by_some_mutation():
    caught = {oid for _, _, oid, kind, _ in MUTATIONS if kind == FLIP}
    assert caught == set(BY_ID) - {"o.output-consistency"}   # already violated on both designs: see the FIXES rows


@pytest.mark.parametrize("name,what,oid,kind,mutate", MUTATIONS, ids=[f"{n}:{w}:{o}" for n, w, o, _, _ in MUTATIONS])
def test_mutation(name, what, oid, kind, mutate):
    before = baseline(name)[oid]
    ctx = mutate(name)
    r = BY_ID[oid].run(ctx)
    if kind == FLIP:
        assert before == "holds"
        assert r.verdict == "violated", f"{what}: {oid} still {r.verdict} {r.reason}"
        assert r.counterexample is not None and r.counterexample.replayed
    elif kind == FIXES:
        assert before == "violated"
        assert r.verdict == "holds", f"{what}: {oid} {r.verdict}"
    else:
        assert r.verdict == before, f"{what}: {oid} changed {before} → {r.verdict}"
