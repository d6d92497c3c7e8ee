"""PNG plots of the dynamic scenarios.

Per scenario (``<tag>`` = ``<conveyor>_<scenario>``):

* ``<tag>_stations.png``: tension and velocity against time at the take-up, the tail, every
  drive pulley, the concave curves and the station of the least tension, with the sag
  minimum and the allowed tension as limit lines and the events (trip, brakes set, at rest,
  at speed) as markers; the time axis fits the event;
* ``<tag>_envelope.png``: the tension envelope along the belt with the same limit lines;
* ``<tag>_takeup.png``: take-up travel and tension;
* ``<tag>_drives.png``: torque, power and slip of every drive pulley;
* ``<tag>_spacetime.png``: the tension change along the belt (distance from the take-up)
  and time, with the wave fronts at the strands' wave speeds drawn from the drive pulleys.

For all scenarios: ``<conveyor>_scenarios_envelopes.png``, their envelopes on one plot.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .plots import _save  # noqa: E402

EVENT_COLOURS = {"trip": "tab:red", "brakes set": "tab:brown", "at rest": "tab:green", "at speed": "tab:green",
                 "start": "tab:blue", "restart": "tab:blue", "stop command": "tab:red"}


def least_tension_station(res) -> str | None:
    """The station whose element has the least tension of the run (None if it is none's)."""
    j = int(np.argmin(res.element_T_min_N))
    name = res.location_of_element(j)
    return name if name in res.station_tension_N else None


def _main_stations(res) -> list[str]:
    names = list(res.station_tension_N)
    keep = [n for n in names if n in ("take-up", "tail") or n in res.drive_force_N]
    keep += [n for n in names if n.startswith(("concave", "low point")) and n not in keep][:2]
    least = least_tension_station(res)
    if least and least not in keep:
        keep.append(least)
    return keep


def _limits(res) -> dict[str, float]:
    """Limit lines [kN] from the scenario's checks: sag minimum (carry, return) and the allowed
    tension (breaking strength / required safety factor)."""
    out = {}
    for c in res.checks:
        if c.name.startswith("transient sag, carry"):
            out["sag minimum, carry"] = c.limit
        elif c.name.startswith("transient sag, return"):
            out["sag minimum, return"] = c.limit
        elif c.name == "transient belt safety factor" and c.limit > 0:
            out["allowed tension"] = res.max_tension_N * c.value / c.limit / 1e3
    return out


def event_groups(events: dict[str, float], t_max: float) -> list[tuple[float, list[str]]]:
    """Events within 1 % of the time axis of each other share one marker and one label (a
    trip and brakes that set without delay printed over each other).

    >>> event_groups({"trip": 0.0, "brakes set": 0.0, "at rest": 14.4}, 20.0)
    [(0.0, ['trip', 'brakes set']), (14.4, ['at rest'])]
    """
    groups: list[tuple[float, list[str]]] = []
    for k, t in sorted(events.items(), key=lambda kv: kv[1]):
        if t > t_max:
            continue
        if groups and t - groups[-1][0] <= 0.01 * t_max:
            groups[-1][1].append(k)
        else:
            groups.append((t, [k]))
    return groups


def _events(ax, res, t_max: float) -> None:
    for t, names in event_groups(res.events, t_max):
        colour = EVENT_COLOURS.get(names[0], "0.5")
        ax.axvline(t, color=colour, lw=0.8, ls=":")
        ax.annotate(", ".join(names), (t, 1.0), xycoords=("data", "axes fraction"), rotation=90, fontsize=7,
                    va="top", ha="left" if t <= 0.01 * t_max else "right", color=EVENT_COLOURS.get(names[0], "0.4"))


def _limit_lines(ax, res) -> None:
    styles = {"sag minimum, carry": ("tab:blue", "--"), "sag minimum, return": ("tab:cyan", "--"),
              "allowed tension": ("tab:red", "-.")}
    for k, val in _limits(res).items():
        colour, ls = styles[k]
        ax.axhline(val, color=colour, ls=ls, lw=0.8, label=f"{k} {val:.0f} kN")


def plot_scenario(res, folder: Path, tag: str) -> list[Path]:
    title = f"{tag.split('_')[0]}: {res.name} ({res.kind}, {res.load_case} belt, drag {res.method})"
    files = []
    stations = _main_stations(res)
    least = least_tension_station(res)
    t = res.time_s
    t_max = res.plot_end_s
    fig, (ax_t, ax_v) = plt.subplots(2, 1, figsize=(10, 7.5), sharex=True)
    for k, st in enumerate(stations):
        label = f"{st} (least tension)" if st == least else st
        lw = 1.8 if st == least else 1.2
        ls = "--" if st in res.drive_force_N and k > 0 and stations[k - 1] in res.drive_force_N else "-"
        ax_t.plot(t, res.station_tension_N[st] / 1e3, label=label, lw=lw, ls=ls)
        if st in res.station_velocity_m_s:
            ax_v.plot(t, res.station_velocity_m_s[st], label=st, lw=1.2, ls=ls)
    if least is None:  # the least tension is between stations: show that element too
        j = int(np.argmin(res.element_T_min_N))
        where = res.location_of_element(j)
        ax_t.plot(t, res.element_tension_N[:, j] / 1e3, color="k", lw=1.8, label=f"least tension: {where}")
        ax_v.plot(t, res.node_velocity_m_s[:, j], color="k", lw=1.2, label=f"at {where}")
    _limit_lines(ax_t, res)
    _events(ax_t, res, t_max)
    _events(ax_v, res, t_max)
    ax_t.set_ylabel("Belt tension (kN)")
    ax_t.set_title(title)
    ax_t.grid(True, alpha=0.3)
    ax_t.legend(fontsize=7, ncol=3)
    ax_t.set_ylim(bottom=0)
    ax_v.set_ylabel("Belt velocity (m/s)")
    ax_v.set_xlabel("Time (s)")
    ax_v.grid(True, alpha=0.3)
    ax_v.legend(fontsize=8, ncol=2)
    ax_v.set_xlim(0, t_max)
    files.append(_save(fig, folder / f"{tag}_stations.png"))

    fig, ax = plt.subplots(figsize=(10, 4.5))
    env = res.envelope_frame()
    # one line per contiguous run of a strand (the return strand has a piece at the head too)
    run_id = (env["strand"] != env["strand"].shift()).cumsum()
    labelled = set()
    for _, part in env.groupby(run_id):
        strand = part["strand"].iloc[0]
        style = "-" if strand == "carry" else "--"
        x = part["distance_m"]
        for col, colour, what, lw in (("max_tension_kN", "r", "max", 1.0), ("min_tension_kN", "b", "min", 1.0),
                                      ("static_tension_kN", "k", "static", 0.8)):
            label = f"{what} ({strand})"
            ax.plot(x, part[col], colour + style, lw=lw, label=None if label in labelled else label)
            labelled.add(label)
    _limit_lines(ax, res)
    for name, node in res.mesh.stations.items():
        if name in stations:
            ax.axvline(res.mesh.chain_s_m[node], color="0.7", lw=0.6)
            ax.annotate(name, (res.mesh.chain_s_m[node], 0.02), xycoords=("data", "axes fraction"), rotation=90,
                        fontsize=7, color="0.4")
    ax.set_xlabel("Distance along the belt from the take-up, in travel direction (m)")
    ax.set_ylabel("Belt tension (kN)")
    ax.set_title(f"{title}: tension envelope")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=3)
    ax.set_ylim(bottom=0)
    files.append(_save(fig, folder / f"{tag}_envelope.png"))

    fig, ax = plt.subplots(figsize=(10, 3.5))
    ax.plot(t, res.takeup_travel_m, color="tab:green")
    ax.set_xlabel("Time (s)")
    ax.set_ylabel("Take-up travel (m)")
    ax2 = ax.twinx()
    ax2.plot(t, res.takeup_tension_N / 1e3, color="tab:purple", lw=0.8)
    ax2.set_ylabel("Take-up belt tension (kN)", color="tab:purple")
    ax.set_title(f"{title}: take-up")
    ax.grid(True, alpha=0.3)
    ax.set_xlim(0, t_max)
    _events(ax, res, t_max)
    files.append(_save(fig, folder / f"{tag}_takeup.png"))
    files.append(plot_drives(res, folder / f"{tag}_drives.png", title, t_max))
    files.append(plot_spacetime(res, folder / f"{tag}_spacetime.png", title))
    return files


