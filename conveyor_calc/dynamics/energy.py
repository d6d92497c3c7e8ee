r"""Energy bookkeeping of the lumped belt model (used by :mod:`.integrator`).

Balance (belt only; the take-up carriage and drive rotors outside the belt are reached
through the work they do on the belt):

.. math::  [K + U]_0^t = W_{ext} + W_{prescribed} + W_{take-up} + W_{drag} + W_{damping}
           + W_{material}

* ``K`` kinetic energy [J].  With leapfrog velocities at half steps the integrator uses
  ``K_n = 1/2 sum m_i v_i^{n-1/2} v_i^{n+1/2}``, which together with ``U`` is *exactly*
  conserved by the scheme for a linear spring chain (the discrete energy of Stormer-Verlet),
  so the balance closes to round-off for linear laws and to ``O(dt^2)`` for the sag law.
* ``U = sum_j h_j \int_{eps_slack}^{eps_j} T(eps) d eps`` strain energy [J], exact for the
  piecewise-linear tension table (:meth:`TensionTable.energy`).
* Works [J] are sums over steps of impulse ``J_i`` times the step-mean velocity
  ``(v^{n-1/2} + v^{n+1/2}) / 2``: external (constant, ``f_ext``, drives), prescribed-velocity
  reactions, take-up, drag (Coulomb, brakes, viscous; <= 0) and Kelvin-Voigt damping (<= 0).
  Dissipation = ``-(W_drag + W_damping) >= 0``.
* ``W_material`` [J]: the kinetic energy ``1/2 dm v^2`` of material that a controller put on
  (or took off) a node, and the strain energy change of an element given the sag law of the
  weight it now carries at its present strain (material on the move).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["EnergyLedger", "kinetic_energy", "strain_energy"]


def kinetic_energy(mass, v):
    r"""``K = 1/2 sum m_i v_i^2`` [J]; ``mass`` [kg], ``v`` [m/s].

    >>> kinetic_energy([2.0, 4.0], [1.0, 0.5])
    1.5
    """
    m = np.asarray(mass, dtype=float)
    v = np.asarray(v, dtype=float)
    return float(0.5 * np.sum(m * v * v))


def strain_energy(tables, table_index, strain, length):
    r"""``U = sum_j h_j \int_{eps_slack}^{eps_j} T d eps`` [J] for element strains ``strain``
    [-], lengths ``length`` [m] and tension tables (a list indexed by ``table_index``).

    >>> from conveyor_calc.dynamics.sag import TensionTable
    >>> strain_energy([TensionTable.linear(1000.0)], [0, 0], [0.1, -0.1], [2.0, 2.0])
    10.0
    """
    tab_idx = np.broadcast_to(np.asarray(table_index), np.shape(strain))
    eps = np.asarray(strain, dtype=float)
    h = np.broadcast_to(np.asarray(length, dtype=float), eps.shape)
    U = 0.0
    for k in np.unique(tab_idx):
        sel = tab_idx == k
        U += float(np.sum(h[sel] * tables[int(k)].energy(eps[sel])))
    return U


@dataclass
class EnergyLedger:
    """Energy terms at the output times [J] (cumulative works since the start)."""

    t: np.ndarray
    kinetic: np.ndarray
    strain: np.ndarray
    work_external: np.ndarray
    work_drag: np.ndarray
    work_damping: np.ndarray
    work_takeup: np.ndarray
    work_prescribed: np.ndarray
    #: kinetic and strain energy brought onto the belt by material on the move (a node's mass
    #: or an element's sag law changed at a control step, ``ControlState.mass_update`` /
    #: ``table_update``) [J]; ``None``: none
    work_material: np.ndarray | None = None

    @property
    def mechanical(self):
        """``K + U`` [J]."""
        return self.kinetic + self.strain

    @property
    def work_in(self):
        """Work done on the belt by external, prescribed and take-up forces, and the energy the
        material on the move brought [J]."""
        w = self.work_external + self.work_prescribed + self.work_takeup
        return w if self.work_material is None else w + self.work_material

    @property
    def dissipated(self):
        """Energy dissipated by drag, friction, brakes and damping [J] (>= 0)."""
        return -(self.work_drag + self.work_damping)

    @property
    def residual(self):
        """``[K + U]_0^t - W_in + D`` [J]; zero for a perfect balance."""
        return (self.mechanical - self.mechanical[0]) - self.work_in + self.dissipated

    def scale(self):
        """Reference energy for relative errors [J]: the largest of the absolute works, the
        dissipation, the kinetic energy and the swing of the strain energy over the run."""
        cands = [np.max(np.abs(a)) for a in (self.work_external, self.work_prescribed,
                                              self.work_takeup, self.dissipated, self.kinetic)
                 + ((self.work_material,) if self.work_material is not None else ())]
        cands.append(np.max(self.strain) - np.min(self.strain))
        return max(max(cands), 1e-300)

    def relative_error(self):
        """``max |residual| / scale()`` [-]."""
        return float(np.max(np.abs(self.residual)) / self.scale())
