"""Benchmark of the dynamic FEM core: ``python benchmarks/bench_dynamics.py [--quick]``.

Representative problem (numbers documented here, not taken from the design model): an
emergency stop of the seed paper's case-study conveyor (BC101, 1820 m, 51 m lift, 5.75 m/s,
10,700 t/h, 1800 mm steel cord belt, four 1350 kW head drives each with a 2.7 kNm high-speed
brake; take-up winch locked during braking, so the take-up is a rigid point of the closed loop).

Assumed values (the paper does not state them):

* belt: 1800 mm steel cord, ST2500 class: q_B = 60 kg/m, EA = 3.6e8 N (200 kN/mm per mm of
  width x 1800 mm), EI = 0 (catenary sag);
* material q_G = 10,700 / 3.6 / 5.75 = 516.9 kg/m on the carry strand (physics.md §1);
* idlers: carry pitch 1.5 m, reduced rotating mass 36 kg/m; return pitch 4.5 m, 10 kg/m;
* drag (ISO 5048 form, f = 0.020): F_H per metre = f g (q_R + q_B [+ q_G]); 70 % Coulomb,
  30 % proportional to speed (at 5.75 m/s);
* lift: uniform incline of the carry strand, return strand declines;
* drive pulley R = 0.8 m, gearbox 21.7, 4 motors of 25 kg m^2: reflected inertia 4 J i^2/R^2
  = 73.6 t plus 6 t of pulleys at the drive node; brakes 4 x 2.7 kNm -> 293 kN at the belt;
* take-up tension 80 kN (carry-side tail tension above the 1.5 % sag limit, 71 kN);
* Kelvin-Voigt damping: loss factor 0.1 at 1 Hz -> eta = 0.0159 s;
* scenario: steady running at 5.75 m/s at t = 0 (static tensions from the node balance),
  drive torque falls to zero within 0.1 s, brakes apply from 0.5 s to full at 1.0 s, the belt
  stops after ~9 s and is held at rest to 60 s.

Element length 5 m -> 728 elements (3640 m loop).  The baseline integrates *the same*
right-hand side (same tension tables, damping, drag regularised with v_reg = 0.01 m/s --
the integrator is run in that regularised mode for the comparison) with
``scipy.integrate.solve_ivp``; accuracy = the dynamic peak of the tail tension (about 5x its
static value when the locked take-up makes the return strand carry the brake force) and the
minimum belt tension, each within 1 % of a reference run with a quarter of the time step.
Timing numbers are printed, never asserted.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from conveyor_calc.dynamics import (Actuator, ChainModel, SagLaw, equilibrium_tensions,  # noqa: E402
                                    eta_from_loss_factor, reflected_mass, simulate,
                                    torque_to_force)

g = 9.81
L_CONV, LIFT, V0 = 1820.0, 51.0, 5.75
Q_B, Q_G, Q_RO, Q_RU = 60.0, 10_700 / 3.6 / V0, 36.0, 10.0
EA = 3.6e8
A_CARRY, A_RETURN = 1.5, 4.5
F_DRAG = 0.020
T_TU = 80e3
R_PULLEY, RATIO, J_MOTOR = 0.8, 21.7, 25.0
ETA = eta_from_loss_factor(0.1, 1.0)
HEAD_TO_TAKEUP = 20.0


def build(h_target: float = 5.0, v_reg: float | None = None):
    """Closed loop from the take-up (node 0): return strand to the tail, carry strand to the
    head drive, 20 m back to the take-up.  Returns (model, info dict)."""
    loop = 2 * L_CONV
    n_el = int(round(loop / h_target))
    h = loop / n_el
    N = n_el  # closed loop: N nodes = N elements
    s = np.arange(N) * h                           # node stations along the belt from the take-up
    ret_len = L_CONV - HEAD_TO_TAKEUP
    carry = (s >= ret_len) & (s < ret_len + L_CONV)
    sc = (np.arange(N) + 0.5) * h
    carry_el = (sc >= ret_len) & (sc < ret_len + L_CONV)
    mp = np.where(carry, Q_B + Q_G + Q_RO, Q_B + Q_RU)
    m = mp * h
    drive = int(round((ret_len + L_CONV) / h)) % N
    m[drive] += 4 * reflected_mass(J_MOTOR, R_PULLEY, RATIO) + 6000.0
    sin_t = LIFT / L_CONV
    down = (s < ret_len)                           # return strand declines towards the tail
    f_const = np.where(carry, -(Q_B + Q_G) * g * sin_t, np.where(down, Q_B * g * sin_t, 0.0)) * h
    F_H = F_DRAG * g * np.where(carry, Q_RO + Q_B + Q_G, Q_RU + Q_B) * h
    coulomb = 0.7 * F_H
    viscous = 0.3 * F_H / V0
    tabs = [SagLaw(A_RETURN, Q_B * g, EA).table(), SagLaw(A_CARRY, (Q_B + Q_G) * g, EA).table()]
    tid = carry_el.astype(np.int64)
    f_run = f_const - coulomb - viscous * V0
    F_drive = -f_run.sum()
    f_run[drive] += F_drive
    T0 = equilibrium_tensions(f_run, T_TU, closed=True)
    e0 = np.array([tabs[k].strain(T) for k, T in zip(tid, T0)])
    F_brake = 4 * torque_to_force(2700.0, R_PULLEY, RATIO)
    acts = [Actuator(drive, "force", [F_drive, 0.0], [0.0, 0.1]),
            Actuator(drive, "brake", [0.0, F_brake], [0.5, 1.0])]
    model = ChainModel(m, np.full(N, h), tabs, tid, closed=True, strain0=e0, eta=ETA,
                       f_const=f_const, coulomb=coulomb, viscous=viscous, v_reg=v_reg,
                       actuators=acts)
    info = dict(n_el=n_el, h=h, drive=drive, tail=int(round(ret_len / h)), F_drive=F_drive,
                F_brake=F_brake, T0=T0)
    return model, info


# --------------------------------------------------------------------------------------------
# the same right-hand side for solve_ivp
# --------------------------------------------------------------------------------------------

def make_rhs(model: ChainModel):
    """The integrator's right-hand side for ``solve_ivp`` (closed loop, regularised Coulomb).

    State ``y = [eps (N elements), v (N nodes)]``: element strains rather than displacements,
    so that the tolerances act on the quantity that sets the tension (the displacements grow
    to tens of metres while a 1 kN tension change is 1e-5 m of elongation); this is the
    formulation most favourable to an error-controlled ODE solver."""
    N = model.n_nodes
    tabs = model.tables
    tid = model.table_index
    groups = []
    for k, tab in enumerate(tabs):
        idx = np.nonzero(tid == k)[0]
        grid = np.concatenate([tab.bp[j] + tab.de[j] * np.arange(tab.count[j])[(0 if j == 0 else 1):]
                               for j in range(len(tab.de))])
        Tg = np.concatenate([tab.T[tab.offset[j]:tab.offset[j] + tab.count[j]][(0 if j == 0 else 1):]
                             for j in range(len(tab.de))])
        groups.append((idx, grid, Tg, tab))
    inv_h = 1.0 / model.length
    cd = model.eta * model.damping_EA / model.length
    m = model.mass
    fconst = model.f_const
    coul = model.coulomb.copy()
    visc = model.viscous
    v_reg = model.v_reg
    acts = [(a.node, a.kind, *a.signal()) for a in model.actuators]

    def tension_el(e):
        T = np.empty(N)
        for idx, grid, Tg, tab in groups:
            ee = e[idx]
            Ti = np.interp(ee, grid, Tg)
            lo = ee < grid[0]
            hi = ee > grid[-1]
            if lo.any():
                ramp = Tg[0] / (grid[0] - tab.eps_slack)
                Ti[lo] = np.maximum(ee[lo] - tab.eps_slack, 0.0) * ramp
            if hi.any():
                Ti[hi] = Tg[-1] + tab.slope_end * (ee[hi] - grid[-1])
            T[idx] = Ti
        return T

    def total(e, v):
        T_el = tension_el(e)
        return T_el + np.where(T_el > 0, cd * (np.roll(v, -1) - v), 0.0)

    def rhs(t, y):
        e = y[:N]
        v = y[N:]
        T = total(e, v)
        F = T - np.roll(T, 1) + fconst - visc * v
        fc = coul.copy()
        for node, kind, ts, ys in acts:
            val = np.interp(t, ts, ys)
            if kind == "force":
                F[node] += val
            else:
                fc[node] += max(val, 0.0)
        F -= fc * np.clip(v / v_reg, -1.0, 1.0)
        return np.concatenate(((np.roll(v, -1) - v) * inv_h, F / m))

    def tensions(y):  # total tension for states y (2N, k) -> (k, N)
        return np.array([total(col[:N], col[N:]) for col in np.atleast_2d(y.T)])

    return rhs, tensions


def jac_pattern(N):
    """Sparsity of d(rhs)/dy for the closed loop: eps_j <- v_j, v_j+1; v_i <- eps_i-1, eps_i,
    v_i-1, v_i, v_i+1."""
    from scipy.sparse import lil_matrix
    P = lil_matrix((2 * N, 2 * N), dtype=np.int8)
    for j in range(N):
        P[j, N + j] = P[j, N + (j + 1) % N] = 1
        for k in (-1, 0, 1):
            P[N + j, N + (j + k) % N] = 1
        P[N + j, j] = P[N + j, (j - 1) % N] = 1
    return P.tocsr()


def run_ivp(model, t_span, method, rtol, v0, t_eval, tail):
    from scipy.integrate import solve_ivp
    rhs, tensions = make_rhs(model)
    N = model.n_nodes
    y0 = np.concatenate((model.strain0, np.full(N, v0)))
    # absolute tolerances: strain 1e-8 (3.6 N of tension), velocity 1e-4 m/s
    atol = np.concatenate((np.full(N, 1e-8), np.full(N, 1e-4)))
    kw = {}
    if method in ("BDF", "Radau"):
        kw["jac_sparsity"] = jac_pattern(N)
    t0 = time.perf_counter()
    c0 = time.thread_time()
    sol = solve_ivp(rhs, (0.0, t_span), y0, method=method, rtol=rtol, atol=atol, t_eval=t_eval, **kw)
    wall = time.perf_counter() - t0
    cpu = time.thread_time() - c0
    if not sol.success:
        return wall, cpu, math.nan, math.nan, sol
    T = tensions(sol.y)
    return wall, cpu, T[:, tail].max(), T.min(), sol


def metrics(res, tail):
    """Peak tension of the tail element and minimum belt tension from 10 ms records."""
    return res.tension[:, tail].max(), res.tension.min()


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="shorter baseline span (3 s)")
    ap.add_argument("--span", type=float, default=None, help="baseline span [s] (default 6 s: "
                    "covers the tail peak at 2.3 s and the minimum tension at 5.2 s)")
    args = ap.parse_args(argv)
    T_END = 60.0

    model, info = build(5.0)
    tail = info["tail"]
    print(f"# Dynamic FEM benchmark: BC101 emergency stop, {info['n_el']} elements of "
          f"{info['h']:.3f} m (closed loop, take-up locked), {T_END:.0f} s simulated\n")
    print(f"Static state: drive force {info['F_drive'] / 1e3:.1f} kN, brakes {info['F_brake'] / 1e3:.1f} kN, "
          f"tensions {info['T0'].min() / 1e3:.1f}-{info['T0'].max() / 1e3:.1f} kN, "
          f"tail {info['T0'][tail] / 1e3:.1f} kN; eta = {ETA:.4f} s.  Host: {_host()}\n")

    t0 = time.perf_counter()
    simulate(model, 0.01, v0=V0, energy=False)
    print(f"numba compile / cache load: {time.perf_counter() - t0:.2f} s\n")

    # 1. production run, 60 s
    r = simulate(model, T_END, v0=V0, record_nodes=[info["drive"], tail], output_interval=0.05)
    r_ne = simulate(model, T_END, v0=V0, output_interval=0.05, energy=False)
    jmin = int(np.argmin(r.T_min))
    print("## Production run (set-valued Coulomb friction and brakes: the belt is held at rest)\n")
    print("| quantity | value |\n|---|---|")
    print(f"| time step dt | {r.dt * 1e3:.3f} ms ({r.n_steps} steps, {r.n_steps * info['n_el']:.3g} element-steps) |")
    print(f"| wall time, energy ledger on | {r.wall_time:.3f} s = {r.ns_per_element_step:.2f} ns per element-step "
          f"(CPU {r.cpu_ns_per_element_step:.2f} ns) |")
    print(f"| wall time, energy ledger off | {r_ne.wall_time:.3f} s = {r_ne.ns_per_element_step:.2f} ns per element-step "
          f"(CPU {r_ne.cpu_ns_per_element_step:.2f} ns) |")
    print(f"| tail tension peak | {r.T_max[tail] / 1e3:.1f} kN at t = {r.T_max_time[tail]:.2f} s "
          f"({r.T_max[tail] / info['T0'][tail]:.1f} x static) |")
    print(f"| minimum tension | {r.T_min[jmin] / 1e3:.1f} kN at element {jmin}, t = {r.T_min_time[jmin]:.2f} s |")
    print(f"| drive node speed at {T_END:.0f} s | {r.v[-1, 0]:.1e} m/s |")
    print(f"| energy balance error | {r.energy.relative_error():.1e} |\n")

    # 2. scaling with element count
    print(f"## Cost against element count ({T_END:.0f} s, energy ledger off)\n")
    print("| elements | h [m] | dt [ms] | steps | wall [s] | ns / element-step (wall) | (CPU) |")
    print("|---|---|---|---|---|---|---|")
    for h in (20.0, 10.0, 5.0, 2.5):
        mod_h, inf_h = build(h)
        simulate(mod_h, 0.01, v0=V0, energy=False)
        rr = simulate(mod_h, T_END, v0=V0, output_interval=0.05, energy=False)
        print(f"| {inf_h['n_el']} | {inf_h['h']:.2f} | {rr.dt * 1e3:.3f} | {rr.n_steps} | "
              f"{rr.wall_time:.3f} | {rr.ns_per_element_step:.2f} | {rr.cpu_ns_per_element_step:.2f} |")
    print()
    print(f"Variants at {info['n_el']} elements ({T_END:.0f} s, energy ledger off):\n")
    print("| variant | dt [ms] | wall [s] | ns / element-step (wall) | (CPU) |\n|---|---|---|---|---|")
    import dataclasses
    for label, mod_v in (("as above (damped, set-valued friction)", model),
                         ("regularised friction (v_reg = 0.01 m/s)", build(5.0, v_reg=0.01)[0]),
                         ("no Kelvin-Voigt damping (cfl 0.9)", dataclasses.replace(model, eta=0.0))):
        kw = dict(cfl=0.9) if not np.any(mod_v.eta) else {}
        simulate(mod_v, 0.01, v0=V0, energy=False, **kw)
        rv = simulate(mod_v, T_END, v0=V0, output_interval=0.05, energy=False, **kw)
        print(f"| {label} | {rv.dt * 1e3:.3f} | {rv.wall_time:.3f} | {rv.ns_per_element_step:.2f} | "
              f"{rv.cpu_ns_per_element_step:.2f} |")
    print()

    # 3. baseline: the same right-hand side (regularised Coulomb) with solve_ivp
    span = args.span if args.span else (3.0 if args.quick else 6.0)
    model_r, _ = build(5.0, v_reg=0.01)
    t_eval = np.arange(0.0, span + 1e-9, 0.01)
    dt0 = simulate(model_r, 1e-3, v0=V0).dt
    all_el = np.arange(model_r.n_elements)
    ref = simulate(model_r, span, v0=V0, dt=dt0 / 4, output_interval=0.01, record_elements=all_el,
                   energy=False)
    # the timed run (envelopes only), best of 5: at about 20 ms one run is at the mercy of the
    # scheduler; a baseline that takes under 2 s is likewise timed best of 3 (below)
    mine = min((simulate(model_r, span, v0=V0, energy=False) for _ in range(5)), key=lambda r: r.wall_time)
    mine_rec = simulate(model_r, span, v0=V0, output_interval=0.01, record_elements=all_el,
                        energy=False)
    P_ref, m_ref = metrics(ref, tail)
    P_me, m_me = metrics(mine_rec, tail)
    print(f"## Baseline: scipy.integrate.solve_ivp, same right-hand side, {span:.0f} s span\n")
    print("Same model with the Coulomb drag and brakes regularised (v_reg = 0.01 m/s) in both "
          "integrators.  Accuracy: peak tail tension and minimum belt tension from states every "
          f"10 ms against a reference run of this integrator with dt/4 = {dt0 / 4 * 1e3:.3f} ms "
          f"(tail peak {P_ref / 1e3:.2f} kN, minimum {m_ref / 1e3:.2f} kN).  "
          "Speed-up = baseline wall time / this integrator's wall time for the same span (runs "
          "under 2 s: best of 3, this integrator best of 5).\n")
    print("| integrator | settings | wall [s] | CPU [s] | tail peak error | minimum error | speed-up |")
    print("|---|---|---|---|---|---|---|")
    print(f"| this (IMEX leapfrog, numba) | dt = {mine.dt * 1e3:.3f} ms | {mine.wall_time:.3f} | {mine.cpu_time:.3f} | "
          f"{P_me / P_ref - 1:+.2%} | {m_me / m_ref - 1:+.2%} | 1 |")
    best = None
    ladders = (("RK45", (1e-3, 1e-4, 1e-5)), ("LSODA", (1e-3, 1e-4, 1e-5)),
               ("BDF", (1e-3, 1e-4, 1e-5)))
    for method, rtols in ladders:   # loosest tolerance that meets the 1 % criterion
        for rtol in rtols:
            wall, cpu, Pk, mn, sol = run_ivp(model_r, span, method, rtol, V0, t_eval, tail)
            if wall < 2.0:  # short enough to time best of 3, as this integrator is
                for _ in range(2):
                    again = run_ivp(model_r, span, method, rtol, V0, t_eval, tail)
                    if again[0] < wall:
                        wall, cpu = again[0], again[1]
            e1, e2 = Pk / P_ref - 1, mn / m_ref - 1
            ok = abs(e1) < 0.01 and abs(e2) < 0.01
            label = f"solve_ivp {method}" + (" (sparse Jacobian)" if method == "BDF" else "")
            print(f"| {label} | rtol={rtol:g}, nfev={sol.nfev} | {wall:.2f} | {cpu:.2f} | {e1:+.2%} | "
                  f"{e2:+.2%}{'' if ok else ' (fails 1 %)'} | {wall / mine.wall_time:.0f}x |")
            if ok:
                if best is None or wall < best[0]:
                    best = (wall, method, rtol)
                break
    if best:
        print(f"\nFastest baseline within 1 %: {best[1]} rtol={best[2]:g}, {best[0]:.2f} s; this integrator "
              f"{mine.wall_time:.3f} s -> {best[0] / mine.wall_time:.0f}x faster on the {span:.0f} s span.")
    print("\nTargets: < 10 ns per element-step, >= 20x faster than solve_ivp (timings vary with the host's "
          "load; CPU columns are per-thread CPU time).")


def _host():
    import os
    import platform
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = math.nan
    return f"{platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, load {load:.2f}"


if __name__ == "__main__":
    main()