def plot_drives(res, path: Path, title: str, t_max: float) -> Path:
    """Torque (motor shaft, all motors of a pulley), power and slip of every drive pulley."""
    t = res.time_s
    fig, axs = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
    styles = ("-", "--", ":", "-.")
    for k, name in enumerate(res.drive_force_N):  # a line style each, so equal drives stay visible
        ls, lw = styles[k % len(styles)], 1.6 if k == 0 else 1.1
        axs[0].plot(t, res.drive_torque_Nm[name] / 1e3, label=name, lw=lw, ls=ls)
        axs[1].plot(t, res.drive_power_W[name] / 1e3, label=name, lw=lw, ls=ls)
        axs[2].plot(t, res.drive_slip_travel_m.get(name, np.zeros_like(t)), label=name, lw=lw, ls=ls)
    # the belt's pull on the pulley (the tension difference) at the motor shaft: the motors'
    # torque while they run, the brakes' or holdbacks' once the belt is held
    axs[0].set_ylabel("Shaft torque, motor side\n(motors + brakes) (kN m)")
    axs[1].set_ylabel("Power (kW)")
    axs[2].set_ylabel("Belt slip on the pulley (m)")
    axs[2].set_xlabel("Time (s)")
    axs[0].set_title(f"{title}: drives")
    for ax in axs:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
        _events(ax, res, t_max)
    axs[2].set_xlim(0, t_max)
    return _save(fig, path)


