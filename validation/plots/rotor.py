"""Figures of the rotordynamics commands (`tpjb modes`, `critical-map`, `campbell`,
`unbalance-response`), drawn from the result objects of `tpjb.linear.rotordynamics` and
`tpjb.linear.statespace` (speeds in rpm, lengths and forces in the units the command reports).

    plot_modes(modes, machine, path, n, title="")                    mode shapes of the lowest n x-z modes
    plot_critical_map(result, path, unit, factor, rated_rpm, marks)  criticals vs bearing stiffness
    plot_campbell(result, path, rated_rpm=None, title="")            damped frequencies and log dec vs speed
    plot_unbalance_response(result, path, ulen, lfac, uforce, ffac, title="")   Bode plots per bearing

Each returns the path written (`figure.save`).
"""

from __future__ import annotations

import numpy as np

from tpjb.reference.units import INCH
from tpjb.validation.plots.figure import new_figure, save


def _rpm(w):
    return np.asarray(w) * 30.0 / np.pi


def plot_modes(modes, machine, path, n: int, title: str = "") -> str:
    """Mode shapes (x translation vs axial position) of the lowest `n` x-z plane modes."""
    fig, ax = new_figure()
    ax = ax[0, 0]
    z_in = np.asarray(machine.rotor.station_z) / INCH
    idx = np.nonzero(modes.plane == 0)[0][:n]
    for i in idx:
        shape = modes.station_shape(i)[:, 0]
        ax.plot(z_in, shape, label=f"{_rpm(modes.frequencies[i]):.0f} rpm")
    for b in machine.bearings:
        ax.axvline(z_in[b.station], color="0.5", ls=":", lw=1)
        ax.annotate(b.name, (z_in[b.station], 1.02), ha="center", fontsize=8)
    ax.axhline(0.0, color="0.7", lw=0.8)
    ax.set(xlabel="axial position [in]", ylabel="x translation (normalised)",
           title=title or "undamped modes")
    ax.legend(fontsize=8)
    return save(fig, path, dpi=120)


def plot_critical_map(result, path, unit: str, factor: float, rated_rpm=None, marks=()) -> str:
    """Critical speeds vs bearing stiffness (log-log), rated speed line, case stiffness marks."""
    fig, ax = new_figure()
    ax = ax[0, 0]
    k = result.stiffness * factor
    for j in range(result.criticals.shape[1]):
        ax.loglog(k, _rpm(result.criticals[:, j]), label=f"mode {j + 1}")
    if rated_rpm:
        ax.axhline(rated_rpm, color="k", ls="--", lw=1, label="rated speed")
    for name, kv in marks:
        ax.axvline(kv * factor, color="0.5", ls=":", lw=1)
        ax.annotate(name, (kv * factor, ax.get_ylim()[0]), rotation=90, fontsize=8, va="bottom")
    ax.set(xlabel=f"bearing stiffness [{unit}]", ylabel="critical speed [rpm]",
           title="undamped critical speed map")
    ax.legend(fontsize=8)
    return save(fig, path, dpi=120)


def plot_campbell(result, path, rated_rpm=None, title: str = "") -> str:
    """Damped natural frequencies vs speed (forward solid, backward dashed), 1X line, log dec."""
    fig, ax = new_figure(2, 1, (8.0, 8.0))
    s = _rpm(result.speeds)
    for j in range(result.frequencies.shape[1]):
        f = _rpm(result.frequencies[:, j])
        fwd = result.whirl[:, j] > 0
        ax[0, 0].plot(s, np.where(fwd, f, np.nan), "-", color=f"C{j % 10}")
        ax[0, 0].plot(s, np.where(~fwd, f, np.nan), "--", color=f"C{j % 10}")
        ax[1, 0].plot(s, result.log_decrement[:, j], color=f"C{j % 10}")
    ax[0, 0].plot(s, s, "k-", lw=1, label="1X")
    if rated_rpm:
        for a in (ax[0, 0], ax[1, 0]):
            a.axvline(rated_rpm, color="0.5", ls=":", lw=1)
    ax[0, 0].set(ylabel="damped natural frequency [cpm]", title=title or "Campbell diagram (solid: forward)")
    ax[1, 0].set(xlabel="speed [rpm]", ylabel="log decrement")
    ax[0, 0].legend(fontsize=8)
    return save(fig, path, dpi=120)


def plot_unbalance_response(result, path, ulen: str, lfac: float, uforce: str, ffac: float,
                            title: str = "") -> str:
    """Bode plots per bearing: relative journal orbit semi-major axis, x phase, dynamic load."""
    fig, ax = new_figure(3, 1, (8.0, 9.0))
    s = _rpm(result.speeds)
    for b, name in enumerate(result.bearings):
        major = result.orbit(b)[0] * lfac
        ax[0, 0].semilogy(s, major, label=name)
        ax[1, 0].plot(s, np.degrees(np.angle(result.relative[:, b, 0])), label=name)
        ax[2, 0].semilogy(s, result.load_amplitude(b) * ffac, label=name)
    ax[0, 0].set(ylabel=f"orbit semi-major [{ulen} 0-pk]", title=title or "synchronous unbalance response")
    ax[1, 0].set(ylabel="phase of x [deg]")
    ax[2, 0].set(xlabel="speed [rpm]", ylabel=f"bearing dynamic load [{uforce} 0-pk]")
    for a in ax[:, 0]:
        a.legend(fontsize=8)
        a.grid(True, which="both", alpha=0.3)
    return save(fig, path, dpi=120)
