"""Material on the move (issue 12): the belt's inertia and the carry strand's sag law follow
the material the belt carries, not the load case's.

References the code did not produce: the kinetic energy 1/2 dm v^2 of mass put on a moving
node; the exact inverse of the sag law (Newton on the catenary, ``SagLaw.tension``) at the
weight an element carries after the change; the stable time step h / c of the emptied strand;
the belt and idler mass per metre written out from the design's inputs.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from conveyor_calc.dynamics import G, ChainModel, SagLaw, TensionTable, critical_time_step, simulate
from conveyor_calc.dynamics.scenarios import simulate_scenario
from conveyor_calc.model import Scenario
from conveyor_calc.model.build import design_from_dict
from conveyor_calc.static.run import run_static
from conveyor_calc.static.tension import IDLER_REDUCED_MASS_FACTOR
from tests.conftest import sample_dict

EA = 2.7e8


def _free_chain(n=20, h=5.0, mpm=100.0, **kw):
    m = np.full(n + 1, mpm * h)
    m[[0, -1]] *= 0.5
    return ChainModel(m, np.full(n, h), TensionTable.linear(EA), **kw)


def test_the_load_edge_travels_sharp_and_mass_is_conserved():
    """On a uniform carry of 5 m cells, a load with a sharp back edge travelling 345 m (a
    BC101 start) keeps its edge (10-90 %) within four to five cells around the exact,
    translated edge (first-order upwind: 18 cells), without overshoot, conserving mass to
    round-off."""
    import types

    from conveyor_calc.dynamics.material import MaterialTracker
    n, h = 400, 5.0
    mat = np.zeros(n + 1)
    mat[20:] = 2500.0
    mesh = types.SimpleNamespace(node_strand=["carry"] * (n + 1), length_m=np.full(n, h), n_nodes=n + 1,
                                 material_kg=mat, node_sin_slope=np.zeros(n + 1),
                                 mass_per_m_kg_m=np.full(n + 1, 600.0), node_chainage_m=np.arange(n + 1) * h)
    tr = MaterialTracker(mesh, feed_kg_s=0.0, loading_chainage_m=None, design_speed_m_s=5.75)
    v, dt = 5.75, 0.25
    steps = int(round(345.0 / (v * dt)))
    m_total = float(tr.m.sum())
    for k in range(steps):
        tr.step(k * dt, np.full(n + 1, v), dt, feeding=False)
    s = np.arange(n + 1) * h
    fill = tr.m / tr.L / (2500.0 / h)
    edge = 19.5 * h + v * dt * steps
    lo, hi = s[np.argmax(fill > 0.1)], s[np.argmax(fill > 0.9)]
    assert lo < edge < hi and hi - lo <= 4.5 * h
    assert fill.max() <= 1.0 + 1e-12 and fill.min() >= 0.0
    assert tr.on_belt_kg + tr.discharged_kg == pytest.approx(m_total, rel=1e-12)


def test_mass_put_on_a_moving_belt_keeps_its_speed_and_its_energy_is_booked():
    """A chain in uniform motion given more mass on half its nodes moves on at the same speed
    (the material arrives with the belt's speed); the ledger books 1/2 dm v^2 as the
    material's work and still closes."""
    v0, dm = 2.0, 300.0
    model = _free_chain()
    add = np.arange(5, 15)
    calls = []

    def ctl(t, st):
        calls.append(t)
        if len(calls) == 3:
            st.mass_update = (add, st.mass[add] + dm)

    r = simulate(model, 1.0, v0=v0, controller=ctl, control_interval=0.1, record_nodes=[0, 10, 20])
    assert np.allclose(r.v[-1], v0, rtol=1e-12)
    assert np.allclose(r.mass_final[add], model.mass[add] + dm)
    assert r.energy.work_material[-1] == pytest.approx(0.5 * dm * add.size * v0**2, rel=1e-9)
    assert abs(r.energy.residual[-1]) < 1e-9 * r.energy.scale()


def test_an_element_given_the_sag_law_of_its_new_weight_takes_the_exact_tension():
    """An element held at a fixed chord length that takes the table of a heavier weight
    carries the tension of the exact sag law (catenary, Newton inverse) at that weight (more
    weight on the same chord pulls harder); the strain energy difference goes to the ledger."""
    a, h = 1.5, 5.0
    light, heavy = (SagLaw(a, q * G, EA) for q in (62.0, 580.0))
    tabs = [light.table(T_max=4e6), heavy.table(T_max=4e6)]
    eps = float(light.strain(80e3))
    model = ChainModel(np.array([300.0, 300.0]), np.array([h]), tabs, table_index=[0], strain0=[eps], fixed=[0, 1])
    n = []

    def ctl(t, st):
        n.append(t)
        if len(n) == 2:
            st.table_update = ([0], [1])

    r = simulate(model, 0.05, dt=1e-3, controller=ctl, control_interval=0.01, record_elements=[0], output_every=1)
    assert r.tension[0, 0] == pytest.approx(80e3, rel=1e-5)
    assert r.tension[-1, 0] == pytest.approx(float(heavy.tension(eps)), rel=1e-5)
    assert r.tension[-1, 0] > 1.5 * 80e3  # the heavier span sags more: far more tension on the same chord
    assert r.table_index_final[0] == 1
    dU = h * float(tabs[1].energy(eps) - tabs[0].energy(eps))
    assert r.energy.work_material[-1] == pytest.approx(dU, rel=1e-9)


def test_the_stable_step_is_taken_with_the_emptied_masses_and_lighter_is_refused():
    model = _free_chain()
    half = _free_chain(mass_min=_free_chain().mass / 4.0)
    assert critical_time_step(half) == pytest.approx(critical_time_step(model) / 2.0, rel=1e-12)

    def too_light(t, st):
        st.mass_update = ([3], [0.1 * st.mass[3]])

    with pytest.raises(ValueError, match="mass_min"):
        simulate(half, 0.1, controller=too_light, control_interval=0.05)


@pytest.fixture(scope="module")
def bc101():
    d = design_from_dict(sample_dict("bc101"))
    return d, run_static(d, (d.criteria.governing_method,))


def test_braking_empties_the_belt_behind_the_loading_point(bc101):
    """Feeding stops at the trip while the belt runs on: the load's back edge moves from the
    loading point by the belt's travel (the exact solution of the transport, a translated
    step). Behind it the carry nodes end with the belt and idler mass only (the design's
    numbers, written out here) and the elements there with the empty belt's sag law; ahead of
    it the belt stays loaded, the edge within a few elements of the exact one."""
    d, st = bc101
    res = simulate_scenario(d, st, Scenario(name="b", kind="brake", duration_s=20.0))
    mesh, sim = res.mesh, res.sim
    carry = np.array([s == "carry" for s in mesh.node_strand]) & (mesh.material_kg > 0)
    travel = float(np.median(sim.x_final[carry]))
    assert travel > 20.0
    c = mesh.node_chainage_m
    load = d.material.loading_chainage_m if d.material.loading_chainage_m is not None else 0.0
    edge = load + travel
    h = float(np.median(mesh.length_m))
    empty = mesh.mass_kg - mesh.material_kg
    behind = np.nonzero(carry & (c < edge - 2.5 * h))[0]
    ahead = np.nonzero(carry & (c > edge + 2.5 * h) & (c < edge + 100.0))[0]
    assert behind.size >= 2 and ahead.size >= 10
    idler_per_m = d.carry_idlers.rotating_mass_kg / d.carry_idlers.spacing_m * IDLER_REDUCED_MASS_FACTOR
    empty_per_m = d.belt.mass_kg_m + idler_per_m
    inner = behind[1:]  # (the first is half an element of tail-side belt)
    assert empty[inner] == pytest.approx(empty_per_m * mesh.length_m[inner], rel=1e-6)
    fill_behind = (sim.mass_final[behind] - empty[behind]) / mesh.material_kg[behind]
    fill_ahead = (sim.mass_final[ahead] - empty[ahead]) / mesh.material_kg[ahead]
    assert np.all(fill_behind < 0.1) and np.all(fill_ahead > 0.9)
    els = behind[behind + 1 < mesh.n_nodes]
    els = els[mesh.level_set[els] >= 0]
    assert els.size >= 1
    levels = [list(mesh.level_tables[mesh.level_set[j]]).index(sim.table_index_final[j]) for j in els]
    assert max(levels) <= 2  # within 10 % of the empty belt's sag law
    far = np.nonzero(carry & (c > edge + 50.0))[0]
    # (to the belt strain: a stretching belt spreads its load)
    assert sim.mass_final[far[5:-5]] == pytest.approx(mesh.mass_kg[far[5:-5]], rel=1e-3)
    assert "inertia and the carry strand's sag law follow it" in " ".join(res.warnings)
    assert res.energy_error < 1e-3


def test_a_restart_begins_with_the_partly_loaded_belt_the_stop_left(bc101):
    """The second part of a restart starts from the material where the stop left it: its
    node masses follow the tracker's material (gap and all), and feeding resumes."""
    d, st = bc101
    res = simulate_scenario(d, st, Scenario(name="r", kind="restart", duration_s=40.0, restart_at_s=15.0))
    h = res.material_history
    t, on = h[:, 0], h[:, 1]
    at_restart = on[np.searchsorted(t, 15.0)]
    assert at_restart < res.mesh.material_kg.sum()  # part of the load left over the head
    assert h[-1, 2] > 0.0  # feeding resumed after the restart
    mesh = res.mesh
    empty = mesh.mass_kg - mesh.material_kg
    drives = [dp.node for dp in mesh.drives]
    carry = np.nonzero((mesh.material_kg > 0) & ~np.isin(np.arange(mesh.n_nodes), drives))[0]
    # the belt's masses at the end are the empty belt plus the material the tracker holds
    # (but for the drive nodes, which keep their mass: at most one element's load each)
    assert np.all(res.sim.mass_final[carry] >= empty[carry] - 1e-9)
    on_nodes = float(res.sim.mass_final[carry].sum() - empty[carry].sum())
    slack = len(drives) * float(mesh.length_m.max()) * d.material_load_kg_m
    assert abs(on_nodes - float(h[-1, 1])) <= slack
    assert on_nodes > 0.5 * float(h[-1, 1])


def test_the_level_tables_span_empty_to_loaded_on_each_carry_span(bc101):
    d, st = bc101
    res = simulate_scenario(d, st, Scenario(name="h", kind="hold", duration_s=1.0))
    mesh = res.mesh
    assert mesh.level_fraction[0] == 0.0 and mesh.level_fraction[-1] == 1.0
    j = int(np.nonzero(mesh.level_set >= 0)[0][0])
    row = mesh.level_tables[mesh.level_set[j]]
    T = 60e3
    strains = [float(mesh.tables[k].strain(T)) for k in row]
    assert np.all(np.diff(strains) < 0)  # more material, more sag: less chord at the same tension
    pitch = d.carry_idlers.spacing_m
    for k, f in ((row[0], 0.0), (row[len(row) // 2], mesh.level_fraction[len(row) // 2])):
        q = d.belt.mass_kg_m + f * d.material_load_kg_m
        cos = _cos_of(mesh, j)
        law = SagLaw(pitch, q * G * cos, mesh.EA_N, EI=d.belt.bending_stiffness_Nm2)
        eps = float(law.strain(T))
        assert float(mesh.tables[k](eps)) == pytest.approx(T, rel=5e-3)  # (weights share a table within 0.25 %)


def _cos_of(mesh, j):
    dz = mesh.node_elevation_m[j + 1] - mesh.node_elevation_m[j]
    return math.sqrt(max(1.0 - (dz / mesh.length_m[j]) ** 2, 0.0))


def test_a_stiffer_table_than_the_step_was_taken_with_is_refused():
    """The explicit step is stable for the tables it was computed with (h / c, c from the
    steepest slope): a controller may not switch an element to a stiffer one."""
    model = ChainModel(np.full(3, 100.0), np.full(2, 5.0), [TensionTable.linear(EA / 4), TensionTable.linear(EA)],
                       table_index=[0, 0])

    def stiffer(t, st):
        st.table_update = ([1], [1])

    with pytest.raises(ValueError, match="stiffer"):
        simulate(model, 0.1, controller=stiffer, control_interval=0.01)
