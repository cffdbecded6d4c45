"""Figures of a simulation and of a certification (matplotlib, Agg backend).

matplotlib is optional (``pip install 'relcheck[plots]'``); it is imported only when a
figure is drawn, through :class:`matplotlib.figure.Figure` and the Agg canvas (pyplot and
the global backend are never touched).  Every function writes one PNG at ``path``.

- :func:`plot_dropouts`: the packet losses on each channel over time (the paper's Fig. 3);
- :func:`plot_response`: y_c over time, with the specification's target band (Fig. 4);
- :func:`plot_candidates`: the number of candidates of the observer and of the
  controller over time (Fig. 5);
- :func:`plot_belief_sizes`: histograms of the candidate counts over the reachable
  controller states;
- :func:`plot_grid`: a set of cells of a 2-D grid abstraction (e.g. the winning domain).
"""
from __future__ import annotations

from pathlib import Path

from ..model.errors import UsageError


def _figure(figsize):
    """A figure rendered by the Agg canvas, without pyplot (no global backend switch,
    nothing left open)."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        raise UsageError("the figures need matplotlib: install relcheck[plots] "
                         "(pip install 'relcheck[plots]')") from None
    fig = Figure(figsize=figsize)
    FigureCanvasAgg(fig)
    return fig


def _save(fig, path):
    """Write the PNG as a whole: rendered in memory, then :func:`relcheck.io.outdir.atomic_write`
    (a fresh ``O_EXCL`` temporary file renamed onto ``path``; never written through a link)."""
    import io
    from .outdir import atomic_write, make_dir
    path = Path(path)
    make_dir(path.parent, parents=True)
    buf = io.BytesIO()
    fig.savefig(buf, dpi=110, format="png", metadata={"Software": "relcheck"})
    fig.clf()
    return atomic_write(path, buf.getvalue())


def plot_dropouts(trace, path, title: str | None = None):
    """One panel per channel: 1 where the packet of that step was lost (Fig. 3)."""
    steps = trace.steps
    nc = len(trace.channels)
    fig = _figure((7.5, 1.0 + 1.4 * nc))
    axes = fig.subplots(nc, 1, sharex=True, squeeze=False)
    t = [r.time for r in steps]
    for c, ax in enumerate(axes[:, 0]):
        lost = [int(r.losses[c]) for r in steps]
        ax.vlines([ti for ti, v in zip(t, lost) if v], 0, 1, color="tab:red", linewidth=2)
        ax.plot([ti for ti, v in zip(t, lost) if v], [1] * sum(lost), "o", color="tab:red", markersize=4)
        ax.set_ylim(-0.1, 1.3)
        ax.set_yticks([0, 1])
        ax.set_yticklabels(["ok", "lost"])
        ax.set_ylabel("loss")
        ax.set_title(f"{trace.channels[c]}: {sum(lost)} of {len(steps)} packets lost", fontsize=9, loc="left")
        ax.grid(True, axis="x", alpha=0.3)
    axes[-1, 0].set_xlabel("time step k")
    if steps:
        axes[-1, 0].set_xlim(0, steps[-1].time + 1)
    fig.suptitle(title or f"Packet losses (seed {trace.seed}, dropout rate {trace.dropout_rate})", fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


def plot_response(trace, path, band=None, title: str | None = None):
    """y_c = C ξ over time, the quantized measurement y the controller receives, and the
    target band ``(lo, hi)`` when given (Fig. 4)."""
    recs = [r for r in trace.records if r.y_c is not None]
    fig = _figure((7.5, 4.2))
    ax = fig.subplots()
    t = [r.time for r in recs]
    if band is not None:
        lo, hi = band
        lo_f = float(lo) if lo is not None else None
        hi_f = float(hi) if hi is not None else None
        if lo_f is not None and hi_f is not None:
            ax.axhspan(lo_f, hi_f, color="tab:green", alpha=0.15, label=f"target band [{lo_f:g}, {hi_f:g}]")
        for v in (lo_f, hi_f):
            if v is not None:
                ax.axhline(v, color="tab:green", linewidth=0.8, linestyle="--")
    ax.plot(t, [float(r.y_c) for r in recs], "o-", color="tab:blue", markersize=3, linewidth=1.2,
            label="y_c = C ξ (continuous)")
    if recs and len(recs[0].y) == 1:
        ax.step(t, [float(r.y[0]) for r in recs], where="post", color="tab:orange", linewidth=1, alpha=0.8,
                label="y (measurement received)")
    ax.set_xlabel("time step k")
    ax.set_ylabel("output")
    ax.set_title(title or "Response of y_c in the closed loop", fontsize=11)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=3, fontsize=8, frameon=False)
    fig.tight_layout()
    return _save(fig, path)


def plot_candidates(trace, path, title: str | None = None):
    """Number of candidates of the observer and of the controller over time (Fig. 5)."""
    recs = trace.records
    fig = _figure((7.5, 4.0))
    ax = fig.subplots()
    t = [r.time for r in recs]
    ax.step(t, [r.n_observer for r in recs], where="post", color="tab:purple", linewidth=1.4,
            label="observer |x̃| (Š candidates)")
    ax.step(t, [r.n_controller for r in recs], where="post", color="tab:blue", linewidth=1.4, linestyle="--",
            label="controller |x̂_C| (Ŝ_C candidates)")
    ax.set_xlabel("time step k")
    ax.set_ylabel("number of candidates")
    ax.set_ylim(bottom=0)
    ax.set_title(title or "Candidates of the observer and of the controller", fontsize=11)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, fontsize=8, frameon=False)
    fig.tight_layout()
    return _save(fig, path)


def plot_belief_sizes(controller, path, title: str | None = None):
    """Histograms over the reachable controller states of the number of Ŝ_C candidates
    and of observer candidates."""
    K = controller
    nc = [len(c) for c, _ in K.states]
    no = [len(K.observer.beliefs[b]) for _, b in K.states]
    fig = _figure((8.5, 3.4))
    axes = fig.subplots(1, 2)
    for ax, vals, what, col in ((axes[0], nc, "Ŝ_C candidates |x̂_C|", "tab:blue"),
                                (axes[1], no, "observer candidates |x̃|", "tab:purple")):
        if vals:
            lo, hi = min(vals), max(vals)
            ax.hist(vals, bins=[b - 0.5 for b in range(lo, hi + 2)], color=col, edgecolor="black", alpha=0.8)
        ax.set_xlabel(what)
        ax.set_ylabel("controller states")
        ax.set_title(f"max {max(vals) if vals else 0}, mean {sum(vals) / len(vals) if vals else 0:.2f}", fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
    fig.suptitle(title or f"Candidate counts over the {len(K.states)} reachable controller states", fontsize=11)
    fig.tight_layout()
    return _save(fig, path)


def plot_grid(grid, mask, path, title: str = "", points=None, label: str = "in the set"):
    """The cells of a 2-D grid abstraction (:class:`relcheck.systems.abstraction.GridSystem`)
    selected by ``mask``: a boolean array over the states (one panel per mode) or over
    the cells of one mode.  ``points``, optional, is a sequence of ``(mode, ξ)`` (e.g. a
    simulated trajectory) drawn on the panel of its mode (on the single panel when the
    mask is over cells)."""
    import numpy as np
    lat = grid.lattice
    if lat.n != 2:
        raise UsageError(f"plot_grid draws 2-D grids only (this grid has dimension {lat.n})")
    mask = np.asarray(mask, dtype=bool).reshape(-1)
    if mask.size == grid.ncells:
        panels = [("", mask)]
    elif mask.size == grid.ncells * len(grid.modes):
        panels = [(f"mode {m}", mask[i * grid.ncells:(i + 1) * grid.ncells]) for i, m in enumerate(grid.modes)]
    else:
        raise UsageError(f"plot_grid: mask has {mask.size} entries; expected {grid.ncells} cells or "
                         f"{grid.ncells * len(grid.modes)} states")
    fig = _figure((4.2 * min(len(panels), 2), 3.9 * ((len(panels) + 1) // 2) + 0.4))
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch
    nx, ny = lat.shape
    step = [float(2 * e) for e in lat.eta]
    extent = [float(2 * lat.eta[0] * lat.k_lo[0]) - step[0] / 2, float(2 * lat.eta[0] * lat.k_hi[0]) + step[0] / 2,
              float(2 * lat.eta[1] * lat.k_lo[1]) - step[1] / 2, float(2 * lat.eta[1] * lat.k_hi[1]) + step[1] / 2]
    cols = min(len(panels), 2)
    rows = (len(panels) + cols - 1) // cols
    axes = fig.subplots(rows, cols, squeeze=False)
    cmap = ListedColormap(["#f0f0f0", "#2a7fb8"])
    for ax in axes.reshape(-1)[len(panels):]:
        ax.axis("off")
    for ax, (name, m) in zip(axes.reshape(-1), panels):
        img = m.reshape(nx, ny).T.astype(int)   # row-major (axis 0 first): transpose for x → columns
        ax.imshow(img, origin="lower", extent=extent, cmap=cmap, vmin=0, vmax=1, interpolation="nearest",
                  aspect="auto")
        ax.set_xlabel("ξ1")
        ax.set_ylabel("ξ2")
        ax.set_title(f"{name}: {int(m.sum())} of {m.size} cells".lstrip(": "), fontsize=9)
        if points:
            pts = [p for md, p in points if not name or name == f"mode {md}"]
            if pts:
                ax.plot([float(p[0]) for p in pts], [float(p[1]) for p in pts], ".", color="tab:orange",
                        markersize=5, markeredgecolor="black", markeredgewidth=0.3)
    handles = [Patch(color="#2a7fb8", label=label), Patch(color="#f0f0f0", label="other cells")]
    if points:
        from matplotlib.lines import Line2D
        handles.append(Line2D([], [], marker=".", linestyle="", color="tab:orange", markeredgecolor="black",
                              label="simulated plant states"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(title, fontsize=11)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return _save(fig, path)
