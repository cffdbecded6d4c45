"""Figures of the certification report (matplotlib, Agg; display only, never a verdict)."""
from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np


def certification_figures(cert, outdir) -> list[str]:
    """The report's PNGs, drawn with :func:`relcheck.io.plots._figure` (Agg canvas, no pyplot)."""
    return early_figures(cert, outdir) + belief_figure(_belief_sizes(cert.controller), outdir)


def _belief_sizes(K):
    if K is None or not K.states:
        return None
    return [len(K.observer.beliefs[b]) for _, b in K.states], [len(c) for c, _ in K.states]


def early_figures(cert, outdir) -> list[str]:
    """The figures known before the output-feedback stage: the winning domain and the
    output condition's counterexample."""
    return _winning_figure(cert, outdir) + _output_figure(cert, outdir)


def _winning_figure(cert, outdir) -> list[str]:
    from .plots import _figure, _save
    outdir = Path(outdir)
    paths = []
    g = cert.ctx.relation("c").grid
    if g.lattice.n == 2 and cert.synthesis is not None:
        modes = g.plant.modes
        fig = _figure((3.2 * len(modes), 3.4))
        axes = fig.subplots(1, len(modes), squeeze=False)
        shape = g.lattice.shape
        win = np.asarray(cert.synthesis.winning).reshape(len(modes), *shape)
        sc_cells = np.zeros((len(modes),) + shape, dtype=bool)
        for s in cert.sc.states:
            m, k = g.state_of(s)
            sc_cells[modes.index(m), k[0] - g.lattice.k_lo[0], k[1] - g.lattice.k_lo[1]] = True
        ext = [float(g.spec.domain.lo[0]), float(g.spec.domain.hi[0]), float(g.spec.domain.lo[1]), float(g.spec.domain.hi[1])]
        for mi, m in enumerate(modes):
            ax = axes[0, mi]
            img = win[mi].astype(int) + sc_cells[mi].astype(int)
            ax.imshow(img.T, origin="lower", extent=ext, vmin=0, vmax=2, cmap="Blues")
            ax.set_title(f"mode {m}")
            ax.set_xlabel("ξ1")
            if mi == 0:
                ax.set_ylabel("ξ2")
        fig.suptitle("c-abstraction: winning domain (light) and reachable Ŝ_C states (dark)")
        fig.subplots_adjust(left=0.07, right=0.99, bottom=0.16, top=0.80, wspace=0.35)   # fixed margins: tight_layout costs a full extra draw
        p = _save(fig, outdir / "winning-domain.png")
        paths.append(str(p))
    return paths


def belief_figure(sizes, outdir) -> list[str]:
    """Histogram of the candidate counts over the reachable controller states."""
    from .plots import _figure, _save
    outdir = Path(outdir)
    paths = []
    if sizes is not None:
        obs, ctl = sizes
        fig = _figure((6, 3.4))
        ax = fig.subplots()
        bins = np.arange(0, max(obs + ctl) + 2) - 0.5
        ax.hist([obs, ctl], bins=bins, label=["observer candidates |x̃|", "controller candidates |bold x̂_C|"])
        ax.set_xlabel("number of candidates")
        ax.set_ylabel("reachable controller states")
        ax.set_title("Belief sizes over the reachable output-feedback controller")
        ax.legend()
        fig.subplots_adjust(left=0.10, right=0.98, bottom=0.15, top=0.90)
        p = _save(fig, outdir / "belief-sizes.png")
        paths.append(str(p))
    return paths


def _output_figure(cert, outdir) -> list[str]:
    from .plots import _figure, _save
    outdir = Path(outdir)
    paths = []
    oc = cert.result("o.output-consistency")
    og = cert.ctx.relation("o").grid
    if oc is not None and oc.counterexample is not None and og.lattice.n == 2:
        ce = oc.counterexample.data
        fig = _figure((5.2, 4.4))
        ax = fig.subplots()
        pts = np.array([[float(x) for x in og.lattice.point(og.lattice.k_of(i))] for i in range(og.ncells)])
        ax.scatter(pts[:, 0], pts[:, 1], s=12, c="grey", label="o-cells")
        c = [float(Fraction(x)) for x in ce["cell"]["point"]]
        r = float(cert.design.relations["o"].kappa)
        from matplotlib.patches import Rectangle
        ax.add_patch(Rectangle((c[0] - r, c[1] - r), 2 * r, 2 * r, fill=False, color="red"))
        ax.scatter([float(Fraction(ce["x1"][0])), float(Fraction(ce["x2"][0]))], [float(Fraction(ce["x1"][1])), float(Fraction(ce["x2"][1]))], c=["tab:blue", "tab:orange"],
                   label=f"H = {ce['H_x1'][0]} and H = {ce['H_x2'][0]}")
        out = cert.design.plant.outputs[ce["mode"]]
        if out.kind == "quantized" and len(out.C) == 1 and out.C[0][1] != 0:
            a1, a2 = (float(x) for x in out.C[0])
            step = float(out.step)
            xs = np.linspace(pts[:, 0].min() - 0.05, pts[:, 0].max() + 0.05, 50)
            for k in range(-50, 50):
                lvl = (k + 0.5) * step
                ys = (lvl - a1 * xs) / a2
                if np.any((ys >= pts[:, 1].min() - 0.05) & (ys <= pts[:, 1].max() + 0.05)):
                    ax.plot(xs, ys, color="tab:green", lw=0.6, alpha=0.6)
            ax.set_ylim(pts[:, 1].min() - 0.05, pts[:, 1].max() + 0.05)
            ax.set_xlim(pts[:, 0].min() - 0.05, pts[:, 0].max() + 0.05)
        ax.set_title(f"o.output-consistency fails at cell ({c[0]:g}, {c[1]:g}), mode {ce['mode']}\n"
                     "(red: the κ'-ball; green: where the quantized output changes)", fontsize=9)
        ax.set_xlabel("ξ1")
        ax.set_ylabel("ξ2")
        ax.legend(fontsize=8, loc="lower right")
        fig.subplots_adjust(left=0.13, right=0.97, bottom=0.11, top=0.87)
        p = _save(fig, outdir / "output-condition.png")
        paths.append(str(p))
    return paths


