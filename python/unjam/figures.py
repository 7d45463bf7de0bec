"""The paper's Figs. 2–15 (SPEC §7) from the aggregated ensemble curves.

Conventions of the paper: θ_rev = 10° in gray, θ_rev = 18° in black; loading solid, unloading
dashed; the initial state a diamond; vertical dotted lines at ±θ_r (from the tilt runs, the
paper's 15° if there are none) on the curves against θ. Figs. 3, 5, 6, 9, 10 show the slide
average over 1° of θ (as the paper), the others the plain ensemble mean. Directions (Ψ, Φ) are
drawn in (−90°, 90°] with the line broken where they wrap.
"""

import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from .columns import AXIAL_COLUMNS, CYCLE_PROTOCOLS, HOLD, LOADING, RELAX_PROTOCOLS  # noqa: E402
from .paper import PAPER_A  # noqa: E402

# Drawn in this order: the gray small cycles over the black large ones, which they lie inside.
AMPLITUDES = {"cycle18": ("black", r"$\theta_{rev} = 18°$"),
              "cycle10": ("0.6", r"$\theta_{rev} = 10°$")}
PAPER_THETA_R, PAPER_THETA_A = 15.0, 21.0  # used when there are no tilt runs [°]
THETA_LABEL = r"surface slope $\theta$ [°]"
TIME_LABEL = r"time since the start $t$ [s]"
RC = {"figure.figsize": (8.0, 4.4), "font.size": 10, "axes.grid": True, "grid.alpha": 0.3,
      "legend.fontsize": 8, "legend.framealpha": 0.85, "lines.linewidth": 1.3}

# Figures of one observable against θ for the cycles: number -> (column, y label, scale,
# amplitudes, slide-averaged, log scale, title).
SIMPLE = {
    5: ("nu", r"density of critical contacts $\nu$ [%]", 100, ("cycle18",), True, False,
        r"$\nu(\theta)$ over the cycles"),
    6: ("rc", r"correlation length $r_c$ [$\bar d$]", 1, ("cycle18",), True, False,
        r"$r_c(\theta)$ over the cycles"),
    9: ("ek", r"kinetic energy $E_k / (\bar m g \bar d)$ [–]", 1, tuple(AMPLITUDES), True, True,
        r"kinetic energy per grain $E_k(\theta)$"),
    10: ("z", r"coordination number $Z$ [–]", 1, tuple(AMPLITUDES), True, False,
         r"coordinancy $Z(\theta)$"),
    12: ("psi_s", r"principal stress direction $\Psi^s$ [°]", 1, tuple(AMPLITUDES), False,
         False, r"strong network: principal stress direction $\Psi^s$"),
    13: ("phi_s", r"fabric direction $\Phi^s$ [°]", 1, tuple(AMPLITUDES), False, False,
         r"strong network: fabric anisotropic direction $\Phi^s$"),
    14: ("psi_w", r"principal stress direction $\Psi^w$ [°]", 1, tuple(AMPLITUDES), False,
         False, r"weak network: principal stress direction $\Psi^w$"),
    15: ("phi_w", r"fabric direction $\Phi^w$ [°]", 1, tuple(AMPLITUDES), False, False,
         r"weak network: fabric anisotropic direction $\Phi^w$"),
}


def _angles(ctx):
    """(θ_r, θ_a) means [°] and whether they come from our tilt runs."""
    r, a = ctx.angles.get("theta_r"), ctx.angles.get("theta_a")
    if r is not None and r.n and a is not None and a.n:
        return r.mean, a.mean, True
    return PAPER_THETA_R, PAPER_THETA_A, False


def break_wraps(y, axial):
    """y with NaN inserted where a direction wraps by more than 90° between samples."""
    if not axial or y.size < 2:
        return y
    y = y.astype(float).copy()
    jumps = np.abs(np.diff(y)) > 90.0
    y[1:][jumps] = np.nan
    return y


def plot_branches(ax, x, y, pieces, color, axial=False, start=0):
    """Draw y(x) piece by piece from sample `start`: loading solid, unloading dashed. Each
    piece starts at the last sample of the one before, so the curve is continuous."""
    for piece in pieces:
        if piece.branch == HOLD or piece.stop <= start:
            continue
        lo = max(piece.start - 1, start, 0)
        part = slice(lo, piece.stop)
        style = "-" if piece.branch == LOADING else "--"
        ax.plot(x[part], break_wraps(y[part], axial), style, color=color)