def front_segments(drives_s_m, carry_lo_m: float, carry_hi_m: float, loop_m: float,
                   speed_m_s: dict, t0_s: float, t_max_s: float) -> list[tuple]:
    """The straight lines of the space-time map: from each drive (its loop coordinate), one
    front against the travel direction and one with it, at each strand's wave speed, wrapping
    round the loop's ends (0 = loop_m), until both reach the far terminal (the tail for a
    drive at the head end, the head for one at the tail end), cut at t_max_s. Returns
    (strand, s_from, s_to, t_from, t_to) pieces; the carry strand is carry_lo_m..carry_hi_m.

    A head drive of a 1000 m loop (carry 500..990 m), carry front at 500 m/s:

    >>> segs = front_segments([995.0], 500.0, 990.0, 1000.0, {"carry": 500.0, "return": 1000.0}, 0.0, 10.0)
    >>> [(n, a, b, round(t1, 3)) for n, a, b, t0, t1 in segs if n == "carry"]
    [('carry', 990.0, 500.0, 0.985)]
    """
    out = []

    def walk(s_a: float, direction: int, s_stop: float) -> None:
        remaining = ((s_stop - s_a) * direction) % loop_m
        pos, t_a = s_a, t0_s
        while remaining > 1e-9 and t_a < t_max_s:
            if direction > 0:
                pos = 0.0 if pos >= loop_m else pos
                on_carry = carry_lo_m <= pos < carry_hi_m
                bound = carry_hi_m if on_carry else (carry_lo_m if pos < carry_lo_m else loop_m)
            else:
                pos = loop_m if pos <= 0.0 else pos
                on_carry = carry_lo_m < pos <= carry_hi_m
                bound = carry_lo_m if on_carry else (carry_hi_m if pos > carry_hi_m else 0.0)
            name = "carry" if on_carry else "return"
            c = speed_m_s.get(name, 0.0)
            if not c > 0:
                return
            step = min(abs(bound - pos), remaining)
            s_b, t_b = pos + direction * step, t_a + step / c
            if t_b > t_max_s:  # cut at the top of the plot
                s_b, t_b = pos + direction * c * (t_max_s - t_a), t_max_s
            if step > 0:
                out.append((name, pos, s_b, t_a, t_b))
            pos, t_a, remaining = pos + direction * step, t_b, remaining - step

    for sd in drives_s_m:
        d_tail = min((sd - carry_lo_m) % loop_m, (carry_lo_m - sd) % loop_m)
        d_head = min((sd - carry_hi_m) % loop_m, (carry_hi_m - sd) % loop_m)
        far = carry_lo_m if d_head <= d_tail else carry_hi_m
        walk(sd, -1, far)
        walk(sd, +1, far)
    return out