class FigureWorker:
    """Draws the report's figures in a forked child while certify goes on: the winning
    domain at once, the output condition's and the belief-size figures when
    :meth:`send_beliefs` delivers their data (through a pipe).  Importing matplotlib and drawing take about a
    second, so on two cores this takes them off the critical path.  :meth:`result` waits
    and returns ``(paths, error)``."""

    def __init__(self, cert, outdir):
        import os
        from .outdir import make_dir
        self.outdir = make_dir(outdir, parents=True)     # the caller's staging directory (relcheck.io.outdir)
        sizes_r, sizes_w = os.pipe()        # parent → child: the belief sizes
        paths_r, paths_w = os.pipe()        # child → parent: the result
        from ..runtime.executor import fork_helper
        pid = fork_helper()                 # SIGINT blocked across the fork: a Ctrl-C is the parent's
        if pid == 0:                        # the child never returns into the caller's code
            code = 1
            try:
                import pickle
                from ..runtime.executor import child_setup
                child_setup()               # Ctrl-C is the parent's (it kills us); die with it
                os.close(sizes_w)
                os.close(paths_r)
                try:
                    paths = _winning_figure(cert, self.outdir)
                    with os.fdopen(sizes_r, "rb") as f:
                        data = f.read()
                    sizes, oc = pickle.loads(data) if data else (None, None)
                    if oc is not None and cert.result(oc.id) is None:
                        cert.results.append(oc)      # this copy of cert predates the relation results
                    paths += _output_figure(cert, self.outdir) + belief_figure(sizes, self.outdir)
                    out, code = ("ok", paths), 0
                except BaseException as e:  # reported by the parent as figures_error
                    out = ("error", f"{type(e).__name__}: {e}")
                with os.fdopen(paths_w, "wb") as f:
                    f.write(pickle.dumps(out))
            finally:
                os._exit(code)
        os.close(sizes_r)
        os.close(paths_w)
        self._pid, self._send, self._recv = pid, sizes_w, paths_r

    def send_beliefs(self, K, cert=None):
        """Deliver the controller's candidate counts and, from ``cert``, the output
        condition's result (the relation obligations may have run in another child)."""
        import os
        import pickle
        if self._send is None:
            return
        sizes = _belief_sizes(K)
        oc = cert.result("o.output-consistency") if cert is not None else None
        fd, self._send = self._send, None
        try:
            with os.fdopen(fd, "wb") as f:
                if sizes is not None or oc is not None:
                    f.write(pickle.dumps((sizes, oc)))
        except OSError:        # the child ended early (e.g. no matplotlib): result() reports why
            pass

    def cancel(self):
        """Stop the child (after an interruption); :meth:`result` then reports no figures."""
        import os
        from ..runtime.executor import kill_child
        if self._pid is not None:
            kill_child(self._pid)
            self._pid = None
            for fd in (self._send, self._recv):
                if fd is not None:
                    try:
                        os.close(fd)
                    except OSError:
                        pass
            self._send = None
            self._done = ([], "interrupted")

    def result(self):
        """``(figure paths, error)`` of the forked figure worker, waiting for it to finish."""
        import os
        import pickle
        if self._pid is None:
            return self._done
        self.send_beliefs(None)
        from ..runtime.executor import _wait_readable
        _wait_readable(self._recv)
        fd, self._recv = self._recv, None
        with os.fdopen(fd, "rb") as f:
            data = f.read()
        os.waitpid(self._pid, 0)
        self._pid = None
        kind, value = pickle.loads(data) if data else ("error", "the figure worker died")
        self._done = (value, None) if kind == "ok" else ([], value)
        return self._done
