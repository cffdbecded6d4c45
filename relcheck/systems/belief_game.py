"""The belief safety game of the output-feedback controller (docs/semantics.md §4.3).

A belief is a controller state ``(bold-x̂_C, x̃)`` of :class:`relcheck.systems.controller.OFController`.
The objective is "never reach a blocking belief" (no candidate, or no input enabled for
all candidates):

    W = νZ. {q : ∃û_C enabled for all candidates of q ∀y': δ(q, û_C, y') ∈ Z}.

The graph is explored on the fly: only the (belief, input) pairs that the current choices
pick are expanded.  The game keeps what it explored (the graph, the losses and the order in
which they were found), so that later stages can

- choose among the inputs the certificate allows (:meth:`BeliefGame.winning`, used by
  :mod:`relcheck.systems.deployed` to determinise for a small machine), and
- explain a lost game (:meth:`BeliefGame.refutation`): for every input of a losing belief,
  a measurement that leads to a belief that lost earlier, down to blocking beliefs.

Game ids (:attr:`BeliefGame.keys`) are not the controller's ids: the controller renumbers
its reachable part (:attr:`OFController.game_of` maps back).
"""
from __future__ import annotations

from ..model.errors import LimitExceeded


class BeliefGame:
    """The explored belief graph and the solved safety game on it.

    ``expand(key, v) -> {y: key'}`` gives the successor beliefs of belief ``key`` under
    controller input ``v`` (one per measurement); ``options(key) -> [v]`` its commonly
    enabled inputs (empty for a blocking belief)."""

    def __init__(self, expand, options, cap: int):
        self._expand, self._options, self.cap = expand, options, cap
        self.keys: list = []            # game id -> belief key (frozenset of Ŝ_C indices, observer id)
        self.index: dict = {}
        self.graph: dict = {}           # gid -> {v: {y: gid'}}: the expanded pairs
        self.options: dict = {}         # gid -> commonly enabled inputs
        self.losing: dict = {}          # gid -> rank: the order in which losses were found
        self.losing_pair: dict = {}     # (gid, v) -> (y, gid'): the successor that lost first
        self.init_by_y: dict = {}       # y0 -> gid
        self.expansions = 0

    # ------------------------------------------------------------------ graph
    def intern(self, key) -> int:
        """The game id of the belief ``key`` (a new id when first seen; more than the cap of
        explored controller states is a :class:`LimitExceeded`)."""
        if key not in self.index:
            if len(self.keys) >= self.cap:
                raise LimitExceeded(f"controller state cap exceeded: more than {self.cap} explored controller states "
                                    f"(controller.observer_cap = {self.cap})")
            self.index[key] = len(self.keys)
            self.keys.append(key)
        return self.index[key]

    def opts(self, gid) -> list:
        """The inputs enabled for every candidate of belief ``gid`` (computed once)."""
        if gid not in self.options:
            self.options[gid] = list(self._options(self.keys[gid]))
        return self.options[gid]

    def succ(self, gid, v) -> dict:
        """δ(q, v, ·), expanding the pair when it is new."""
        per = self.graph.setdefault(gid, {})
        if v not in per:
            self.expansions += 1
            per[v] = {y: self.intern(k) for y, k in self._expand(self.keys[gid], v).items()}
        return per[v]

    def expanded(self, gid, v) -> bool:
        """Whether the pair (belief ``gid``, input ``v``) has been expanded."""
        return v in self.graph.get(gid, {})

    # ------------------------------------------------------------------ the game
    def pick(self, gid):
        """The first commonly enabled input not known to lose (None: the belief loses)."""
        return next((v for v in self.opts(gid) if (gid, v) not in self.losing_pair), None)

    def losing_choice(self, gid):
        """At a losing belief: the input whose losing successor lost first (the shortest
        way down to a blocking belief); None when the belief blocks."""
        opts = [v for v in self.opts(gid) if (gid, v) in self.losing_pair]
        return min(opts, key=lambda v: (self.losing[self.losing_pair[(gid, v)][1]], v), default=None)

    def choice(self, gid, play_losing: bool = False):
        """The input the controller plays at ``gid``: the first one not known to lose; with
        ``play_losing`` at a losing belief, the one whose successor lost first."""
        v = self.pick(gid)
        if v is None and play_losing and gid in self.losing:
            v = self.losing_choice(gid)
        return v

    def _mark(self, gid):
        self.losing[gid] = len(self.losing)

    def _propagate(self) -> bool:
        """Backward propagation of losses: a pair loses when a successor does, a belief
        when it has no input left.  True when something new lost."""
        changed, grew = False, True
        while grew:
            grew = False
            for gid, per in self.graph.items():
                for v, succ in per.items():
                    if (gid, v) in self.losing_pair:
                        continue
                    bad = next(((y, t) for y, t in sorted(succ.items()) if t in self.losing), None)
                    if bad is not None:
                        self.losing_pair[(gid, v)] = bad
                        grew = changed = True
                if gid not in self.losing and self.pick(gid) is None:
                    self._mark(gid)
                    grew = changed = True
        return changed

    def _explore(self, init, play_losing) -> bool:
        """Expand what the current choices reach from ``init``; True when a belief was
        found losing on the way."""
        todo, seen, changed = list(init), set(init), False
        while todo:
            gid = todo.pop(0)
            v = self.choice(gid, play_losing)
            if v is None:
                if gid not in self.losing:
                    self._mark(gid)
                    changed = True
                continue
            for t in self.succ(gid, v).values():
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
        return changed

    def solve(self, init) -> bool:
        """Solve the game from the initial beliefs ``init``: repeat exploring under the
        current choices and propagating the losses until the choices reach no losing
        belief or every initial belief loses.  Marking is sound: a belief is losing only
        when each of its inputs leads to a losing belief.  When an initial belief loses,
        the losing beliefs then also play (:meth:`losing_choice`) and the exploration is
        completed under those choices, so that the reachable part is a controller whose
        blocking beliefs are reachable.  Returns True when the game is won."""
        while True:
            changed = self._explore(init, False)
            changed = self._propagate() or changed
            if not changed or all(g in self.losing for g in init):
                break
        if not any(g in self.losing for g in init):
            return True
        while True:            # the game is lost: complete the losing controller
            changed = self._explore(init, True)
            changed = self._propagate() or changed
            if not changed:
                return False

    def solve_preferring(self, init, prefer, budget: int):
        """The game solved again with the inputs tried in the order ``prefer`` (the losses
        found so far stay valid: they do not depend on the order).  Returns the choice
        ``{gid: v}`` on the beliefs it reaches, or None when that needs more than
        ``budget`` new expansions or an initial belief loses."""
        rank = {v: i for i, v in enumerate(prefer)}
        start = self.expansions

        def pick(g):
            opts = sorted(self.opts(g), key=lambda v: (rank.get(v, len(rank)), v))
            return next((v for v in opts if (g, v) not in self.losing_pair), None)
        while True:
            todo, seen, changed = list(init), set(init), False
            while todo:
                g = todo.pop(0)
                v = pick(g)
                if v is None:
                    if g not in self.losing:
                        self._mark(g)
                        changed = True
                    continue
                if not self.expanded(g, v) and self.expansions - start >= budget:
                    return None
                for t in self.succ(g, v).values():
                    if t not in seen:
                        seen.add(t)
                        todo.append(t)
            changed = self._propagate() or changed
            if not changed:
                break
        if any(pick(g) is None for g in init):
            return None
        order, mark = list(dict.fromkeys(init)), set(init)
        k = 0
        while k < len(order):
            g = order[k]
            k += 1
            for t in self.graph[g][pick(g)].values():
                if t not in mark:
                    mark.add(t)
                    order.append(t)
        return {g: pick(g) for g in order}

    def reachable(self, init, play_losing: bool = False):
        """The beliefs reachable from ``init`` under the choices, in BFS order, with the
        first discovery ``{gid: (gid, v, y)}`` of each."""
        order, parent, mark, todo = [], {}, set(init), list(init)
        while todo:
            gid = todo.pop(0)
            order.append(gid)
            v = self.choice(gid, play_losing)
            if v is None:
                continue
            for y, t in sorted(self.graph[gid][v].items()):
                if t not in mark:
                    mark.add(t)
                    parent[t] = (gid, v, y)
                    todo.append(t)
        return order, parent

    def winning(self) -> dict:
        """The winning region of the explored graph with its allowed inputs:
        ``{gid: [v]}`` where v is expanded at gid and every successor is again in the
        region (greatest fixed point; beliefs never expanded are left out).  Any choice
        of allowed inputs from the initial beliefs stays in the region, so it is
        non-blocking."""
        region = {g: [v for v in per if (g, v) not in self.losing_pair] for g, per in self.graph.items()}
        region = {g: vs for g, vs in region.items() if vs}
        changed = True
        while changed:
            changed = False
            for g in list(region):
                keep = [v for v in region[g] if all(t in region for t in self.graph[g][v].values())]
                if keep != region[g]:
                    changed = True
                    if keep:
                        region[g] = keep
                    else:
                        del region[g]
        return {g: sorted(vs) for g, vs in region.items()}

    # ------------------------------------------------------------------ lost game
    def refutation(self, gid, limit: int = 200) -> list:
        """Why belief ``gid`` loses: the losing beliefs reachable from it along, for each
        of their inputs, the measurement of the successor that lost first, in the order
        the losses were found (blocking beliefs first).  Each entry is ``(gid, {v: (y,
        gid')})`` with ``{}`` for a blocking belief.  Ranks decrease along every entry,
        so the entries prove that every choice of inputs reaches a blocking belief.
        At most ``limit`` entries (the rest are dropped, the proof is then partial)."""
        seen, todo = {gid}, [gid]
        while todo:
            g = todo.pop()
            for v in self.opts(g):
                t = self.losing_pair[(g, v)][1]
                if t not in seen:
                    seen.add(t)
                    todo.append(t)
        out = []
        for g in sorted(seen, key=lambda g_: self.losing[g_])[:limit]:
            out.append((g, {v: self.losing_pair[(g, v)] for v in self.opts(g)}))
        return out

    def losing_path(self, gid) -> list:
        """One branch of :meth:`refutation`: ``[(gid, v, y)]`` following the fastest-losing
        input down to a blocking belief (the last step's gid blocks: ``v`` and ``y`` None)."""
        path = []
        while True:
            v = self.losing_choice(gid)
            if v is None:
                path.append((gid, None, None))
                return path
            y, t = self.losing_pair[(gid, v)]
            path.append((gid, v, y))
            gid = t
