r"""Indentation rolling resistance of a conveyor belt over idler rolls.

Model (Jonkers 1980; Lodewijks 1995; Rudolphi & Reicks 2006; Lu, Lin & Wang 2015)
----------------------------------------------------------------------------------
The bottom cover (thickness ``h``) is a one-dimensional Winkler foundation of
independent viscoelastic columns on a rigid carcass. A rigid roll of radius
``R = D/2`` (profile approximated by the parabola ``x**2 / (2 R)``) indents the
cover; the belt moves past the roll at speed ``V`` in the +x direction, so the
column at position x has strain history ``eps(x) = (a**2 - x**2) / (2 R h)``
while in contact, with ``t = x / V``. Contact starts where the roll first
touches the (fully recovered) cover, ``x = -a``, and ends at ``x = b`` where
the column stress falls to zero (the rubber then recovers more slowly than the
roll surface recedes). The cover is a Prony series (the three-parameter solid
is its one-term case)::

    sigma(x) = E_inf eps(x) + sum_i E_i int_{-a}^{x} exp(-(x-s)/lambda_i) eps'(s) ds,
    lambda_i = V tau_i  (relaxation length).

Two equations fix ``a`` and ``b``: ``sigma(b) = 0`` and vertical equilibrium
``W' = int sigma dx`` (W' = load per unit width of roll, N/m). The resistance
per unit width is the horizontal component of the contact pressure (equal to
the moment of the pressure about the roll axis divided by R, and to the work
done on the cover per unit area)::

    F' = -(1/R) int_{-a}^{b} x sigma(x) dx        [N/m].

Scaling law (derived here, as in Rudolphi & Reicks 2006)
--------------------------------------------------------
With ``xi = x/a`` and ``Lambda_i = lambda_i / a`` the stress is
``sigma = a**2 E/(2 R h) * s(xi; e_i, Lambda_i)``, so

    W' = a**3 E I_W / (2 R h),   F' = a**4 E I_M / (2 R**2 h)
    =>  F' = k W'**(4/3) h**(1/3) E**(-1/3) D**(-2/3),   k = 2 I_M / I_W**(4/3)

where ``k`` (the *normalised indentation resistance*) depends only on the
rubber (the ratios e_i = E_i/E) and on the dimensionless relaxation lengths
``Lambda_i = V tau_i / a``. E is the relaxed modulus ``E_inf`` here.

Functions
---------
* :func:`indentation_resistance_constant_loss_N_m` - explicit closed form
  ``F' = 0.8676 tan(delta) W'^(4/3) h^(1/3) E'^(-1/3) D^(-2/3)``, first order
  in the loss, for a rubber with frequency-independent loss modulus (the
  k(tan delta) form of Jonkers 1980).
* :func:`indentation_resistance_first_order_N_m` - closed form for a
  three-parameter / Prony rubber, first order in the viscous branches, with
  the elastic contact of E' at the contact frequency (Jonkers' assumption:
  indentation taken from an elastic solution).
* :func:`indentation_resistance_N_m` - the full contact solution, stress and
  integrals in closed form, ``a`` and ``b`` by two scalar root solves
  (the "iterative" formula of Rudolphi & Reicks' type).
* :func:`indentation_resistance_numerical_N_m` - the same contact model solved
  by brute force: the branch stresses are integrated along x as ODEs
  (scipy ``solve_ivp``, Radau), contact end by event location, load and
  moment as quadrature states, ``a`` by root finding. Independent of the
  closed-form algebra; used to validate it.
* :func:`idler_roll_loads` and :func:`indentation_resistance_per_idler_set_N`
  - load split over 1-, 2- and 3-roll troughed idler sets.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, NamedTuple, Sequence

import numpy as np

from ..tables import usable_width_m
from .rubber import PronySeries, Rubber, as_prony


def brentq(f: Callable[[float], float], lo: float, hi: float, **kw) -> float:
    """scipy's Brent root finder, imported on first use: importing scipy.optimize takes about
    0.3 s, and the idler checks of every method import this module for the trough geometry
    (the terminal UI's first static run waited for it)."""
    from scipy.optimize import brentq as _brentq

    return _brentq(f, lo, hi, **kw)


def gammainc(a, x):
    """scipy's regularised lower incomplete gamma function, imported on first use (scipy.special
    takes about 0.1 s to import; only the analytical method's indentation needs it)."""
    from scipy.special import gammainc as _gammainc

    return _gammainc(a, x)

__all__ = [
    "G_N_PER_KG",
    "elastic_contact_half_width_m",
    "normalised_indentation_resistance",
    "indentation_kernel_p",
    "contact_frequency_rad_s",
    "CONSTANT_LOSS_COEFFICIENT",
    "indentation_resistance_constant_loss_N_m",
    "indentation_resistance_first_order_N_m",
    "indentation_coefficient_first_order",
    "IndentationContact",
    "solve_indentation_contact",
    "indentation_resistance_N_m",
    "solve_indentation_contact_numerical",
    "indentation_resistance_numerical_N_m",
    "usable_belt_width_m",
    "TroughGeometry",
    "TroughCrossSection",
    "trough_cross_section",
    "material_depth_m",
    "IdlerRollLoads",
    "idler_roll_loads",
    "indentation_resistance_per_idler_set_N",
]

#: Standard gravity, [m/s^2] (value used throughout the project notes).
G_N_PER_KG: float = 9.81

_SERIES_SWITCH = 4.0  # use the power series of the kernel while B/Lambda <= this
_N_SERIES = 60


# --------------------------------------------------------------------------
# Dimensionless kernel of the Winkler-Maxwell contact (a = 1, u = xi + 1)
# --------------------------------------------------------------------------
def _phi1(z: np.ndarray) -> np.ndarray:
    """phi_1(z) = (e^z - 1)/z, stable (phi_1(0) = 1)."""
    z = np.asarray(z, dtype=float)
    out = np.ones_like(z)
    nz = z != 0.0
    out[nz] = np.expm1(z[nz]) / z[nz]
    return out


def _phi2(z: np.ndarray) -> np.ndarray:
    """phi_2(z) = (e^z - 1 - z)/z^2, stable (phi_2(0) = 1/2)."""
    z = np.asarray(z, dtype=float)
    out = np.empty_like(z)
    small = np.abs(z) < 1e-2
    zs = z[small]
    # series sum_j z^j/(j+2)!
    term = np.full_like(zs, 0.5)
    acc = term.copy()
    for j in range(1, 8):
        term = term * zs / (j + 2)
        acc = acc + term
    out[small] = acc
    zl = z[~small]
    out[~small] = (np.expm1(zl) / zl - 1.0) / zl
    return out


def _kernel_m(u: np.ndarray, lam: float) -> np.ndarray:
    r"""Memory kernel m(u) = int_{-1}^{xi} s e^{-(xi-s)/Lambda} ds, u = xi + 1.

    Closed form :math:`m = u^2 \varphi_2(-u/\Lambda) - u \varphi_1(-u/\Lambda)`
    (derived by direct integration); the branch stress is ``-2 e_i m``.
    """
    u = np.asarray(u, dtype=float)
    z = -u / lam
    return u**2 * _phi2(z) - u * _phi1(z)


def _kernel_moment(n: int, B: float, lam: float) -> float:
    r"""K_n(B) = int_0^B u^n m(u; Lambda) du, n in {0, 1}, closed form.

    Power series in ``rho = B/Lambda`` when rho is moderate (no cancellation),
    else the exponential form with the regularised incomplete gamma function::

        K_n = Lambda B^(n+2)/(n+2) - Lambda(Lambda+1) B^(n+1)/(n+1)
              + Lambda(Lambda+1) Lambda^(n+1) n! P(n+1, B/Lambda)
    """
    if B <= 0.0:
        return 0.0
    rho = B / lam
    if rho <= _SERIES_SWITCH:
        acc = 0.0
        fact_j1 = 1.0  # (j+1)!
        for j in range(_N_SERIES):
            if j > 0:
                fact_j1 *= j + 1
            fact_j2 = fact_j1 * (j + 2)
            c = B / ((n + j + 3) * fact_j2) - 1.0 / ((n + j + 2) * fact_j1)
            t = (-rho) ** j * c
            acc += t
            if j > 8 and abs(t) < 1e-18 * max(abs(acc), 1e-300):
                break
        return B ** (n + 2) * acc
    ll = lam * (lam + 1.0)
    return (
        lam * B ** (n + 2) / (n + 2)
        - ll * B ** (n + 1) / (n + 1)
        + ll * lam ** (n + 1) * math.factorial(n) * float(gammainc(n + 1, rho))
    )


def indentation_kernel_p(relaxation_length_ratio: float) -> float:
    r"""Dimensionless dissipation p(Lambda) of one Maxwell branch along the elastic pulse.

    .. math::
        p(\Lambda) = \frac{1}{a^4}\int_{-a}^{a}\int_{-a}^{x} x\, s\,
        e^{-(x-s)/(\Lambda a)}\, ds\, dx
        = \tfrac{2\Lambda}{3} + \Lambda(1+\Lambda)\left[\Lambda^2
        \left(1 - e^{-2/\Lambda}(1 + 2/\Lambda)\right)
        - \Lambda\left(1 - e^{-2/\Lambda}\right)\right]

    (derived here), so that a branch E_i dissipates ``F' = E_i a^4 p / (R^2 h)``
    per unit width along the strain pulse ``(a^2 - x^2)/(2 R h)``. Limits:
    ``p -> 2 Lambda / 3`` (Lambda -> 0) and ``p -> 4 / (15 Lambda)``
    (Lambda -> inf); evaluated without cancellation (series for large Lambda).

    Parameters
    ----------
    relaxation_length_ratio : float
        Lambda = V tau / a, [-].

    Returns
    -------
    float
        p, [-].

    Examples
    --------
    >>> round(indentation_kernel_p(1.0), 6)
    0.125326
    """
    lam = relaxation_length_ratio
    if lam <= 0.0:
        raise ValueError("Lambda must be > 0")
    return _kernel_moment(1, 2.0, lam) - _kernel_moment(0, 2.0, lam)


def _dimensionless_stress(u: np.ndarray, e_inf: float, e: Sequence[float], lams: Sequence[float]) -> np.ndarray:
    """s(u) = e_inf u (2 - u) - 2 sum_i e_i m(u; Lambda_i)."""
    u = np.asarray(u, dtype=float)
    s = e_inf * u * (2.0 - u)
    for ei, li in zip(e, lams):
        s = s - 2.0 * ei * _kernel_m(u, li)
    return s


def _contact_exit(e_inf: float, e: Sequence[float], lams: Sequence[float]) -> float:
    """Dimensionless contact length B = 1 + b/a in (0, 2]: first zero of s(u), u > 0."""
    if not e or all(ei == 0.0 for ei in e):
        return 2.0
    grid = np.linspace(0.0, 2.0, 129)[1:]
    s = _dimensionless_stress(grid, e_inf, e, lams)
    neg = np.nonzero(s <= 0.0)[0]
    if neg.size == 0:
        return 2.0
    k = int(neg[0])
    lo = grid[k - 1] if k > 0 else 1e-12
    hi = grid[k]
    if s[k] == 0.0:
        return float(hi)
    f = lambda uu: float(_dimensionless_stress(np.array([uu]), e_inf, e, lams)[0])  # noqa: E731
    return float(brentq(f, lo, hi, xtol=1e-15, rtol=1e-14))


def _dimensionless_integrals(
    B: float, e_inf: float, e: Sequence[float], lams: Sequence[float]
) -> tuple[float, float]:
    """(I_W, I_M) = (int_0^B s du, -int_0^B (u-1) s du), closed form."""
    # elastic part: int u(2-u) du, -int (u-1) u (2-u) du
    IW = e_inf * (B**2 - B**3 / 3.0)
    IM = -e_inf * (-(B**4) / 4.0 + B**3 - B**2)
    for ei, li in zip(e, lams):
        if ei == 0.0:
            continue
        K0 = _kernel_moment(0, B, li)
        K1 = _kernel_moment(1, B, li)
        IW -= 2.0 * ei * K0
        IM += 2.0 * ei * (K1 - K0)
    return IW, IM


def _check_inputs(W: float, D: float, h: float, V: float) -> None:
    if W < 0.0:
        raise ValueError("load per width must be >= 0")
    if D <= 0.0 or h <= 0.0:
        raise ValueError("roll diameter and cover thickness must be > 0")
    if V < 0.0:
        raise ValueError("belt speed must be >= 0")


def elastic_contact_half_width_m(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    modulus_Pa: float,
) -> float:
    r"""Half contact length of an elastic Winkler layer under a roll.

    .. math::
        W' = \int_{-a}^{a} E \frac{a^2 - x^2}{2 R h} dx = \frac{2 E a^3}{3 R h}
        \;\Rightarrow\; a = \left(\frac{3 R h W'}{2 E}\right)^{1/3},\; R = D/2

    Source: Winkler-foundation contact, as used by Jonkers (1980) and
    Lodewijks (1995); derived here.

    Parameters
    ----------
    load_per_width_N_m : float
        Load per unit width (roll length) W', [N/m].
    roll_diameter_m : float
        Roll diameter D, [m].
    cover_thickness_m : float
        Bottom cover thickness h, [m].
    modulus_Pa : float
        Elastic (Winkler column) modulus E, [Pa].

    Returns
    -------
    float
        a, [m].

    Examples
    --------
    20 kN/m on a 133 mm roll, 6 mm cover, E = 7.2 MPa:

    >>> round(elastic_contact_half_width_m(20e3, 0.133, 0.006, 7.2e6) * 1e3, 3)
    11.846
    """
    _check_inputs(load_per_width_N_m, roll_diameter_m, cover_thickness_m, 0.0)
    R = 0.5 * roll_diameter_m
    return (3.0 * R * cover_thickness_m * load_per_width_N_m / (2.0 * modulus_Pa)) ** (1.0 / 3.0)


def normalised_indentation_resistance(
    resistance_N_m: float,
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    modulus_Pa: float,
) -> float:
    r"""Normalised indentation resistance k (dimensionless).

    .. math::
        k = \frac{F'}{W'^{4/3} h^{1/3} E^{-1/3} D^{-2/3}}

    Rudolphi & Reicks (2006): in the Winkler model k depends only on the
    rubber (and, through Lambda = V tau / a, on the contact Deborah number).

    Parameters
    ----------
    resistance_N_m : float
        F', [N/m].
    load_per_width_N_m : float
        W', [N/m].
    roll_diameter_m : float
        D, [m].
    cover_thickness_m : float
        h, [m].
    modulus_Pa : float
        Reference modulus E (here the relaxed modulus E_inf), [Pa].

    Returns
    -------
    float
        k, [-].

    Examples
    --------
    >>> round(normalised_indentation_resistance(100.0, 2e4, 0.133, 0.006, 7.2e6), 5)
    0.051
    """
    denom = (
        load_per_width_N_m ** (4.0 / 3.0)
        * cover_thickness_m ** (1.0 / 3.0)
        * modulus_Pa ** (-1.0 / 3.0)
        * roll_diameter_m ** (-2.0 / 3.0)
    )
    return resistance_N_m / denom


def _prony_at(rubber: Rubber, temperature_C: float | None) -> PronySeries:
    return as_prony(rubber).at_temperature(temperature_C)


def contact_frequency_rad_s(belt_speed_m_s: float, contact_half_width_m: float) -> float:
    r"""Characteristic angular frequency of the indentation strain pulse.

    .. math::
        \omega_c = \frac{\pi V}{2 a}

    The column is loaded and unloaded in the time 2a/V, which is half a
    period of a sine of this frequency (convention chosen here).

    Parameters
    ----------
    belt_speed_m_s : float
        V, [m/s].
    contact_half_width_m : float
        a, [m].

    Returns
    -------
    float
        w_c, [rad/s].

    Examples
    --------
    >>> round(contact_frequency_rad_s(5.0, 0.01), 1)
    785.4
    """
    return math.pi * belt_speed_m_s / (2.0 * contact_half_width_m)


#: Coefficient of the constant-loss closed form, 3^(4/3) / (pi 2^(2/3)), [-].
CONSTANT_LOSS_COEFFICIENT: float = 3.0 ** (4.0 / 3.0) / (math.pi * 2.0 ** (2.0 / 3.0))


def indentation_resistance_constant_loss_N_m(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    storage_modulus_Pa: float,
    loss_factor: float,
) -> float:
    r"""Closed-form indentation resistance, F' = k(tan delta) W'^(4/3) h^(1/3) E^(-1/3) D^(-2/3).

    .. math::
        F' = \frac{3^{4/3}}{\pi\, 2^{2/3}} \tan\delta\;
        W'^{4/3} h^{1/3} E'^{-1/3} D^{-2/3} \approx 0.8676 \tan\delta\,(\ldots)

    Derivation (here; the form of Jonkers 1980): first order in the loss, the
    work done on a Winkler column by the elastic strain pulse
    ``eps(t) = (a^2 - V^2 t^2)/(2 R h)``, ``|t| < a/V``, is
    ``(1/pi) int_0^inf w E''(w) |eps_hat(w)|^2 dw`` (Parseval). For a rubber
    whose loss modulus is constant over the frequencies of the pulse
    (rate-independent hysteresis, a broad relaxation spectrum), the integral
    reduces to ``int_0^inf (sin q - q cos q)^2 / q^5 dq = 1/4``, giving
    ``F' = E'' a^4 / (pi R^2 h)`` with the elastic half width
    ``a = (3 R h W' / (2 E'))^(1/3)``.

    Limitations: first order in tan(delta) (neglects the shorter, stiffened
    contact and the early separation at the rear), and exact only for a
    frequency-independent E''. Take E' and tan(delta) at the contact frequency
    :func:`contact_frequency_rad_s` and the cover temperature.

    Parameters
    ----------
    load_per_width_N_m : float
        W', [N/m].
    roll_diameter_m : float
        D, [m].
    cover_thickness_m : float
        h, [m].
    storage_modulus_Pa : float
        E' of the cover, [Pa].
    loss_factor : float
        tan(delta) of the cover, [-].

    Returns
    -------
    float
        F', [N/m].

    Examples
    --------
    20 kN/m, 133 mm roll, 6 mm cover, E' = 8 MPa, tan(delta) = 0.1:

    >>> round(indentation_resistance_constant_loss_N_m(20e3, 0.133, 0.006, 8e6, 0.1), 1)
    164.2
    """
    _check_inputs(load_per_width_N_m, roll_diameter_m, cover_thickness_m, 0.0)
    if storage_modulus_Pa <= 0.0 or loss_factor < 0.0:
        raise ValueError("need E' > 0 and tan(delta) >= 0")
    return (
        CONSTANT_LOSS_COEFFICIENT
        * loss_factor
        * load_per_width_N_m ** (4.0 / 3.0)
        * cover_thickness_m ** (1.0 / 3.0)
        * storage_modulus_Pa ** (-1.0 / 3.0)
        * roll_diameter_m ** (-2.0 / 3.0)
    )


def _first_order(
    W: float, D: float, h: float, V: float, p: PronySeries
) -> tuple[float, float, float]:
    """(F', a, E_c) of the first-order solution."""
    E = p.equilibrium_modulus_Pa
    a = elastic_contact_half_width_m(W, D, h, E)
    Ec = E
    if V > 0.0:
        for _ in range(200):
            Ec = p.storage_modulus_Pa(contact_frequency_rad_s(V, a))
            a_new = elastic_contact_half_width_m(W, D, h, Ec)
            if abs(a_new - a) <= 1e-14 * a:
                a = a_new
                break
            a = a_new
    R = 0.5 * D
    total = 0.0
    if V > 0.0:
        for Ei, ti in zip(p.moduli_Pa, p.relaxation_times_s):
            if Ei == 0.0:
                continue
            lam = V * ti / a
            total += Ei * (_kernel_moment(1, 2.0, lam) - _kernel_moment(0, 2.0, lam))
    return a**4 / (R**2 * h) * total, a, Ec


def indentation_resistance_first_order_N_m(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    belt_speed_m_s: float,
    rubber: Rubber,
    temperature_C: float | None = None,
) -> float:
    r"""Indentation resistance per unit width, first-order closed form for a Prony/SLS rubber.

    Jonkers-type approximation (indentation taken from an elastic solution,
    independent of the loss): the contact is the symmetric elastic one with
    the storage modulus at the contact frequency, ``a = (3 R h W'/(2 E'(w_c)))^(1/3)``,
    ``w_c = pi V / (2 a)`` (solved by fixed-point iteration), and every
    Maxwell branch is integrated exactly along that strain history. Closed
    form (derived here):

    .. math::
        F' = \frac{a^4}{R^2 h}\sum_i E_i\, p(\Lambda_i),\qquad
        \Lambda_i = \frac{V\tau_i}{a},

        p(\Lambda) = \tfrac{2\Lambda}{3} + \Lambda(1+\Lambda)\left[\Lambda^2
        \left(1 - e^{-2/\Lambda}(1 + 2/\Lambda)\right)
        - \Lambda\left(1 - e^{-2/\Lambda}\right)\right]

    (evaluated by a cancellation-free series for large Lambda), i.e.
    ``F' = k W'^(4/3) h^(1/3) E'^(-1/3) D^(-2/3)`` with
    ``k = 3^(4/3) 2^(-2/3) sum_i (E_i/E') p(Lambda_i)``. For a
    three-parameter solid, ``k = 2.726 tan(delta)(w_c) g(Lambda)`` with
    ``g = p (1 + x^2)/x``, ``x = w_c tau``; g lies between 0.28 and 0.42
    (1/pi = 0.318 for a flat loss spectrum, see
    :func:`indentation_resistance_constant_loss_N_m`).

    Limitations: first order in E_i/E' (neglects the early separation at the
    rear and the contact change caused by the loss). Against the full
    solution the error is below about 2 % for a three-parameter solid with
    E2/E1 <= 0.1 and about 3 % at E2/E1 = 0.22 (tests). Use
    :func:`indentation_resistance_N_m` for the full solution.

    Parameters
    ----------
    load_per_width_N_m : float
        Load per unit roll length W', [N/m].
    roll_diameter_m : float
        Roll diameter D, [m].
    cover_thickness_m : float
        Bottom cover thickness h, [m].
    belt_speed_m_s : float
        Belt speed V, [m/s].
    rubber : PronySeries or StandardLinearSolid
        Cover rubber.
    temperature_C : float, optional
        Cover temperature; relaxation times shifted by WLF, [degC].

    Returns
    -------
    float
        F', [N/m].

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import STEEL_CORD_BOTTOM_COVER as r
    >>> round(indentation_resistance_first_order_N_m(20e3, 0.133, 0.006, 5.0, r), 2)
    138.12
    """
    W, D, h, V = load_per_width_N_m, roll_diameter_m, cover_thickness_m, belt_speed_m_s
    _check_inputs(W, D, h, V)
    if W == 0.0:
        return 0.0
    return _first_order(W, D, h, V, _prony_at(rubber, temperature_C))[0]


def indentation_coefficient_first_order(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    belt_speed_m_s: float,
    rubber: Rubber,
    temperature_C: float | None = None,
) -> float:
    r"""Normalised resistance k of the first-order closed form, relative to E_inf.

    .. math::
        k = \frac{F'_{1}}{W'^{4/3} h^{1/3} E_\infty^{-1/3} D^{-2/3}}

    (see :func:`indentation_resistance_first_order_N_m`; same parameters).

    Returns
    -------
    float
        k, [-].

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import STEEL_CORD_BOTTOM_COVER as r
    >>> round(indentation_coefficient_first_order(20e3, 0.133, 0.006, 5.0, r), 5)
    0.07045
    """
    F = indentation_resistance_first_order_N_m(
        load_per_width_N_m, roll_diameter_m, cover_thickness_m, belt_speed_m_s, rubber, temperature_C
    )
    E = _prony_at(rubber, temperature_C).equilibrium_modulus_Pa
    return normalised_indentation_resistance(F, load_per_width_N_m, roll_diameter_m, cover_thickness_m, E)


class IndentationContact(NamedTuple):
    """Solution of the Winkler viscoelastic contact (per unit width).

    Attributes
    ----------
    resistance_N_m : float
        F', [N/m].
    contact_start_m : float
        -a: where the roll first touches the cover (x < 0 ahead of the roll axis), [m].
    contact_end_m : float
        b: where the cover leaves the roll, [m].
    load_per_width_N_m : float
        W' recomputed from the pressure integral (equals the input), [N/m].
    normalised_resistance : float
        k = F' / (W'^(4/3) h^(1/3) E_inf^(-1/3) D^(-2/3)), [-].
    """

    resistance_N_m: float
    contact_start_m: float
    contact_end_m: float
    load_per_width_N_m: float
    normalised_resistance: float


def _solve_for_half_width(
    load_of_a: Callable[[float], float], W: float, a_lo: float, a_hi: float
) -> float:
    """Find a with load_of_a(a) = W; bracket expanded geometrically."""
    f = lambda la: load_of_a(math.exp(la)) / W - 1.0  # noqa: E731
    lo, hi = math.log(a_lo), math.log(a_hi)
    flo, fhi = f(lo), f(hi)
    n = 0
    while flo > 0.0 and n < 60:
        lo -= 0.5
        flo = f(lo)
        n += 1
    while fhi < 0.0 and n < 120:
        hi += 0.5
        fhi = f(hi)
        n += 1
    if flo > 0.0 or fhi < 0.0:
        raise RuntimeError("could not bracket the contact half width")
    return math.exp(brentq(f, lo, hi, xtol=1e-13, rtol=1e-13))


def solve_indentation_contact(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    belt_speed_m_s: float,
    rubber: Rubber,
    temperature_C: float | None = None,
) -> IndentationContact:
    r"""Full Winkler viscoelastic contact, closed-form stress and integrals.

    Dimensionless stress (``u = 1 + x/a``, ``e_i = E_i/E_inf``,
    ``Lambda_i = V tau_i / a``; derived here by integrating the Prony
    hereditary law along the parabolic strain history)::

        s(u) = u (2 - u) - 2 sum_i e_i m(u; Lambda_i),
        m(u; L) = u^2 phi2(-u/L) - u phi1(-u/L),
        phi1(z) = (e^z - 1)/z,  phi2(z) = (e^z - 1 - z)/z^2

    with ``sigma = a^2 E_inf s / (2 R h)``. The exit ``B = 1 + b/a`` is the
    first zero of s; load and resistance follow from the closed-form moments
    ``I_W = int_0^B s du`` and ``I_M = -int_0^B (u - 1) s du``::

        W' = a^3 E_inf I_W / (2 R h),   F' = a^4 E_inf I_M / (2 R^2 h)

    and ``a`` is found so that W' equals the given load (scalar root solve;
    Lambda_i depends on a). Model as in Rudolphi & Reicks (2006) and, for the
    three-parameter solid, Lodewijks (1995).

    Parameters
    ----------
    load_per_width_N_m : float
        W', [N/m].
    roll_diameter_m : float
        D, [m].
    cover_thickness_m : float
        h, [m].
    belt_speed_m_s : float
        V, [m/s].
    rubber : PronySeries or StandardLinearSolid
        Cover rubber.
    temperature_C : float, optional
        Cover temperature (WLF shift of the relaxation times), [degC].

    Returns
    -------
    IndentationContact

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import STEEL_CORD_BOTTOM_COVER as r
    >>> c = solve_indentation_contact(20e3, 0.133, 0.006, 5.0, r)
    >>> round(c.resistance_N_m, 2), round(-c.contact_start_m * 1e3, 3), round(c.contact_end_m * 1e3, 3)
    (139.72, 11.596, 10.947)
    """
    W, D, h, V = load_per_width_N_m, roll_diameter_m, cover_thickness_m, belt_speed_m_s
    _check_inputs(W, D, h, V)
    p = _prony_at(rubber, temperature_C)
    if W == 0.0:
        return IndentationContact(0.0, 0.0, 0.0, 0.0, 0.0)
    E = p.equilibrium_modulus_Pa
    e = [Ei / E for Ei in p.moduli_Pa]
    R = 0.5 * D

    def lams(a: float) -> list[float]:
        if V == 0.0:
            return [1e-300 for _ in e]
        return [V * t / a for t in p.relaxation_times_s]

    def load(a: float) -> float:
        L = lams(a)
        B = _contact_exit(1.0, e, L)
        IW, _ = _dimensionless_integrals(B, 1.0, e, L)
        return a**3 * E * IW / (2.0 * R * h)

    a_lo = elastic_contact_half_width_m(W, D, h, p.instantaneous_modulus_Pa)
    a_hi = elastic_contact_half_width_m(W, D, h, E)
    a = _solve_for_half_width(load, W, 0.9 * a_lo, 1.1 * a_hi)
    L = lams(a)
    B = _contact_exit(1.0, e, L)
    IW, IM = _dimensionless_integrals(B, 1.0, e, L)
    F = a**4 * E * IM / (2.0 * R**2 * h)
    Wc = a**3 * E * IW / (2.0 * R * h)
    k = normalised_indentation_resistance(F, W, D, h, E)
    return IndentationContact(F, -a, (B - 1.0) * a, Wc, k)


def indentation_resistance_N_m(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    belt_speed_m_s: float,
    rubber: Rubber,
    temperature_C: float | None = None,
) -> float:
    r"""Indentation rolling resistance per unit roll length F' (full solution).

    .. math::
        F' = k\, W'^{4/3} h^{1/3} E_\infty^{-1/3} D^{-2/3}

    with k from the exact Winkler contact of :func:`solve_indentation_contact`
    (Jonkers 1980; Lodewijks 1995; Rudolphi & Reicks 2006).

    Parameters
    ----------
    load_per_width_N_m : float
        W', [N/m].
    roll_diameter_m : float
        D, [m].
    cover_thickness_m : float
        h, [m].
    belt_speed_m_s : float
        V, [m/s].
    rubber : PronySeries or StandardLinearSolid
        Cover rubber.
    temperature_C : float, optional
        Cover temperature, [degC].

    Returns
    -------
    float
        F', [N/m].

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import FABRIC_BELT_COVER as r
    >>> round(indentation_resistance_N_m(10e3, 0.108, 0.003, 2.5, r), 2)
    116.73
    """
    return solve_indentation_contact(
        load_per_width_N_m, roll_diameter_m, cover_thickness_m, belt_speed_m_s, rubber, temperature_C
    ).resistance_N_m


def solve_indentation_contact_numerical(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    belt_speed_m_s: float,
    rubber: Rubber,
    temperature_C: float | None = None,
    n_steps: int = 20000,
) -> IndentationContact:
    r"""Direct numerical solution of the same Winkler viscoelastic contact.

    For a trial half width ``a`` the Maxwell branch stresses are integrated
    along the contact as ODEs (dimensionless, ``xi = x/a``,
    ``Lambda_i = V tau_i / a``)::

        dS_i/dxi = -2 e_i xi - S_i / Lambda_i,   S_i(-1) = 0,
        s = (1 - xi^2) + sum_i S_i

    by the trapezoidal rule on a uniform grid of ``n_steps`` steps (a
    recursive filter, ``scipy.signal.lfilter``); the contact end is the first
    zero of s (linear interpolation), and ``I_W = int s dxi``,
    ``I_M = -int xi s dxi`` by the trapezoidal rule. An outer Brent iteration
    on ``a`` enforces ``W' = a^3 E I_W/(2 R h)``; ``F' = a^4 E I_M/(2 R^2 h)``.
    No closed-form kernel or integral is used, so this checks
    :func:`solve_indentation_contact` independently (discretisation error
    O(n_steps^-2)).

    Parameters
    ----------
    load_per_width_N_m : float
        W', [N/m].
    roll_diameter_m : float
        D, [m].
    cover_thickness_m : float
        h, [m].
    belt_speed_m_s : float
        V, [m/s].
    rubber : PronySeries or StandardLinearSolid
        Cover rubber.
    temperature_C : float, optional
        Cover temperature, [degC].
    n_steps : int
        Number of grid steps over -a <= x <= a, [-].

    Returns
    -------
    IndentationContact

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import STEEL_CORD_BOTTOM_COVER as r
    >>> round(solve_indentation_contact_numerical(20e3, 0.133, 0.006, 5.0, r).resistance_N_m, 2)
    139.72
    """
    from scipy.signal import lfilter  # only this solver needs it; keep imports light

    W, D, h, V = load_per_width_N_m, roll_diameter_m, cover_thickness_m, belt_speed_m_s
    _check_inputs(W, D, h, V)
    p = _prony_at(rubber, temperature_C)
    if W == 0.0:
        return IndentationContact(0.0, 0.0, 0.0, 0.0, 0.0)
    E = p.equilibrium_modulus_Pa
    e = [Ei / E for Ei in p.moduli_Pa]
    taus = list(p.relaxation_times_s)
    R = 0.5 * D
    xi = np.linspace(-1.0, 1.0, n_steps + 1)
    dxi = xi[1] - xi[0]
    elastic = (1.0 - xi) * (1.0 + xi)

    def integrate(a: float) -> tuple[float, float, float]:
        s = elastic.copy()
        if V > 0.0:
            for ei, ti in zip(e, taus):
                if ei == 0.0:
                    continue
                lam = V * ti / a
                f = -2.0 * ei * xi
                r = 0.5 * dxi / lam
                alpha = (1.0 - r) / (1.0 + r)
                beta = 0.5 * dxi / (1.0 + r)
                S = np.zeros_like(xi)
                S[1:] = lfilter([beta], [1.0, -alpha], f[:-1] + f[1:])
                s += S
        neg = np.nonzero(s[1:] <= 0.0)[0]
        if neg.size == 0:
            k = n_steps + 1
            xi_end = 1.0
            tail_W = tail_M = 0.0
        else:
            k = int(neg[0]) + 1  # first grid index with s <= 0
            x0, x1, s0, s1 = xi[k - 1], xi[k], s[k - 1], s[k]
            xi_end = x0 + (x1 - x0) * s0 / (s0 - s1)
            tail_W = 0.5 * (xi_end - x0) * s0
            tail_M = 0.5 * (xi_end - x0) * (-x0 * s0)
        sk, xk = s[:k], xi[:k]
        IW = float(np.sum(0.5 * dxi * (sk[1:] + sk[:-1]))) + tail_W
        m = -xk * sk
        IM = float(np.sum(0.5 * dxi * (m[1:] + m[:-1]))) + tail_M
        return IW, IM, float(xi_end)

    def load(a: float) -> float:
        IW, _, _ = integrate(a)
        return a**3 * E * IW / (2.0 * R * h)

    a_lo = elastic_contact_half_width_m(W, D, h, p.instantaneous_modulus_Pa)
    a_hi = elastic_contact_half_width_m(W, D, h, E)
    a = _solve_for_half_width(load, W, 0.9 * a_lo, 1.1 * a_hi)
    IW, IM, xi_end = integrate(a)
    F = a**4 * E * IM / (2.0 * R**2 * h)
    Wc = a**3 * E * IW / (2.0 * R * h)
    k_norm = normalised_indentation_resistance(F, W, D, h, E)
    return IndentationContact(float(F), -a, float(xi_end * a), float(Wc), float(k_norm))


def indentation_resistance_numerical_N_m(
    load_per_width_N_m: float,
    roll_diameter_m: float,
    cover_thickness_m: float,
    belt_speed_m_s: float,
    rubber: Rubber,
    temperature_C: float | None = None,
) -> float:
    r"""F' from the direct numerical solution (:func:`solve_indentation_contact_numerical`).

    Parameters
    ----------
    load_per_width_N_m : float
        W', [N/m].
    roll_diameter_m : float
        D, [m].
    cover_thickness_m : float
        h, [m].
    belt_speed_m_s : float
        V, [m/s].
    rubber : PronySeries or StandardLinearSolid
        Cover rubber; the generalised Maxwell (Prony) case has no simple
        closed form for k.
    temperature_C : float, optional
        Cover temperature, [degC].

    Returns
    -------
    float
        F', [N/m].

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import ILLUSTRATIVE_PRONY_BOTTOM_COVER as r
    >>> round(indentation_resistance_numerical_N_m(20e3, 0.133, 0.006, 5.0, r), 1)
    161.7
    """
    return solve_indentation_contact_numerical(
        load_per_width_N_m, roll_diameter_m, cover_thickness_m, belt_speed_m_s, rubber, temperature_C
    ).resistance_N_m


# --------------------------------------------------------------------------
# Troughed idler sets: cross-section and load split
# --------------------------------------------------------------------------
def usable_belt_width_m(belt_width_m: float) -> float:
    r"""Width of the belt covered by bulk material (edge distance deducted).

    .. math::
        b = 0.9 B - 0.05\ \text{m} \quad (B \le 2\ \text{m}), \qquad
        b = B - 0.25\ \text{m} \quad (B > 2\ \text{m})

    Source: the cross-section rule of ISO 5048 / DIN 22101, as
    :func:`conveyor_calc.static.tables.usable_width_m` (which says how far it
    was confirmed); this name is kept for the resistance modules.

    Parameters
    ----------
    belt_width_m : float
        Belt width B, [m].

    Returns
    -------
    float
        b, [m].

    Examples
    --------
    >>> round(usable_belt_width_m(1.8), 3)
    1.57
    """
    return usable_width_m(belt_width_m)


@dataclass(frozen=True)
class TroughGeometry:
    """Cross-section of a troughed belt on a 1-, 2- or 3-roll idler set.

    Attributes
    ----------
    belt_width_m : float
        Belt width B, [m].
    n_rolls : int
        1 (flat), 2 (V-trough) or 3 (centre roll + two wing rolls).
    trough_angle_rad : float
        Wing-roll inclination lambda, [rad] (ignored for n_rolls = 1).
    surcharge_angle_rad : float
        Dynamic surcharge angle theta of the material surface, [rad].
    centre_roll_length_m : float
        Length l3 of the centre roll, [m] (3-roll sets only).
    loaded_width_m : float, optional
        Width b of belt covered by material, [m]; default :func:`usable_belt_width_m`.

    Examples
    --------
    >>> g = TroughGeometry(1.2, 3, math.radians(35), math.radians(20), 0.465)
    >>> round(g.loaded_width, 3)
    1.03
    """

    belt_width_m: float
    n_rolls: int = 3
    trough_angle_rad: float = math.radians(35.0)
    surcharge_angle_rad: float = math.radians(20.0)
    centre_roll_length_m: float = 0.0
    loaded_width_m: float | None = None

    def __post_init__(self) -> None:
        if self.n_rolls not in (1, 2, 3):
            raise ValueError("n_rolls must be 1, 2 or 3")
        if self.n_rolls == 3 and not 0.0 < self.centre_roll_length_m < self.belt_width_m:
            raise ValueError("3-roll set needs 0 < centre roll length < belt width")
        if not 0.0 <= self.trough_angle_rad < math.pi / 2 or not 0.0 <= self.surcharge_angle_rad < math.pi / 2:
            raise ValueError("angles must be in [0, 90) degrees")
        if self.loaded_width_m is not None and not 0.0 < self.loaded_width_m <= self.belt_width_m:
            raise ValueError("loaded width must be in (0, B]")

    @property
    def loaded_width(self) -> float:
        """b, [m]."""
        return self.loaded_width_m if self.loaded_width_m is not None else usable_belt_width_m(self.belt_width_m)

    @property
    def _flat_length(self) -> float:
        """Length of belt lying flat at the centre (belt length on the centre roll)."""
        if self.n_rolls == 1:
            return self.belt_width_m
        if self.n_rolls == 2:
            return 0.0
        return self.centre_roll_length_m

    @property
    def _lam(self) -> float:
        return 0.0 if self.n_rolls == 1 else self.trough_angle_rad


class TroughCrossSection(NamedTuple):
    """Material cross-section on a troughed belt.

    Attributes
    ----------
    area_m2 : float
        Total material area A, [m^2].
    centre_area_m2 : float
        Area above the centre (flat) part, [m^2].
    wing_area_m2 : float
        Area above one wing, [m^2].
    half_top_width_m : float
        Half width of the material surface y_e, [m].
    edge_height_m : float
        Height of the material edge above the centre belt z_e, [m].
    """

    area_m2: float
    centre_area_m2: float
    wing_area_m2: float
    half_top_width_m: float
    edge_height_m: float


def _section_params(g: TroughGeometry) -> tuple[float, float, float, float, float]:
    """(l_c, w, y_e, z_e, lam) of the loaded cross-section."""
    b = g.loaded_width
    lam = g._lam
    l_c = min(g._flat_length, b)
    w = 0.5 * (b - l_c)
    y_e = 0.5 * l_c + w * math.cos(lam)
    z_e = w * math.sin(lam)
    return l_c, w, y_e, z_e, lam


def material_depth_m(y_m: np.ndarray | float, geometry: TroughGeometry) -> np.ndarray:
    r"""Depth H(y) of material above the belt at lateral position y.

    Belt: flat over ``|y| <= l_c/2``, then inclined at the trough angle up to
    the loaded edge. Material surface: parabola through the loaded edges with
    slope ``tan(theta)`` there (the ISO 5048 / DIN 22101 surcharge area
    ``A1 = (2 y_e)^2 tan(theta) / 6`` is exactly this parabola)::

        z_top(y) = z_e + (y_e^2 - y^2) tan(theta) / (2 y_e)

    Parameters
    ----------
    y_m : float or array
        Lateral coordinate from the belt centre line, [m].
    geometry : TroughGeometry
        Cross-section.

    Returns
    -------
    ndarray
        H(y) >= 0, [m] (zero outside the loaded width).

    Examples
    --------
    >>> g = TroughGeometry(1.0, 1, 0.0, math.radians(20))
    >>> round(float(material_depth_m(0.0, g)), 5)
    0.07734
    """
    l_c, w, y_e, z_e, lam = _section_params(geometry)
    y = np.abs(np.asarray(y_m, dtype=float))
    z_top = z_e + (y_e**2 - y**2) * math.tan(geometry.surcharge_angle_rad) / (2.0 * y_e)
    z_belt = np.where(y <= 0.5 * l_c, 0.0, (y - 0.5 * l_c) * math.tan(lam))
    H = np.where(y <= y_e, z_top - z_belt, 0.0)
    return np.maximum(H, 0.0)


@lru_cache(maxsize=16)
def _leggauss(n: int) -> tuple[np.ndarray, np.ndarray]:
    return np.polynomial.legendre.leggauss(n)


def _gauss_integral(f: Callable[[np.ndarray], np.ndarray], lo: float, hi: float, n: int = 8) -> float:
    if hi <= lo:
        return 0.0
    x, wts = _leggauss(n)
    y = 0.5 * (hi - lo) * x + 0.5 * (hi + lo)
    return float(0.5 * (hi - lo) * np.sum(wts * f(y)))


@lru_cache(maxsize=256)
def trough_cross_section(geometry: TroughGeometry) -> TroughCrossSection:
    r"""Material cross-section areas on a troughed belt.

    .. math::
        A_1 = \frac{\tan\theta}{6}\left[l_3 + (b - l_3)\cos\lambda\right]^2,\quad
        A_2 = \left[l_3 + \tfrac{b-l_3}{2}\cos\lambda\right]\tfrac{b-l_3}{2}\sin\lambda

    (ISO 5048 / DIN 22101 form; here computed by exact Gauss-Legendre
    integration of the depth profile :func:`material_depth_m` and split into
    the part above the centre roll and above each wing roll).

    Parameters
    ----------
    geometry : TroughGeometry
        Cross-section.

    Returns
    -------
    TroughCrossSection

    Examples
    --------
    1200 mm belt, 3 x 465 mm rolls, 35 deg trough, 20 deg surcharge:

    >>> cs = trough_cross_section(TroughGeometry(1.2, 3, math.radians(35), math.radians(20), 0.465))
    >>> round(cs.area_m2, 5), round(cs.centre_area_m2 / cs.area_m2, 4)
    (0.16506, 0.6744)
    """
    l_c, w, y_e, z_e, lam = _section_params(geometry)
    f = lambda y: material_depth_m(y, geometry)  # noqa: E731
    centre = 2.0 * _gauss_integral(f, 0.0, 0.5 * l_c)
    wing = _gauss_integral(f, 0.5 * l_c, y_e)
    return TroughCrossSection(centre + 2.0 * wing, centre, wing, y_e, z_e)


class IdlerRollLoads(NamedTuple):
    """Loads on the rolls of one idler set.

    Rolls are ordered (centre, wing, wing) for 3-roll sets, (wing, wing) for
    2-roll sets and (centre,) for flat sets.

    Attributes
    ----------
    normal_loads_N : tuple of float
        Load normal to each roll axis, [N].
    contact_lengths_m : tuple of float
        Belt length in contact with each roll (along the roll), [m].
    line_loads_N_m : tuple of float
        Mean load per unit roll length W' = normal load / contact length, [N/m].
    """

    normal_loads_N: tuple[float, ...]
    contact_lengths_m: tuple[float, ...]
    line_loads_N_m: tuple[float, ...]


def idler_roll_loads(
    geometry: TroughGeometry,
    belt_mass_kg_m: float,
    material_mass_kg_m: float,
    idler_spacing_m: float,
    inclination_rad: float = 0.0,
) -> IdlerRollLoads:
    r"""Load split between the rolls of a troughed idler set.

    Vertical load per set ``(q_B + q_G) g a cos(delta)``. Material: by the
    cross-section area above each roll (:func:`trough_cross_section`; vertical
    column, i.e. hydrostatic-slice, approximation; the shares of the full
    cross-section are used for any fill). Belt: spread uniformly over the belt
    width. Normal load on a wing roll = vertical load / cos(lambda): the
    roll reaction is normal to the roll (no tangential force apart from the
    small rolling resistance), the horizontal components of the two wings
    balance. Approximations (documented, not from a source): lateral earth
    pressure, belt transverse stiffness and non-uniformity along each roll
    are ignored; the line load is the mean over the contact length.

    Parameters
    ----------
    geometry : TroughGeometry
        Idler set and cross-section.
    belt_mass_kg_m : float
        Belt mass per metre q_B, [kg/m].
    material_mass_kg_m : float
        Material mass per metre q_G, [kg/m].
    idler_spacing_m : float
        Idler pitch a, [m].
    inclination_rad : float
        Conveyor inclination delta, [rad].

    Returns
    -------
    IdlerRollLoads

    Examples
    --------
    >>> g = TroughGeometry(1.2, 3, math.radians(35), math.radians(20), 0.465)
    >>> r = idler_roll_loads(g, 20.0, 150.0, 1.2)
    >>> [round(x) for x in r.normal_loads_N]
    [1282, 439, 439]
    """
    if belt_mass_kg_m < 0.0 or material_mass_kg_m < 0.0 or idler_spacing_m <= 0.0:
        raise ValueError("masses must be >= 0 and spacing > 0")
    g = geometry
    c = G_N_PER_KG * idler_spacing_m * math.cos(inclination_rad)
    Wb = belt_mass_kg_m * c
    Wm = material_mass_kg_m * c
    B = g.belt_width_m
    cs = trough_cross_section(g)
    if g.n_rolls == 1:
        N = Wb + Wm
        return IdlerRollLoads((N,), (B,), (N / B,))
    lam = g.trough_angle_rad
    l_flat = g._flat_length
    l_wing = 0.5 * (B - l_flat)
    wing_share = cs.wing_area_m2 / cs.area_m2 if cs.area_m2 > 0.0 else 0.0
    wing_vertical = Wm * wing_share + Wb * l_wing / B
    wing_normal = wing_vertical / math.cos(lam)
    if g.n_rolls == 2:
        return IdlerRollLoads((wing_normal,) * 2, (l_wing,) * 2, (wing_normal / l_wing,) * 2)
    centre = Wm * (cs.centre_area_m2 / cs.area_m2 if cs.area_m2 > 0.0 else 0.0) + Wb * l_flat / B
    return IdlerRollLoads(
        (centre, wing_normal, wing_normal),
        (l_flat, l_wing, l_wing),
        (centre / l_flat, wing_normal / l_wing, wing_normal / l_wing),
    )


def indentation_resistance_per_idler_set_N(
    geometry: TroughGeometry,
    belt_mass_kg_m: float,
    material_mass_kg_m: float,
    idler_spacing_m: float,
    belt_speed_m_s: float,
    cover_thickness_m: float,
    roll_diameter_m: float,
    rubber: Rubber,
    temperature_C: float | None = None,
    inclination_rad: float = 0.0,
    method: str = "analytical",
) -> float:
    r"""Indentation rolling resistance of one idler set.

    .. math::
        F_{I} = \sum_{rolls} F'(W'_{roll})\, l_{roll}

    with the roll line loads of :func:`idler_roll_loads` and F' from
    :func:`indentation_resistance_N_m` (``method="analytical"``),
    :func:`indentation_resistance_numerical_N_m` (``"numerical"``) or
    :func:`indentation_resistance_first_order_N_m` (``"first_order"``).
    All rolls have the same diameter.

    Parameters
    ----------
    geometry : TroughGeometry
        Idler set and cross-section.
    belt_mass_kg_m : float
        q_B, [kg/m].
    material_mass_kg_m : float
        q_G, [kg/m].
    idler_spacing_m : float
        Pitch a, [m].
    belt_speed_m_s : float
        V, [m/s].
    cover_thickness_m : float
        Bottom cover thickness h, [m].
    roll_diameter_m : float
        D, [m].
    rubber : PronySeries or StandardLinearSolid
        Bottom cover rubber.
    temperature_C : float, optional
        Cover temperature, [degC].
    inclination_rad : float
        Conveyor inclination, [rad].
    method : str
        "analytical", "numerical" or "first_order".

    Returns
    -------
    float
        Resistance per idler set, [N].

    Examples
    --------
    >>> from conveyor_calc.static.resistances.rubber import STEEL_CORD_BOTTOM_COVER as r
    >>> g = TroughGeometry(1.2, 3, math.radians(35), math.radians(20), 0.465)
    >>> round(indentation_resistance_per_idler_set_N(g, 20.0, 150.0, 1.2, 4.0, 0.006, 0.133, r), 2)
    5.82
    """
    funcs = {
        "analytical": indentation_resistance_N_m,
        "numerical": indentation_resistance_numerical_N_m,
        "first_order": indentation_resistance_first_order_N_m,
    }
    if method not in funcs:
        raise ValueError(f"unknown method {method!r}")
    f = funcs[method]
    loads = idler_roll_loads(geometry, belt_mass_kg_m, material_mass_kg_m, idler_spacing_m, inclination_rad)
    total = 0.0
    for Wl, length in zip(loads.line_loads_N_m, loads.contact_lengths_m):
        total += f(Wl, roll_diameter_m, cover_thickness_m, belt_speed_m_s, rubber, temperature_C) * length
    return total


# --------------------------------------------------------------------------
# Vectorised forward solution: the contact for given half widths a
# --------------------------------------------------------------------------
def _phi1_nd(z: np.ndarray) -> np.ndarray:
    out = np.ones_like(z)
    nz = z != 0.0
    out[nz] = np.expm1(z[nz]) / z[nz]
    return out


def _kernel_m_nd(u: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """:func:`_kernel_m` on broadcast arrays of u and Lambda."""
    u, lam = np.broadcast_arrays(np.asarray(u, dtype=float), np.asarray(lam, dtype=float))
    z = -u / lam
    return u**2 * _phi2(z) - u * _phi1_nd(z)


def _stress_nd(u: np.ndarray, e: np.ndarray, lams: np.ndarray) -> np.ndarray:
    """s(u) = u (2 - u) - 2 sum_i e_i m(u; Lambda_i) for u of shape (n, K), lams (n, m)."""
    m = _kernel_m_nd(u[:, :, None], lams[:, None, :])
    return u * (2.0 - u) - 2.0 * np.sum(e[None, None, :] * m, axis=2)


def _kernel_moment_nd(n: int, B: np.ndarray, lam: np.ndarray) -> np.ndarray:
    """:func:`_kernel_moment` for arrays B (n, 1) and Lambda (n, m): the same power series
    (rho = B/Lambda <= 4, sixty terms) and incomplete-gamma form."""
    B = np.asarray(B, dtype=float)
    rho = B / lam
    rs = np.minimum(rho, _SERIES_SWITCH)
    acc = np.zeros(np.broadcast(B, lam).shape)
    fact_j1 = 1.0
    power = np.ones_like(acc)
    for j in range(_N_SERIES):
        if j > 0:
            fact_j1 *= j + 1
            power = power * (-rs)
        fact_j2 = fact_j1 * (j + 2)
        acc = acc + power * (B / ((n + j + 3) * fact_j2) - 1.0 / ((n + j + 2) * fact_j1))
    series = B ** (n + 2) * acc
    with np.errstate(over="ignore", invalid="ignore"):
        ll = lam * (lam + 1.0)
        closed = (lam * B ** (n + 2) / (n + 2) - ll * B ** (n + 1) / (n + 1)
                  + ll * lam ** (n + 1) * math.factorial(n) * gammainc(n + 1, rho))
    return np.where(rho <= _SERIES_SWITCH, series, closed)


def dimensionless_contact_integrals(e: Sequence[float], lams: np.ndarray,
                                    bisections: int = 36) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    r"""(B, I_W, I_M) of the Winkler-Prony contact for many relaxation-length sets at once.

    The same solution as :func:`solve_indentation_contact` for a *given* half width: the
    exit B is the first zero of s(u) in (0, 2] (located on a 128-interval grid, then
    bisection), and the moments are the closed forms of :func:`_dimensionless_integrals`.
    ``lams`` has shape (n, m): one row of Lambda_i = V tau_i / a per half width a.
    """
    e_arr = np.asarray(e, dtype=float)
    lams = np.atleast_2d(np.asarray(lams, dtype=float))
    n = lams.shape[0]
    grid = np.linspace(0.0, 2.0, 129)[1:]
    s = _stress_nd(np.broadcast_to(grid, (n, grid.size)), e_arr, lams)
    neg = s <= 0.0
    has = neg.any(axis=1)
    k = np.argmax(neg, axis=1)
    hi = np.where(has, grid[k], 2.0)
    lo = np.where(k > 0, grid[np.maximum(k - 1, 0)], 1e-12)
    for _ in range(bisections if has.any() else 0):
        mid = 0.5 * (lo + hi)
        sm = _stress_nd(mid[:, None], e_arr, lams)[:, 0]
        pos = sm > 0.0
        lo = np.where(pos & has, mid, lo)
        hi = np.where(~pos & has, mid, hi)
    B = np.where(has, 0.5 * (lo + hi), 2.0)
    Bc = B[:, None]
    IW = (B**2 - B**3 / 3.0).copy()
    IM = -(-(B**4) / 4.0 + B**3 - B**2)
    K0 = _kernel_moment_nd(0, Bc, lams)
    K1 = _kernel_moment_nd(1, Bc, lams)
    IW = IW - 2.0 * np.sum(e_arr[None, :] * K0, axis=1)
    IM = IM + 2.0 * np.sum(e_arr[None, :] * (K1 - K0), axis=1)
    return B, IW, IM


@dataclass(frozen=True)
class IndentationTable:
    r"""F'(W') of one rubber at one speed and temperature, for any roll and cover.

    The Winkler scaling (module docstring) makes the dimensionless moments I_W, I_M depend
    on the half width a only (through Lambda_i = V tau_i / a), not on R or h. So the contact
    is solved *forward* on a grid of half widths, W'(a) = a^3 E I_W / (2 R h) and
    F'(a) = a^4 E I_M / (2 R^2 h), with no root solve for a, all grid points at once; F' at
    a load W' is then a cubic spline in (log W', log F') through the grid. ``tests`` check
    it against :func:`indentation_resistance_N_m` (exact solution per load).
    """

    rubber: PronySeries
    speed_m_s: float
    log_a: np.ndarray
    IW: np.ndarray
    IM: np.ndarray

    @classmethod
    def build(cls, rubber: Rubber, speed_m_s: float, temperature_C: float | None, a_min_m: float, a_max_m: float,
              per_decade: int = 30) -> "IndentationTable":
        p = _prony_at(rubber, temperature_C)
        E = p.equilibrium_modulus_Pa
        e = [Ei / E for Ei in p.moduli_Pa]
        n = max(int(math.ceil(per_decade * math.log10(a_max_m / a_min_m))) + 1, 8)
        log_a = np.linspace(math.log(a_min_m), math.log(a_max_m), n)
        a = np.exp(log_a)
        tau = np.asarray(p.relaxation_times_s, dtype=float)
        lams = speed_m_s * tau[None, :] / a[:, None] if speed_m_s > 0 else np.full((n, tau.size), 1e-300)
        _, IW, IM = dimensionless_contact_integrals(e, lams)
        return cls(p, speed_m_s, log_a, IW, IM)

    def curve(self, roll_diameter_m: float, cover_thickness_m: float):
        """(log W' grid, log F' grid, spline) for one roll diameter and cover."""
        from scipy.interpolate import CubicSpline
        E = self.rubber.equilibrium_modulus_Pa
        R, h = 0.5 * roll_diameter_m, cover_thickness_m
        a = np.exp(self.log_a)
        W = a**3 * E * self.IW / (2.0 * R * h)
        F = a**4 * E * self.IM / (2.0 * R**2 * h)
        ok = (W > 0) & (F > 0)
        lw, lf = np.log(W[ok]), np.log(F[ok])
        return lw, lf, CubicSpline(lw, lf)


def indentation_resistance_array_N_m(table: IndentationTable, curve, loads_N_m: np.ndarray) -> np.ndarray:
    """F'(W') for an array of loads from an :class:`IndentationTable` curve; zero at zero
    load; outside the grid the Winkler power law F' ~ W'^(4/3) continues the end values."""
    lw, lf, spline = curve
    W = np.asarray(loads_N_m, dtype=float)
    out = np.zeros_like(W)
    pos = W > 0
    x = np.log(W[pos])
    y = np.where(x < lw[0], lf[0] + 4.0 / 3.0 * (x - lw[0]),
                 np.where(x > lw[-1], lf[-1] + 4.0 / 3.0 * (x - lw[-1]), spline(np.clip(x, lw[0], lw[-1]))))
    out[pos] = np.exp(y)
    return out


def roll_load_profile(
    geometry: TroughGeometry,
    belt_mass_kg_m: float,
    material_mass_kg_m: float,
    idler_spacing_m: float,
    nodes: int = 8,
) -> tuple[tuple[np.ndarray, np.ndarray], ...]:
    r"""The load along each roll of a level idler set: (line loads N/m, lengths m) per roll.

    Normal load per unit roll length at lateral position y, from the trough cross-section
    (:func:`material_depth_m`, the same vertical-column split as :func:`idler_roll_loads`)::

        centre roll:  w(y) = g a [q_G H(y) / A + q_B / B]
        wing roll:    w(y) = g a [q_G H(y) / A + q_B / (B cos lambda)]

    (A the full cross-section area, so that q_G H / A is the material weight per unit
    width; on a wing, a length ds of roll sits under dy = ds cos lambda of width, and the
    roll reaction is normal to the roll). Each roll's loaded part is integrated by
    ``nodes``-point Gauss-Legendre (weights in m), the belt-only part beyond the material
    edge is one node of its own length. The sum of w ds over a roll is its normal load of
    :func:`idler_roll_loads` (checked in the tests), but F' ~ W'^(4/3) is convex, so the
    indentation of the real, uneven load is larger than that of the mean line load.
    On an inclined strand every load scales with cos(delta).
    """
    g = geometry
    c = G_N_PER_KG * idler_spacing_m
    cs = trough_cross_section(g)
    A = cs.area_m2
    qm = material_mass_kg_m / A if A > 0 else 0.0
    B = g.belt_width_m
    l_c, w, y_e, z_e, lam = _section_params(g)
    x, wts = _leggauss(nodes)

    def gauss(lo, hi):
        return 0.5 * (hi - lo) * x + 0.5 * (hi + lo), 0.5 * (hi - lo) * wts

    rolls = []
    if g.n_rolls == 1:
        # the flat roll: material over |y| <= y_e, belt only beyond
        ys, ws = gauss(0.0, y_e)
        loads = c * (qm * material_depth_m(ys, g) + belt_mass_kg_m / B)
        rest = 0.5 * B - y_e
        L = np.concatenate([loads, [c * belt_mass_kg_m / B]])
        W = np.concatenate([2.0 * ws, [2.0 * max(rest, 0.0)]])
        return ((L, W),)
    if g.n_rolls == 3:
        ys, ws = gauss(0.0, 0.5 * l_c)
        loads = c * (qm * material_depth_m(ys, g) + belt_mass_kg_m / B)
        rolls.append((loads, 2.0 * ws))
    l_wing = 0.5 * (B - g._flat_length)
    belt_w = c * belt_mass_kg_m / (B * math.cos(lam))
    ss, ws = gauss(0.0, w)
    ys = 0.5 * l_c + ss * math.cos(lam)
    loads = c * qm * material_depth_m(ys, g) + belt_w
    wing = (np.concatenate([loads, [belt_w]]), np.concatenate([ws, [max(l_wing - w, 0.0)]]))
    rolls += [wing, wing]
    return tuple(rolls)