def mark_initial(ax, x, y, color="black"):
    ax.plot([x], [y], "D", color=color, markersize=6, markeredgecolor="black", zorder=5)


def mark_repose(ax, theta_r, ours):
    for sign in (-1, 1):
        ax.axvline(sign * theta_r, color="tab:blue", linestyle=":", linewidth=1.0)
    return Line2D([], [], color="tab:blue", linestyle=":",
                  label=r"$\pm\theta_r$" + ("" if ours else " (paper)"))


def style_legend(ax, amplitudes, extra=()):
    """Legend of colours per amplitude, line styles per branch, the diamond, extras."""
    handles = [Line2D([], [], color=AMPLITUDES[p][0], label=AMPLITUDES[p][1])
               for p in sorted(amplitudes, key=CYCLE_PROTOCOLS.get)]
    handles += [Line2D([], [], color="black", linestyle="-", label="loading"),
                Line2D([], [], color="black", linestyle="--", label="unloading"),
                Line2D([], [], color="0.3", marker="D", linestyle="", label="initial state")]
    outside_legend(ax, handles + list(extra))


def outside_legend(ax, handles):
    """Legend to the right of the axes, where it hides no curve."""
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0)


def no_data(ax, text):
    ax.text(0.5, 0.5, text, transform=ax.transAxes, ha="center", va="center", color="tab:red")


def _curve_values(curve, column, smooth, scale):
    source = curve.slide if smooth else curve.mean
    return source[column] * scale


def plot_cycles(ctx, ax, column, amplitudes, smooth=False, scale=1.0):
    """One observable against θ for each amplitude; returns the amplitudes drawn."""
    drawn, missing = [], []
    for protocol in amplitudes:
        curve = ctx.curves.get(protocol)
        if curve is None or column not in curve.mean:
            missing.append(protocol)
            continue
        color = AMPLITUDES[protocol][0]
        theta = curve.mean["theta"]
        y = _curve_values(curve, column, smooth, scale)
        plot_branches(ax, theta, y, curve.pieces, color, column in AXIAL_COLUMNS)
        mark_initial(ax, theta[0], y[0], color)
        drawn.append(protocol)
    if missing:
        no_data(ax, "no data: " + ", ".join(missing))
    return drawn


def cycle_panel(ctx, ax, column, ylabel, amplitudes, smooth=False, scale=1.0, log=False,
                extra=()):
    """A full panel against θ: curves, ±θ_r, labels, legend (with `extra` handles)."""
    drawn = plot_cycles(ctx, ax, column, amplitudes, smooth, scale)
    theta_r, _, ours = _angles(ctx)
    repose = mark_repose(ax, theta_r, ours)
    if log and drawn:
        ax.set_yscale("log")
    ax.set_xlabel(THETA_LABEL)
    ax.set_ylabel(ylabel)
    style_legend(ax, drawn, [repose] + list(extra))
    return drawn


def _title(fig, number, text, smooth=False):
    suffix = ", slide average over 1°" if smooth else ""
    fig.suptitle(f"Fig. {number}: {text}{suffix}", fontsize=11)


def fig_simple(ctx, number):
    column, ylabel, scale, amplitudes, smooth, log, title = SIMPLE[number]
    fig, ax = plt.subplots()
    cycle_panel(ctx, ax, column, ylabel, amplitudes, smooth, scale, log)
    _title(fig, number, title, smooth)
    return fig


def elapsed(curve):
    """Time since the protocol started [s] (a run may carry the deposition's clock)."""
    return curve.index["time"] - curve.index["time"][0]


def _angle_band(ax, stats, label, color):
    """Horizontal bands at ±mean of an angle, as thick as its std over piles."""
    half = stats.std if np.isfinite(stats.std) else 0.0
    for sign in (-1, 1):
        ax.axhspan(sign * stats.mean - max(half, 0.05), sign * stats.mean + max(half, 0.05),
                   color=color, alpha=0.35, linewidth=0)
    return Line2D([], [], color=color, linewidth=6, alpha=0.35,
                  label=f"{label} = {stats.mean:.1f} ± {half:.1f}°")


