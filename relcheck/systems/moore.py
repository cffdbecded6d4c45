"""Deterministic Moore machines with partial transitions, and their minimisation by
Hopcroft's partition refinement (docs/deployment.md §2).

A machine has states ``0..n-1``, an output ``out[s]`` (any hashable label) per state, and
partial transitions ``trans[s] = {letter: s'}``.  A missing transition is read as a move to
an implicit sink with an output of its own, so two states are equivalent iff they have the
same output and, for every letter, either both have no transition or their successors are
equivalent.  :func:`minimise` computes this coarsest stable partition in
O(|Σ| · n log n) (Hopcroft 1971, "process the smaller half"), then keeps the classes
reachable from the given initial states.
"""
from __future__ import annotations


class _Partition:
    """A refinable partition of ``0..n-1``: the elements of block b are
    ``elems[start[b]:end[b]]``; marking moves an element to the front of its block."""

    def __init__(self, blocks):
        self.elems, self.start, self.end = [], [], []
        self.block_of = {}
        for b, members in enumerate(blocks):
            self.start.append(len(self.elems))
            for s in members:
                self.block_of[s] = b
                self.elems.append(s)
            self.end.append(len(self.elems))
        self.pos = {s: i for i, s in enumerate(self.elems)}
        self.marked = [0] * len(blocks)

    def size(self, b) -> int:
        """The number of states in block ``b``."""
        return self.end[b] - self.start[b]

    def members(self, b):
        """The states of block ``b``."""
        return self.elems[self.start[b]:self.end[b]]

    def mark(self, s) -> int:
        """Mark state ``s`` in its block (moved into the block's marked prefix); returns the block."""
        b = self.block_of[s]
        i, j = self.pos[s], self.start[b] + self.marked[b]
        if i >= j:                       # not marked yet: swap into the marked prefix
            t = self.elems[j]
            self.elems[i], self.elems[j] = t, s
            self.pos[t], self.pos[s] = i, j
            self.marked[b] += 1
        return b

    def split(self, b):
        """Split the marked prefix of block b off into a new block (None when all or none
        of b is marked); clears the marks."""
        k = self.marked[b]
        self.marked[b] = 0
        if k == 0 or k == self.size(b):
            return None
        nb = len(self.start)
        self.start.append(self.start[b])
        self.end.append(self.start[b] + k)
        self.marked.append(0)
        self.start[b] += k
        for s in self.elems[self.start[nb]:self.end[nb]]:
            self.block_of[s] = nb
        return nb


def coarsest_partition(out, trans) -> list[int]:
    """The block of each state in the coarsest partition that respects the outputs and is
    stable under every letter (the Myhill–Nerode equivalence of the Moore machine).
    Hopcroft's algorithm on the machine completed with a sink."""
    n = len(out)
    sink = n
    letters = sorted({a for t in trans for a in t}, key=repr)
    # the initial partition: by output; the sink alone
    by_out: dict = {}
    for s in range(n):
        by_out.setdefault(out[s], []).append(s)
    blocks = list(by_out.values()) + [[sink]]
    P = _Partition(blocks)
    inv = {a: {} for a in letters}       # letter -> target -> sources (the sink included)
    for s in range(n + 1):
        t_s = trans[s] if s < n else {}
        for a in letters:
            inv[a].setdefault(t_s.get(a, sink), []).append(s)
    # every block but a largest one, for every letter, is a splitter
    largest = max(range(len(blocks)), key=P.size)
    work = [(b, a) for b in range(len(blocks)) if b != largest for a in letters]
    pending = set(work)
    while work:
        b, a = work.pop()
        pending.discard((b, a))
        touched = []
        for t in P.members(b):
            for s in inv[a].get(t, ()):
                c = P.block_of[s]
                if P.marked[c] == 0:
                    touched.append(c)
                P.mark(s)
        for c in touched:
            nb = P.split(c)
            if nb is None:
                continue
            for a2 in letters:
                if (c, a2) in pending:
                    pending.add((nb, a2))
                    work.append((nb, a2))
                else:
                    small = nb if P.size(nb) <= P.size(c) else c
                    pending.add((small, a2))
                    work.append((small, a2))
    return [P.block_of[s] for s in range(n)]


def minimise(out, trans, initial):
    """The minimal machine equivalent to (out, trans) on the states reachable from
    ``initial``: ``(block_of, classes, out', trans')`` where ``block_of[s]`` is the new id of
    state s (None when its class is unreachable), ``classes[k]`` the old states merged into
    new state k (sorted), and the new ids are numbered breadth-first from ``initial`` in
    order, the letters of each state taken in sorted order."""
    raw = coarsest_partition(out, trans)
    rep: dict = {}
    for s in range(len(out)):
        rep.setdefault(raw[s], s)
    new: dict = {}
    todo = []
    for s in initial:
        if raw[s] not in new:
            new[raw[s]] = len(new)
            todo.append(raw[s])
    k = 0
    while k < len(todo):
        r = rep[todo[k]]
        k += 1
        for a in sorted(trans[r], key=repr):
            c = raw[trans[r][a]]
            if c not in new:
                new[c] = len(new)
                todo.append(c)
    block_of = [new.get(raw[s]) for s in range(len(out))]
    classes = [[] for _ in new]
    for s, b in enumerate(block_of):
        if b is not None:
            classes[b].append(s)
    out2 = [out[rep[c]] for c in todo]
    trans2 = [{a: new[raw[t]] for a, t in trans[rep[c]].items()} for c in todo]
    return block_of, classes, out2, trans2


def is_bisimulation(block_of, out, trans, out2, trans2) -> str | None:
    """None when ``block_of`` maps (out, trans) onto (out2, trans2) as a functional
    bisimulation on the mapped states: every mapped s has out2[block_of[s]] = out[s] and the
    same letters, with trans2[block_of[s]][a] = block_of[trans[s][a]]; otherwise what fails."""
    for s, b in enumerate(block_of):
        if b is None:
            continue
        if out2[b] != out[s]:
            return f"state {s} (in class {b}) has output {out[s]!r}, the class {out2[b]!r}"
        if set(trans[s]) != set(trans2[b]):
            return f"state {s} (in class {b}) has the letters {sorted(trans[s], key=repr)}, the class {sorted(trans2[b], key=repr)}"
        for a, t in trans[s].items():
            if block_of[t] != trans2[b][a]:
                return f"state {s} (in class {b}) moves on {a!r} to {t} (class {block_of[t]}), the class to {trans2[b][a]}"
    return None