def plot_spacetime(res, path: Path, title: str) -> Path:
    """Tension change from the start, over distance along the belt (from the take-up) and
    time, with lines at the strands' wave speeds starting at each drive pulley when the event
    begins (the fronts a drive trip or start sends out)."""
    m = res.mesh
    dT = (res.element_tension_N - res.element_tension_N[0]) / 1e3
    s = 0.5 * (m.chain_s_m[:-1] + m.chain_s_m[1:])
    t = res.time_s
    lim = float(np.nanpercentile(np.abs(dT), 99.5)) or 1.0
    fig, ax = plt.subplots(figsize=(10, 6))
    im = ax.imshow(dT, aspect="auto", origin="lower", cmap="RdBu_r", vmin=-lim, vmax=lim,
                   extent=(float(s[0]), float(s[-1]), float(t[0]), float(t[-1])), interpolation="nearest")
    fig.colorbar(im, ax=ax, label="Tension change from t = 0 (kN)")
    t0 = min(res.events.values()) if res.events else 0.0
    t_hi = res.plot_end_s
    strand = np.array(m.node_strand[1:])
    c = res.wave_speed_m_s
    ends = float(m.chain_s_m[-1])
    carry_s = s[strand == "carry"]
    carry_lo = float(carry_s.min()) if carry_s.size else 0.0
    carry_hi = float(carry_s.max()) if carry_s.size else 0.0
    labelled = set()
    drives = [float(m.chain_s_m[dp.node]) for dp in m.drives]
    for name, s_a, s_b, t_a, t_b in front_segments(drives, carry_lo, carry_hi, ends, c, t0, t_hi):
        label = f"front at {c[name]:.0f} m/s ({name})"
        ax.plot([s_a, s_b], [t_a, t_b], "k-" if name == "carry" else "k--", lw=0.9,
                label=None if label in labelled else label)
        labelled.add(label)
    marks: dict[float, list[str]] = {}  # one label per position: a tail drive reads "tail, drive 1"
    for name, node in m.stations.items():
        if name in ("take-up", "tail") or name in res.drive_force_N:
            marks.setdefault(round(float(m.chain_s_m[node]), 1), []).append(name)
    for x, names in marks.items():
        ax.axvline(x, color="0.5", lw=0.5)
        ax.annotate(", ".join(names), (x, 0.99), xycoords=("data", "axes fraction"), rotation=90, fontsize=7,
                    va="top", color="0.3")
    ax.set_xlim(float(s[0]), float(s[-1]))
    ax.set_ylim(float(t[0]), t_hi)
    ax.set_xlabel("Distance along the belt from the take-up, in travel direction (m)")
    ax.set_ylabel("Time (s)")
    ax.set_title(f"{title}: space-time map of the tension change")
    ax.legend(fontsize=7, loc="upper right")
    return _save(fig, path)


def plot_comparison(results: dict, path: Path, conveyor: str) -> Path:
    """Every scenario's tension envelope (max and min along the belt) on one plot."""
    fig, ax = plt.subplots(figsize=(10, 5))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    static_done = False
    for k, (name, res) in enumerate(results.items()):
        env = res.envelope_frame()
        col = colours[k % len(colours)]
        ax.plot(env["distance_m"], env["max_tension_kN"], color=col, lw=1.1, label=f"{name}: max")
        ax.plot(env["distance_m"], env["min_tension_kN"], color=col, lw=1.1, ls="--", label=f"{name}: min")
        if not static_done:
            ax.plot(env["distance_m"], env["static_tension_kN"], color="k", lw=0.8, label="static (running)")
            static_done = True
    if results:
        _limit_lines(ax, next(iter(results.values())))
    ax.set_xlabel("Distance along the belt from the take-up, in travel direction (m)")
    ax.set_ylabel("Belt tension (kN)")
    ax.set_title(f"{conveyor}: tension envelopes of all scenarios")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, ncol=3)
    ax.set_ylim(bottom=0)
    return _save(fig, path)


def plot_all_scenarios(results: dict, folder: Path, tag: str) -> list[Path]:
    """Every scenario's plots, and the comparison of their envelopes."""
    files = []
    for name, res in results.items():
        files += plot_scenario(res, folder, f"{tag}_{name.replace(' ', '_')}")
    if results:
        files.append(plot_comparison(results, folder / f"{tag}_scenarios_envelopes.png", tag))
    return files