def fig02(ctx):
    """θ(t) for both amplitudes with the θ_r and θ_a bands."""
    fig, ax = plt.subplots()
    drawn = []
    for protocol in AMPLITUDES:
        curve = ctx.curves.get(protocol)
        if curve is None:
            continue
        color = AMPLITUDES[protocol][0]
        t, theta = elapsed(curve), curve.mean["theta"]
        plot_branches(ax, t, theta, curve.pieces, color)
        mark_initial(ax, t[0], theta[0], color)
        drawn.append(protocol)
    extra = []
    for key, label, color in (("theta_r", r"$\theta_r$", "tab:blue"),
                              ("theta_a", r"$\theta_a$", "tab:red")):
        stats = ctx.angles.get(key)
        if stats is not None and stats.n:
            extra.append(_angle_band(ax, stats, label, color))
    if not drawn:
        no_data(ax, "no cycle runs")
    if not extra:
        no_data(ax, "\n\nno tilt runs: no θ_r, θ_a bands")
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel(THETA_LABEL)
    style_legend(ax, drawn, extra)
    _title(fig, 2, r"surface slope $\theta(t)$ during the cycles")
    return fig


def _last_rotation_start(curve):
    """First sample of the last segment (the rotation from −θ_rev to the avalanche)."""
    segment = curve.index["segment"]
    return int(np.argmax(segment == segment[-1]))


def _nu_panel(ax, curve, start, text):
    if curve is None:
        no_data(ax, text)
        return
    theta, nu = curve.mean["theta"], curve.slide["nu"] * 100
    plot_branches(ax, theta, nu, curve.pieces, "black", start=start)
    mark_initial(ax, theta[start], nu[start])


def fig03(ctx):
    """ν(θ) on the first loading (tilt) and on the large cycle from −θ_rev to the avalanche."""
    fig, (ax_a, ax_b) = plt.subplots(2, 1, figsize=(8.0, 7.0), sharex=True)
    tilt = ctx.curves.get("tilt")
    _nu_panel(ax_a, tilt, 0, "no tilt runs")
    large = ctx.curves.get("large_cycle")
    _nu_panel(ax_b, large, _last_rotation_start(large) if large else 0, "no large_cycle runs")
    theta_r, theta_a, ours = _angles(ctx)
    suffix = "" if ours else " (paper)"
    for ax, tag in ((ax_a, "(a) first loading"), (ax_b, r"(b) from $-\theta_{rev}$ to $\theta_a$")):
        ax.axvline(theta_r, color="tab:blue", linestyle=":")
        ax.axvline(theta_a, color="tab:red", linestyle=":")
        ax.set_ylabel(r"density of critical contacts $\nu$ [%]")
        ax.set_title(tag, fontsize=10, loc="left")
        outside_legend(ax, [Line2D([], [], color="black", label="loading"),
                            Line2D([], [], color="black", linestyle="--", label="unloading"),
                            Line2D([], [], color="0.3", marker="D", linestyle="", label="start"),
                            Line2D([], [], color="tab:blue", linestyle=":",
                                   label=r"$\theta_r$" + suffix),
                            Line2D([], [], color="tab:red", linestyle=":",
                                   label=r"$\theta_a$" + suffix)])
    ax_b.set_xlabel(THETA_LABEL)
    _title(fig, 3, r"$\nu(\theta)$ towards the avalanche", True)
    return fig


def _relaxation_start(curve):
    """Index of the last rotation sample before the final hold (t = 0 of the relaxation)."""
    holds = [p for p in curve.pieces if p.branch == HOLD and p.start > 0]
    return holds[-1].start - 1 if holds else curve.length - 1


def fig04(ctx):
    """ν(t) after the rotation stops at θ = 3, 11, 16, 18, 20°."""
    fig, ax = plt.subplots()
    colors = plt.cm.viridis(np.linspace(0.0, 0.85, len(RELAX_PROTOCOLS)))
    drawn = 0
    for color, protocol in zip(colors, RELAX_PROTOCOLS):
        curve = ctx.curves.get(protocol)
        if curve is None:
            continue
        k = _relaxation_start(curve)
        t = curve.index["time"][k:] - curve.index["time"][k]
        nu = curve.mean["nu"][k:] * 100
        ax.plot(t, nu, color=color, label=rf"$\theta$ = {curve.mean['theta'][k]:.1f}°")
        ax.plot([0], [nu[0]], "o", color=color, markeredgecolor="black", zorder=5)
        drawn += 1
    if not drawn:
        no_data(ax, "no relax runs")
    else:
        ax.plot([], [], "o", color="0.5", markeredgecolor="black", label="rotation stopped")
        outside_legend(ax, ax.get_legend_handles_labels()[0])
    ax.set_xlabel(r"time since the rotation stopped $t$ [s]")
    ax.set_ylabel(r"density of critical contacts $\nu$ [%]")
    _title(fig, 4, r"relaxation of $\nu$ at fixed inclination")
    return fig


