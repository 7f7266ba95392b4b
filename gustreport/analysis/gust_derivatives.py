"""The case's gust-input derivatives made dimensional (Eqs. 5, 13): Z_w', M_w', Y_v', N_v'
where ``derivatives.gust`` gives them. Shared by ``verify`` (the 2×2 solution, the
simulation) and the tuned discrete gust; the closed forms cannot use them."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from gustreport.case import Aircraft, Case, Derivatives, GustCoefficients
from gustreport.core import model

__all__ = ["GustDerivatives", "gust_derivatives_at", "gust_derivatives_of"]


@dataclass(frozen=True)
class GustDerivatives:
    """Gust derivatives of Eqs. (5), (13) where they differ from the motion derivatives.

    ``None`` means equal to the motion derivative (the paper's Eq. 9 assumption). Units:
    Z_w [1/s], M_w [1/(m s)], Y_v [1/s], N_v [1/(m s)].
    """

    Z_w: float | None = None
    M_w: float | None = None
    Y_v: float | None = None
    N_v: float | None = None

    @property
    def given(self) -> bool:
        return any(x is not None for x in (self.Z_w, self.M_w, self.Y_v, self.N_v))


def gust_derivatives_of(case: Case) -> GustDerivatives:
    """The case's ``derivatives.gust`` coefficients made dimensional (Eqs. 5, 13).

    Z_w' = −(qS/mU) C_Lα', M_w' = (qSc̄/I_yy U) C_mα', Y_v' = ρUS C_yβ'/2m,
    N_v' = ρUSb C_nβ'/2I_zz; a coefficient not given stays equal to the motion one.
    """
    g = case.derivatives.gust
    if g is None:
        return GustDerivatives()
    ac, fl = case.aircraft, case.flight
    return gust_derivatives_at(
        g, case.derivatives, q=fl.dynamic_pressure_pa, U=fl.speed_mps, rho=fl.density_kgm3,
        mass_kg=ac.mass_kg, aircraft=ac,
    )  # fmt: skip


def gust_derivatives_at(
    g: GustCoefficients,
    d: Derivatives,
    *,
    q: Any,
    U: Any,
    rho: Any,
    mass_kg: Any,
    aircraft: Aircraft,
) -> GustDerivatives:
    """:func:`gust_derivatives_of` at given flight values: floats, or arrays of one value
    per condition (an envelope's, whose ``d`` then holds arrays of the loadings'
    derivatives)."""
    ac = aircraft
    lon = model.longitudinal_derivatives(
        q, ac.wing_area_m2, ac.mean_chord_m, mass_kg, ac.pitch_inertia_kgm2, U,
        d.CL_alpha if g.CL_alpha is None else g.CL_alpha,
        d.Cm_alpha if g.Cm_alpha is None else g.Cm_alpha, d.Cm_alphadot, d.Cm_q,
    )  # fmt: skip
    lat = model.lateral_derivatives(
        rho, U, ac.wing_area_m2, ac.span_m, mass_kg, ac.yaw_inertia_kgm2,
        d.CY_beta if g.CY_beta is None else g.CY_beta,
        d.Cn_beta if g.Cn_beta is None else g.Cn_beta, d.Cn_r,
    )  # fmt: skip
    return GustDerivatives(
        None if g.CL_alpha is None else lon.Z_w,
        None if g.Cm_alpha is None else lon.M_w,
        None if g.CY_beta is None else lat.Y_v,
        None if g.Cn_beta is None else lat.N_v,
    )
