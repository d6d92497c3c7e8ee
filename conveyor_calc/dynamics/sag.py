r"""Non-linear tension-strain law of a belt element that spans several idler pitches.

Source: Beavers, Morrison & Rea, "Non-Linear Model for Dynamic Analysis of Conveyors"
(the seed paper, section *Dynamic Model*, eqs. 2-8) and ``shared/reference/physics.md`` §4.

Physical picture
----------------
One finite element of reference (chord) length ``h`` lies on ``n = h / a`` idler pitches of
length ``a`` [m].  Between two idlers the belt (weight per length ``w = q g`` [N/m], belt plus
bulk material) sags.  The belt material between the element's end nodes is longer than the
chord by the *arc ratio* ``r(T) = s(T) / a >= 1`` where ``s`` is the arc length of the sag
curve over one pitch, and it is stretched elastically by ``T / EA`` (paper eq. 6).  With the
unstretched material length equal to the reference chord (``l0 = h``), the chord of the
element under tension ``T`` is

.. math::  L(T) = h \, \frac{1 + T/EA}{r(T)}, \qquad
           \varepsilon(T) = \frac{L}{h} - 1 = \frac{T/EA - d(T)}{1 + d(T)},
           \qquad d = r - 1  .

This is the paper's superposition (eq. 7): elongation from strain (positive) minus the length
taken up by sag (negative).  The paper adds the two strains, ``eps = T/EA - d``
(``combine="additive"``); the default ``combine="exact"`` divides by ``1 + d`` which is the
exact kinematics of fitting the stretched material onto the sagging pitches.  The two differ by
``d * T/EA`` (about 1e-6 in practice).

Sag curve (paper eqs. 2-3)
--------------------------
* String (``EI = 0``): the statically sagging belt is a catenary,
  ``y'(u) = sinh(w u / T)`` with ``u`` measured from mid-span, closed form
  ``s = (2 T / w) sinh(w a / (2 T))`` (physics.md §4).
* Beam-string (``EI > 0``): static part of eq. 2, ``EI y'''' - T y'' = -w``, with the belt
  continuous over equal spans, hence by symmetry ``y = 0`` and ``y' = 0`` at the idlers.  With
  ``k = sqrt(T / EI)`` and ``b = a / 2`` the slope is

  .. math:: y'(u) = \frac{w}{T}\Big[u - b\,\frac{\sinh(k u)}{\sinh(k b)}\Big] .

  It tends to the parabola (``y' = w u / T``) for ``EI -> 0`` and to the clamped beam
  ``y' = w u (b^2 - u^2) / (6 EI)`` for ``T -> 0``; the sag therefore stays finite at zero
  tension and the element has a finite *slack strain* ``eps(0)``.  (Small-slope beam theory:
  outside its validity when the sag ratio exceeds a few per cent; document, do not rely on it.)

Arc length (paper eqs. 4-5)
---------------------------
``s = \int_0^a sqrt(1 + y'^2) dx`` has no closed form for the beam-string; it is evaluated with
Gauss-Legendre quadrature (10 points, as in the paper).  The integrand is even about mid-span,
so the rule is applied to the half span (a 10-point rule on the full span would only see 5
distinct values).  With ``EI > 0`` the half span is split at the idler boundary layer (width
``~ 1/k``) and the rule is applied on each panel.  The deficit ``d`` is integrated directly as
``y'^2 / (1 + sqrt(1 + y'^2))`` to avoid cancellation.

No compression: ``T >= 0``.  For strains at or below the slack strain (``-1`` for the catenary,
whose sag grows without bound as ``T -> 0``; ``eps(0) > -1`` with bending stiffness) the element
is slack and ``T = 0``.  At absurd sag (``T`` below about ``0.1 w a``, sag longer than the
pitch) the catenary strain equals ``-1`` to round-off, so the inverse is not unique there; the
integrator's tables stop at a sag ratio of 25 % and ramp linearly to zero below it.

Units: N, m throughout; strain dimensionless.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

__all__ = [
    "G",
    "catenary_arc_length",
    "parabola_arc_length",
    "ernst_modulus",
    "beam_string_slope",
    "gauss_legendre_arc_length",
    "secant_modulus",
    "SagLaw",
    "SecantTracker",
    "TensionTable",
]

G = 9.81  #: standard gravity used by the project [m/s^2] (physics.md)

MAX_SEGMENTS = 8  #: segments per :class:`TensionTable` (the kernel scans them)
#: tensions at which :meth:`TensionTable.from_law` evaluates the forward law to invert it
#: (geometric, ``T_a`` to ``T_max``): 8000 keep the table within 1e-6 of the exact law for
#: weights of 0.6-5.7 kN/m on 1.5 m pitches, EI of 0 to 5000 N m2 (tests check 1e-5)
TENSION_GRID_POINTS = 8000
_BL_WIDTH = 12.0  # boundary-layer panel width in units of 1/k (exp(-12) ~ 6e-6 outside)
_SERIES_KB = 0.5  # below k*b use the power series of the beam-string slope


# ---------------------------------------------------------------------------------------------
# closed forms used as checks
# ---------------------------------------------------------------------------------------------

def catenary_arc_length(T, a, w):
    r"""Arc length of a catenary over one idler pitch.

    ``s = (2 T / w) sinh(w a / (2 T))``  (physics.md §4; string limit of paper eq. 3).

    Parameters: ``T`` horizontal tension [N] (> 0), ``a`` pitch [m], ``w`` weight per length
    [N/m].  Returns ``s`` [m].  ``w = 0`` gives ``a``.

    >>> round(float(catenary_arc_length(10_000.0, 1.5, 1500.0)), 6)   # 1.5 (1 + 0.1125^2/6 ...)
    1.503166
    """
    T = np.asarray(T, dtype=float)
    phi = 0.5 * w * a / T
    with np.errstate(over="ignore", invalid="ignore"):
        out = np.where(phi > 0, a * np.sinh(phi) / np.where(phi > 0, phi, 1.0), a)
    return out


def parabola_arc_length(T, a, w):
    r"""Arc length of the parabolic sag curve over one pitch.

    With ``m = w a / (2 T)`` (end slope): ``s = (a/2) [sqrt(1 + m^2) + asinh(m) / m]
    ~ a (1 + (w a)^2 / (24 T^2))`` (physics.md §4).  The beam-string curve tends to this for
    ``EI -> 0``.  Units as :func:`catenary_arc_length`.

    >>> round(float(parabola_arc_length(10_000.0, 1.5, 1500.0)), 6)
    1.503158
    """
    T = np.asarray(T, dtype=float)
    m = 0.5 * w * a / T
    with np.errstate(invalid="ignore", divide="ignore"):
        ratio = np.where(m > 0, np.arcsinh(m) / np.where(m > 0, m, 1.0), 1.0)
    return 0.5 * a * (np.sqrt(1.0 + m * m) + ratio)


def ernst_modulus(T, a, w, EA):
    r"""Ernst's equivalent (tangent) modulus of a sagging belt.

    ``E_eq = EA / (1 + (w a)^2 EA / (12 T^3))``  (physics.md §4; small-sag, additive
    superposition).  ``T`` [N], ``a`` [m], ``w`` [N/m], ``EA`` [N]; returns [N] (force per unit
    strain).  Analytical check of the tangent of :class:`SagLaw` at low tension and of the
    paper's secant modulus (eq. 8).

    >>> round(float(ernst_modulus(20_000.0, 1.5, 1000.0, 1.0e8)) / 1e8, 4)   # 1 / (1 + 2.34)
    0.2991
    """
    T = np.asarray(T, dtype=float)
    return EA / (1.0 + (w * a) ** 2 * EA / (12.0 * T**3))


# ---------------------------------------------------------------------------------------------
# sag curve and Gauss-Legendre arc length
# ---------------------------------------------------------------------------------------------

@lru_cache(maxsize=16)
def _gauss(n: int):
    x, wt = np.polynomial.legendre.leggauss(n)
    return x, wt


def beam_string_slope(u, T, a, w, EI):
    r"""Slope ``y'(u)`` of the sagging belt, ``u`` from mid-span (``0 <= u <= a/2``).

    ``EI = 0``: catenary ``y' = sinh(w u / T)``.
    ``EI > 0``: ``y' = (w/T) [u - b sinh(k u) / sinh(k b)]``, ``k = sqrt(T/EI)``, ``b = a/2``
    (static part of paper eq. 2 with ``y = y' = 0`` at the idlers).  Evaluated without overflow
    for large ``k b`` and by its power series for small ``k b`` (the ``T -> 0`` beam limit).
    Accepts complex ``T`` (complex-step derivatives).

    ``u`` [m], ``T`` [N], ``a`` [m], ``w`` [N/m], ``EI`` [N m^2]; dimensionless result.

    >>> round(float(beam_string_slope(0.5, 1.0e4, 1.5, 1000.0, 0.0)), 6)
    0.050021
    >>> round(float(beam_string_slope(0.5, 1.0e4, 1.5, 1000.0, 1e-9)), 6)   # ~ parabola w u/T
    0.05
    """
    u = np.asarray(u, dtype=float)
    T = np.asarray(T)
    if EI <= 0.0:
        with np.errstate(over="ignore"):
            return np.sinh(w * u / T)
    b = 0.5 * a
    k = np.sqrt(T / EI)
    kb = np.real(k) * b
    small = kb < _SERIES_KB
    # large k b: S = exp(-k (b - u)) (1 - exp(-2 k u)) / (1 - exp(-2 k b))
    kk = np.where(small, 1.0, k)
    with np.errstate(over="ignore", invalid="ignore", under="ignore"):
        S = np.exp(-kk * (b - u)) * (-np.expm1(-2.0 * kk * u)) / (-np.expm1(-2.0 * kk * b))
        big = (w / T) * (u - b * S)
    if not np.any(small):
        return big
    # small k b: y' = (w/EI) u sum_{j>=1} k^(2j-2) (b^2j - u^2j)/(2j+1)!  /  N(b)
    ks = np.where(small, k, 0.0)
    k2 = ks * ks
    num = np.zeros(np.broadcast(u, ks).shape, dtype=np.result_type(u, ks))
    den = np.ones_like(num)
    fact = 1.0
    kpow = np.ones_like(num)  # k^(2j-2)
    for j in range(1, 14):
        fact *= (2 * j) * (2 * j + 1)  # (2j+1)!
        num = num + kpow * (b ** (2 * j) - u ** (2 * j)) / fact
        den = den + kpow * k2 * b ** (2 * j) / fact
        kpow = kpow * k2
    series = (w / EI) * u * num / den
    return np.where(small, series, big)


def _deficit(T, a, w, EI, n_gauss):
    """d(T) = s/a - 1 by Gauss-Legendre on the half span (see module doc).  T: 1-d array."""
    T = np.asarray(T)
    if w == 0.0:
        return np.zeros_like(T)
    x, wt = _gauss(n_gauss)
    b = 0.5 * a
    if EI > 0.0:
        k = np.sqrt(np.real(T) / EI)
        with np.errstate(divide="ignore"):
            delta = np.minimum(b, _BL_WIDTH / np.where(k > 0, k, 1e-300))
    else:
        delta = np.zeros(np.real(T).shape)
    # panel 1: [0, b - delta], panel 2: [b - delta, b]
    lo1, hi1 = np.zeros_like(delta), b - delta
    lo2, hi2 = b - delta, np.full_like(delta, b)
    total = 0.0
    panels = ((lo1, hi1), (lo2, hi2)) if EI > 0.0 else ((lo1, hi1),)
    for lo, hi in panels:
        half = 0.5 * (hi - lo)
        mid = 0.5 * (hi + lo)
        uu = mid[..., None] + half[..., None] * x  # (nT, n)
        if EI > 0.0:
            yp = beam_string_slope(uu, T[..., None], a, w, EI)
            integrand = yp * yp / (1.0 + np.sqrt(1.0 + yp * yp))
        else:  # catenary: sqrt(1 + sinh^2) - 1 = cosh - 1 = 2 sinh^2(x/2)
            with np.errstate(over="ignore"):
                sh = np.sinh(0.5 * w * uu / T[..., None])
                integrand = 2.0 * sh * sh
        total = total + half * np.sum(integrand * wt, axis=-1)
    return total / b


def gauss_legendre_arc_length(T, a, w, EI=0.0, n_gauss=10):
    r"""Belt arc length over one idler pitch by Gauss-Legendre quadrature (paper eqs. 4-5).

    ``s = \int_0^a sqrt(1 + y'(x)^2) dx`` with ``y'`` from :func:`beam_string_slope`,
    ``n_gauss``-point rule (paper: 10) on the half span (symmetry), two panels when ``EI > 0``.
    ``T`` [N] (> 0), ``a`` [m], ``w`` [N/m], ``EI`` [N m^2]; returns ``s`` [m].

    >>> s_gl = gauss_legendre_arc_length(10_000.0, 1.5, 1500.0)
    >>> abs(float(s_gl - catenary_arc_length(10_000.0, 1.5, 1500.0))) < 1e-12
    True
    """
    T = np.asarray(T, dtype=float)
    d = _deficit(np.atleast_1d(T).ravel(), a, w, EI, n_gauss)
    return (a * (1.0 + d)).reshape(T.shape)


def secant_modulus(T_prev, T, eps_prev, eps, tangent=None):
    r"""Secant modulus of paper eq. 8: ``E_j = (T_j - T_{j-1}) / (eps_j - eps_{j-1})`` [N].

    Where the strain change is below 1e-14 the secant is undefined and ``tangent`` (if given,
    e.g. :meth:`SagLaw.tangent_modulus`) is returned instead, else ``nan``.

    >>> round(float(secant_modulus(1000.0, 2000.0, 0.0, 1e-5)))
    100000000
    """
    T_prev, T, eps_prev, eps = map(lambda z: np.asarray(z, dtype=float), (T_prev, T, eps_prev, eps))
    de = eps - eps_prev
    ok = np.abs(de) > 1e-14
    with np.errstate(divide="ignore", invalid="ignore"):
        sec = np.where(ok, (T - T_prev) / np.where(ok, de, 1.0), np.nan)
    if tangent is not None:
        sec = np.where(ok, sec, tangent)
    return sec


# ---------------------------------------------------------------------------------------------
# the law
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class SagLaw:
    r"""Tension-strain law of a belt element on idlers (paper eqs. 3-7).

    Parameters
    ----------
    pitch : idler spacing ``a`` [m]
    weight_per_length : ``w = q g`` [N/m] of belt + bulk material (0: no sag, linear law)
    EA : longitudinal belt stiffness [N] (per belt, i.e. modulus per width times width)
    EI : bending stiffness [N m^2] (0: string / catenary)
    n_gauss : Gauss-Legendre points per panel (paper: 10)
    combine : ``"exact"`` (``eps = (1 + T/EA)/(1 + d) - 1``) or ``"additive"`` (paper eq. 7
        read literally, ``eps = T/EA - d``)

    Strain is the chord strain of an element whose unstretched material length equals its
    reference chord; the integrator adds a per-element offset, so the convention cancels.

    >>> law = SagLaw(pitch=1.5, weight_per_length=1500.0, EA=1.0e8)
    >>> eps = law.strain(50_000.0)
    >>> round(float(law.tension(eps)), 6)
    50000.0
    """

    pitch: float
    weight_per_length: float
    EA: float
    EI: float = 0.0
    n_gauss: int = 10
    combine: str = "exact"

    def __post_init__(self):
        if self.pitch <= 0 or self.EA <= 0:
            raise ValueError("pitch and EA must be positive")
        if self.weight_per_length < 0 or self.EI < 0:
            raise ValueError("weight_per_length and EI must be >= 0")
        if self.combine not in ("exact", "additive"):
            raise ValueError("combine must be 'exact' or 'additive'")

    # -- forward law --------------------------------------------------------------------------
    def sag_deficit(self, T):
        """``d(T) = s/a - 1`` [-], arc-length excess of the sag curve (paper eq. 5).

        ``T = 0``: ``inf`` for the catenary, the finite beam value for ``EI > 0``.
        """
        T = np.asarray(T)
        shape = T.shape
        Tf = np.atleast_1d(T).ravel()
        out = np.empty(Tf.shape, dtype=np.result_type(Tf, float))
        pos = np.real(Tf) > 0
        if np.any(pos):
            out[pos] = _deficit(Tf[pos], self.pitch, self.weight_per_length, self.EI, self.n_gauss)
        if np.any(~pos):
            out[~pos] = self._deficit_zero()
        return out.reshape(shape)

    def _deficit_zero(self):
        if self.weight_per_length == 0.0:
            return 0.0
        if self.EI == 0.0:
            return np.inf
        # clamped beam limit: y' = w u (b^2-u^2)/(6 EI)
        return float(_deficit(np.array([1e-300]), self.pitch, self.weight_per_length, self.EI,
                              self.n_gauss)[0])

    def arc_ratio(self, T):
        """``r(T) = s/a`` [-] (>= 1)."""
        return 1.0 + self.sag_deficit(T)

    def strain(self, T):
        r"""Chord strain ``eps(T)`` [-] (paper eq. 7).  Vectorised; ``T <= 0`` gives the slack strain.

        ``exact``: ``eps = (T/EA - d)/(1 + d)``; ``additive``: ``eps = T/EA - d``.
        """
        T = np.asarray(T)
        Tp = np.where(np.real(T) > 0, T, 0.0)
        d = self.sag_deficit(Tp)
        with np.errstate(invalid="ignore"):
            if self.combine == "additive":
                e = Tp / self.EA - d
            else:
                e = np.where(np.isinf(np.real(d)), -1.0, (Tp / self.EA - d) / (1.0 + d))
        if self.combine == "additive":
            e = np.where(np.isinf(np.real(d)), -np.inf, e)
        return e

    def length(self, T, L0):
        """Element chord length ``L(T) = L0 (1 + eps(T))`` [m] for reference length ``L0`` [m]."""
        return L0 * (1.0 + self.strain(T))

    @property
    def slack_strain(self) -> float:
        """Strain at zero tension [-]: ``-1`` catenary, ``-d0/(1+d0)`` with EI, 0 without sag."""
        return float(np.real(self.strain(0.0)))

    def strain_derivative(self, T):
        """``d eps / d T`` [1/N] by complex-step differentiation (exact to round-off). ``T > 0``."""
        T = np.asarray(T, dtype=float)
        h = np.maximum(T, 1e-300) * 1e-20
        return np.imag(self.strain(T + 1j * h)) / h

    def tangent_modulus(self, T):
        r"""Tangent modulus ``dT/deps`` [N]; 0 for ``T <= 0``.

        High tension: ``-> EA``; low tension: ``~ EA / (1 + (w a)^2 EA / (12 T^3))`` (Ernst).
        """
        T = np.asarray(T, dtype=float)
        pos = T > 0
        out = np.zeros(T.shape)
        if np.any(pos):
            with np.errstate(divide="ignore"):  # (underflow only at absurd sag, T << w a)
                out[pos] = 1.0 / self.strain_derivative(T[pos])
        return out

    # -- inverse law --------------------------------------------------------------------------
    def tension(self, strain, rtol=1e-13, max_iter=100):
        r"""Exact inverse ``T(eps)`` [N], vectorised over any array of strains.

        A forward evaluation of the law on a logarithmic tension grid gives every strain a
        bracket and a starting value; then safeguarded Newton on ``z = ln T`` (bisection
        whenever a step leaves the bracket) with complex-step derivatives.  Converges for any
        monotone ``eps(T)``.  ``eps <= slack strain``: ``T = 0``.

        >>> law = SagLaw(1.5, 1500.0, 1.0e8)
        >>> float(law.tension(law.slack_strain)), float(law.tension(-2.0))
        (0.0, 0.0)
        """
        e = np.asarray(strain, dtype=float)
        shape = e.shape
        e = np.atleast_1d(e).ravel()
        out = np.zeros_like(e)
        if self.weight_per_length == 0.0 and self.combine == "exact":
            return (self.EA * np.maximum(e, 0.0)).reshape(shape)
        es = self.slack_strain
        idx = np.nonzero(e > es)[0]
        if idx.size == 0:
            return out.reshape(shape)
        et = e[idx]
        wa = max(self.weight_per_length * self.pitch, 1e-12 * self.EA)
        # coarse forward grid -> bracket and start value
        t_lo, t_hi = 1e-4 * wa, max(10.0 * wa, 2.0 * self.EA * max(float(et.max()), 0.0) + 10.0 * wa)
        for _ in range(60):
            e_lo = float(np.real(self.strain(t_lo)))
            if e_lo < et.min():
                break
            t_lo *= 1e-3
        for _ in range(60):
            if float(np.real(self.strain(t_hi))) > et.max():
                break
            t_hi *= 4.0
        grid = np.geomspace(t_lo, t_hi, 600)
        eg = np.real(self.strain(grid))
        eg = np.maximum.accumulate(eg)
        j = np.clip(np.searchsorted(eg, et), 1, len(grid) - 1)
        zl, zh = np.log(grid[j - 1]), np.log(grid[j])
        frac = np.clip((et - eg[j - 1]) / np.maximum(eg[j] - eg[j - 1], 1e-300), 0.0, 1.0)
        z = zl + frac * (zh - zl)
        active = np.ones(et.shape, dtype=bool)
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            for _ in range(max_iter):
                a_idx = np.nonzero(active)[0]
                if a_idx.size == 0:
                    break
                za = z[a_idx]
                Ta = np.exp(za)
                ec = self.strain(Ta + 1j * Ta * 1e-20)
                f = np.real(ec) - et[a_idx]
                dfdz = np.imag(ec) / 1e-20  # d eps / d ln T
                zl[a_idx] = np.where(f < 0, za, zl[a_idx])
                zh[a_idx] = np.where(f >= 0, za, zh[a_idx])
                znew = za - f / dfdz
                outside = ~np.isfinite(znew) | (znew <= zl[a_idx]) | (znew >= zh[a_idx])
                znew = np.where(outside, 0.5 * (zl[a_idx] + zh[a_idx]), znew)
                conv = (np.abs(znew - za) <= rtol) | ((zh[a_idx] - zl[a_idx]) <= rtol) | (f == 0)
                z[a_idx] = np.where(f == 0, za, znew)
                active[a_idx[conv]] = False
        out[idx] = np.exp(z)
        return out.reshape(shape)

    def secant_modulus(self, T_prev, T):
        """Secant modulus (paper eq. 8) between two tensions on this law [N]."""
        return secant_modulus(T_prev, T, np.real(self.strain(T_prev)), np.real(self.strain(T)),
                              tangent=self.tangent_modulus(T))

    def table(self, n: int = 512, max_sag_ratio: float = 0.25, T_max: float | None = None,
              tol: float = 1e-6):
        """Monotone interpolation table of this law for the integrator (:class:`TensionTable`).

        Cached per distinct ``(law, n, max_sag_ratio, T_max, tol)`` (the law is immutable).
        """
        return _cached_table(self, n, max_sag_ratio, T_max, tol)


@lru_cache(maxsize=64)
def _cached_table(law, n, max_sag_ratio, T_max, tol):
    return TensionTable.from_law(law, n=n, max_sag_ratio=max_sag_ratio, T_max=T_max, tol=tol)


# ---------------------------------------------------------------------------------------------
# paper eq. 8 as an incremental scheme
# ---------------------------------------------------------------------------------------------

@dataclass
class SecantTracker:
    r"""Incremental tension update with the secant modulus of paper eq. 8 (vectorised).

    The paper recomputes the stiffness each time step as
    ``E_j = (sigma_j - sigma_{j-1}) / (eps_j - eps_{j-1})`` and advances the tension with it.
    Taken literally (``T_{j+1} = T_j + E_j (eps_{j+1} - eps_j)``) the state drifts off the law.
    This tracker uses the *curve* strain ``eps_law(T_j)`` in the increment,

    ``T_{j+1} = max(0, T_j + E_j (eps_{j+1} - eps_law(T_j)))``,

    which is one secant iteration of ``eps_law(T) = eps_{j+1}`` per step, warm-started from
    the previous step: self-correcting, and exact when the strain stops changing.  ``E_j`` is
    the secant through the last two points on the law (tangent where they coincide).

    ``law``: :class:`SagLaw`; ``T0``: initial tensions [N] (array).
    """

    law: SagLaw
    T0: np.ndarray
    T: np.ndarray = field(init=False)
    E: np.ndarray = field(init=False)
    _e_law: np.ndarray = field(init=False)

    def __post_init__(self):
        self.T = np.asarray(self.T0, dtype=float).copy()
        self._e_law = np.real(self.law.strain(self.T))
        self.E = self.law.tangent_modulus(self.T)

    def update(self, strain):
        """Advance to new strains [-]; returns the tensions [N]."""
        strain = np.asarray(strain, dtype=float)
        T_new = np.maximum(0.0, self.T + self.E * (strain - self._e_law))
        e_new = np.real(self.law.strain(T_new))
        tan = self.law.tangent_modulus(T_new)
        self.E = np.where(T_new > 0,
                          secant_modulus(self.T, T_new, self._e_law, e_new, tangent=tan),
                          self.law.tangent_modulus(np.maximum(self.T, 1e-9)))
        self.E = np.where(np.isfinite(self.E) & (self.E > 0), self.E, tan)
        self.T, self._e_law = T_new, e_new
        return self.T


# ---------------------------------------------------------------------------------------------
# the fast table used by the integrator
# ---------------------------------------------------------------------------------------------

@dataclass(frozen=True, eq=False)
class TensionTable:
    r"""Monotone piecewise-linear table ``T(eps)`` for the hot loop: O(1) lookup, no search.

    Layout (strain increasing):

    * ``eps <= eps_slack``: ``T = 0`` (slack: no compression);
    * ``eps_slack < eps < bp[0]``: linear ramp from 0 to ``T_a`` (only where the law's
      low-tension end was cut at ``max_sag_ratio``; the sag law is not physical there anyway);
    * ``bp[k] <= eps < bp[k+1]``: segment ``k`` (at most ``MAX_SEGMENTS``), nodes uniformly
      spaced in strain (spacing ``de[k]``), tensions ``T`` the exact inverse of the law at the
      node strains (:meth:`SagLaw.tension`), linear interpolation in between.  Segments split
      the range at a third and three times the knee tension ``T_k = ((w a)^2 EA / 12)^(1/3)``
      (where sag and elastic strain are equal, Ernst), so the knee gets its own fine grid, and
      geometrically (ratio <= 6) below it; node counts per segment are refined until the
      estimated interpolation error is below ``tol`` relative to the local tension;
    * ``eps >= bp[-1]``: linear extrapolation with ``slope_end``, the tangent modulus at
      ``T_max`` (default ``0.02 EA``; the residual sag non-linearity beyond is negligible).

    ``U`` holds the strain-energy density ``\int_{eps_slack}^{eps} T d eps`` [N] at the nodes,
    exact for the piecewise-linear law (used by the integrator's energy balance).

    With the defaults (``tol = 1e-6``) a table has about 3,000-15,000 nodes, takes 15-100 ms to
    build (:meth:`from_law`; cached per law by :meth:`SagLaw.table`) and is within 1e-6 of the exact law over its
    range (the tests check 1e-5).
    """

    eps_slack: float
    bp: np.ndarray          # segment breakpoints (strain), len nseg + 1
    de: np.ndarray          # node spacing per segment
    offset: np.ndarray      # first node of each segment in T/U
    count: np.ndarray       # nodes per segment
    T: np.ndarray           # node tensions, segments concatenated [N]
    U: np.ndarray           # strain energy density at nodes [N]
    slope_end: float        # dT/deps beyond the last node [N]
    EA: float

    # -- construction -------------------------------------------------------------------------
    @classmethod
    def from_law(cls, law: SagLaw, n: int = 512, max_sag_ratio: float = 0.25,
                 T_max: float | None = None, tol: float = 1e-6, exact_inverse: bool = False) -> "TensionTable":
        """Tabulate ``law`` from ``T_a = w a / (8 max_sag_ratio)`` to ``T_max`` [N].

        ``n`` is the starting node count per segment (refined until the estimated relative
        interpolation error is below ``tol``; at most 65536 nodes per segment).

        The node tensions come from the forward law evaluated once on a dense geometric grid
        of tensions (``TENSION_GRID_POINTS`` from ``T_a`` to ``T_max``) and inverted by linear
        interpolation: the forward law is closed form (catenary) or a 10-point quadrature, so
        a table costs 15-100 ms; ``exact_inverse=True`` inverts at every node with
        :meth:`SagLaw.tension` (Newton, 0.2-0.4 s a table, the same table to 1e-7). The error
        estimate uses the exact forward law either way, so the table meets ``tol``. The speed
        is what lets the dynamics tabulate the sag law of the material on the belt at many
        load levels (:mod:`~conveyor_calc.dynamics.material`).
        """
        if T_max is None:
            T_max = 0.02 * law.EA
        es = law.slack_strain
        w, a = law.weight_per_length, law.pitch
        if w == 0.0 and law.combine == "exact":
            e_hi = float(np.real(law.strain(T_max)))
            return cls._make(es, [np.array([es, e_hi])], [np.array([0.0, T_max])],
                             float(law.tangent_modulus(T_max)), law.EA)
        T_a = w * a / (8.0 * max_sag_ratio)
        if not T_max > T_a:
            raise ValueError("T_max must exceed the low-tension cut w a / (8 max_sag_ratio)")
        if exact_inverse:
            inverse = law.tension
        else:
            Tn = np.geomspace(T_a * (1 - 1e-9), T_max * (1 + 1e-9), TENSION_GRID_POINTS)
            en = np.maximum.accumulate(np.real(law.strain(Tn)))

            def inverse(e):
                return np.interp(e, en, Tn)
        T_k = ((w * a) ** 2 * law.EA / 12.0) ** (1.0 / 3.0)
        # sag-dominated range: geometric cuts (ratio <= 6) so the strain spans of one segment
        # stay comparable (there T ~ (-eps)^(-1/2)); then the knee; then the near-linear range
        T_1, T_2 = min(max(T_k / 3.0, T_a), T_max), min(max(3.0 * T_k, T_a), T_max)
        n_low = max(1, int(np.ceil(np.log(T_1 / T_a) / np.log(6.0)))) if T_1 > T_a else 0
        n_low = min(n_low, MAX_SEGMENTS - 2)
        low = list(np.geomspace(T_a, T_1, n_low + 1)) if n_low else [T_a]
        cuts = sorted(set(low) | {T_1, T_2, T_max})
        grids, tens = [], []
        for T_lo, T_hi in zip(cuts[:-1], cuts[1:]):
            e_lo, e_hi = (float(np.real(law.strain(t))) for t in (T_lo, T_hi))
            m = n
            for _ in range(4):
                g = np.linspace(e_lo, e_hi, m)
                Tg = inverse(g)
                Tg[0], Tg[-1] = T_lo, T_hi
                Tg = np.maximum.accumulate(Tg)
                # interpolation error estimate at interval midpoints via the forward law
                Tm = 0.5 * (Tg[1:] + Tg[:-1])
                em = 0.5 * (g[1:] + g[:-1])
                k = np.diff(Tg) / np.diff(g)
                err = float(np.max(np.abs(np.real(law.strain(Tm)) - em) * k / Tm))
                if err <= tol or m >= 65536:
                    break
                m = int(min(65536, np.ceil(m * np.sqrt(err / tol) * 1.15)))
            grids.append(g)
            tens.append(Tg)
        slope_end = float(law.tangent_modulus(T_max))
        return cls._make(es, grids, tens, slope_end, law.EA)

    @classmethod
    def linear(cls, EA: float, T_max: float | None = None) -> "TensionTable":
        """Linear elastic law without compression: ``T = EA max(eps, 0)`` [N].

        >>> tab = TensionTable.linear(1.0e6)
        >>> [float(t) for t in tab([-0.01, 0.001, 0.05])]
        [0.0, 1000.0, 50000.0]
        """
        T_max = 0.02 * EA if T_max is None else T_max
        return cls._make(0.0, [np.array([0.0, T_max / EA])], [np.array([0.0, T_max])], EA, EA)

    @classmethod
    def _make(cls, es, grids, tens, slope_end, EA):
        bp = np.array([g[0] for g in grids] + [grids[-1][-1]])
        de = np.array([(g[-1] - g[0]) / (len(g) - 1) for g in grids])
        count = np.array([len(g) for g in grids], dtype=np.int64)
        offset = np.concatenate(([0], np.cumsum(count)[:-1])).astype(np.int64)
        T = np.concatenate(tens).astype(float)
        U = np.empty_like(T)
        acc = 0.5 * tens[0][0] * (grids[0][0] - es)  # ramp
        for k, (g, t) in enumerate(zip(grids, tens)):
            seg = acc + np.concatenate(([0.0], np.cumsum(0.5 * (t[1:] + t[:-1]) * de[k])))
            U[offset[k]:offset[k] + count[k]] = seg
            acc = seg[-1]
        return cls(float(es), bp, de, offset, count, T, U, float(slope_end), float(EA))

    # -- evaluation (same formulas as the integrator kernel) ----------------------------------
    @property
    def eps_end(self) -> float:
        return float(self.bp[-1])

    @property
    def T_a(self) -> float:
        return float(self.T[0])

    def _locate(self, e):
        """segment index (-1 ramp/slack, nseg beyond), node index and fraction."""
        nseg = len(self.de)
        k = np.searchsorted(self.bp, e, side="right") - 1  # bp[k] <= e < bp[k+1]
        kc = np.clip(k, 0, nseg - 1)
        s = (e - self.bp[kc]) / self.de[kc]
        i = np.clip(np.floor(s).astype(np.int64), 0, self.count[kc] - 2)
        f = s - i
        return k, kc, self.offset[kc] + i, f

    def __call__(self, eps):
        """Tension [N] at strain(s) ``eps`` [-]."""
        e = np.asarray(eps, dtype=float)
        k, kc, j, f = self._locate(e)
        inner = self.T[j] + f * (self.T[j + 1] - self.T[j])
        span = max(self.bp[0] - self.eps_slack, 1e-300)
        ramp = np.where(e > self.eps_slack, self.T[0] * (e - self.eps_slack) / span, 0.0)
        above = self.T[-1] + self.slope_end * (e - self.eps_end)
        return np.where(k < 0, ramp, np.where(k >= len(self.de), above, inner))

    def energy(self, eps):
        r"""Strain energy per unit reference length ``\int_{eps_slack}^{eps} T d eps`` [N]."""
        e = np.asarray(eps, dtype=float)
        k, kc, j, f = self._locate(e)
        d = self.de[kc]
        inner = self.U[j] + d * (self.T[j] * f + 0.5 * (self.T[j + 1] - self.T[j]) * f * f)
        span = max(self.bp[0] - self.eps_slack, 1e-300)
        er = np.clip(e - self.eps_slack, 0.0, None)
        ramp = 0.5 * self.T[0] * er * er / span
        dz = e - self.eps_end
        above = self.U[-1] + self.T[-1] * dz + 0.5 * self.slope_end * dz * dz
        return np.where(k < 0, ramp, np.where(k >= len(self.de), above, inner))

    def tangent(self, eps):
        """Slope of the table ``dT/deps`` [N] (piecewise constant)."""
        e = np.asarray(eps, dtype=float)
        k, kc, j, f = self._locate(e)
        inner = (self.T[j + 1] - self.T[j]) / self.de[kc]
        span = max(self.bp[0] - self.eps_slack, 1e-300)
        ramp = np.where(e > self.eps_slack, self.T[0] / span, 0.0)
        return np.where(k < 0, ramp, np.where(k >= len(self.de), self.slope_end, inner))

    def strain(self, T):
        """Inverse of the table: strain [-] at tension(s) ``T`` [N] (``T > 0``)."""
        T = np.asarray(T, dtype=float)
        grids = [self.bp[k] + self.de[k] * np.arange(self.count[k]) for k in range(len(self.de))]
        eg = np.concatenate([g if k == 0 else g[1:] for k, g in enumerate(grids)])
        Tg = np.concatenate([self.T[self.offset[k]:self.offset[k] + self.count[k]][(0 if k == 0 else 1):]
                             for k in range(len(self.de))])
        inner = np.interp(T, Tg, eg)
        ramp = (self.eps_slack + (self.bp[0] - self.eps_slack) * T / self.T[0]) if self.T[0] > 0 else 0.0 * T
        above = self.eps_end + (T - self.T[-1]) / self.slope_end
        return np.where(T < self.T[0], ramp, np.where(T > self.T[-1], above, inner))