def _two_panels(ctx, number, panels, title):
    """Two panels against θ for both amplitudes; panels = [(column, y label, extra handles)]."""
    fig, axes = plt.subplots(2, 1, figsize=(8.0, 7.6), sharex=True)
    for ax, (column, ylabel, extra), tag in zip(axes, panels, ("(a)", "(b)")):
        cycle_panel(ctx, ax, column, ylabel, tuple(AMPLITUDES), extra=extra)
        ax.set_title(tag, fontsize=10, loc="left")
    axes[0].set_xlabel("")
    _title(fig, number, title)
    return fig, axes


REFERENCE = {"color": "tab:orange", "linewidth": 0.8}  # style of the paper's reference lines


def fig07(ctx):
    """σ_T/σ_N (a) with the paper's a tanθ, and Ψ (b) with the ±45° limits."""
    ratio = Line2D([], [], **REFERENCE, label=rf"{PAPER_A} tan$\theta$ (paper)")
    limit = Line2D([], [], **REFERENCE, label=r"$\Psi = \pm 45°$")
    fig, axes = _two_panels(
        ctx, 7, [("stress_ratio", r"shear stress ratio $\sigma_T/\sigma_N$ [–]", [ratio]),
                 ("psi", r"principal stress direction $\Psi$ [°]", [limit])], "stress state")
    theta = np.linspace(-20, 20, 81)
    axes[0].plot(theta, PAPER_A * np.tan(np.deg2rad(theta)), **REFERENCE, zorder=0)
    for sign in (-1, 1):
        axes[1].axhline(sign * 45.0, **REFERENCE, zorder=0)
    return fig


def fig08(ctx):
    """ε_V against θ (a) and against t with the least-squares compaction rates (b)."""
    fig, (ax_a, ax_b) = plt.subplots(2, 1, figsize=(8.0, 7.6))
    cycle_panel(ctx, ax_a, "eps_v", r"volumetric strain $\epsilon_V$ [–]", tuple(AMPLITUDES))
    ax_a.set_title(r"(a) against $\theta$", fontsize=10, loc="left")
    for protocol, (color, label) in AMPLITUDES.items():
        curve = ctx.curves.get(protocol)
        if curve is None:
            continue
        t, eps = elapsed(curve), curve.mean["eps_v"]
        plot_branches(ax_b, t, eps, curve.pieces, color)
        ok = np.isfinite(eps)
        rate, offset = np.polyfit(t[ok], eps[ok], 1)
        ax_b.plot(t, rate * t + offset, ":", color=color, linewidth=1.0,
                  label=rf"{label}: d$\epsilon_V$/d$t$ = {rate:.2g} s$^{{-1}}$")
    ax_b.set_xlabel(TIME_LABEL)
    ax_b.set_ylabel(r"volumetric strain $\epsilon_V$ [–]")
    ax_b.set_title(r"(b) against $t$, with the fitted compaction rates", fontsize=10, loc="left")
    if ax_b.lines:
        outside_legend(ax_b, ax_b.get_legend_handles_labels()[0])
    else:
        no_data(ax_b, "no cycle runs")
    _title(fig, 8, r"volumetric strain $\epsilon_V = (V - V_0)/V_0$")
    return fig


def fig11(ctx):
    fig, _ = _two_panels(ctx, 11, [("lambda", r"anisotropy intensity $\Lambda$ [–]", ()),
                                   ("phi", r"fabric anisotropic direction $\Phi$ [°]", ())],
                         "fabric of the contact network")
    return fig


FIGURES = {2: fig02, 3: fig03, 4: fig04, 7: fig07, 8: fig08, 11: fig11}


def figure(ctx, number):
    """The matplotlib Figure of the paper's Fig. `number` (2–15)."""
    with plt.rc_context(RC):
        fig = FIGURES[number](ctx) if number in FIGURES else fig_simple(ctx, number)
        fig.tight_layout()
    return fig


def draw_all(ctx, directory):
    """fig02.png/.pdf … fig15.png/.pdf in directory; returns the PNG paths."""
    os.makedirs(directory, exist_ok=True)
    paths = []
    for number in range(2, 16):
        fig = figure(ctx, number)
        base = os.path.join(directory, f"fig{number:02d}")
        with plt.rc_context(RC):
            fig.savefig(base + ".png", dpi=130)
            fig.savefig(base + ".pdf")
        plt.close(fig)
        paths.append(base + ".png")
    return paths
