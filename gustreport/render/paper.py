"""The source paper in the report: its bibliography, and the comparison with its sample
calculation, which only the report of the paper's own airplane carries.

Whether a case is the paper's sample is said explicitly by the case
(``report.paper_sample: true``), never guessed from its id; the section then also checks
the case's inputs against the paper's Table 1 and says where they differ.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from gustreport.analysis.results import Results
from gustreport.case import Case
from gustreport.charts.units import fmt
from gustreport.core.constants import FT, G0

# --------------------------------------------------------------------------------------
# References
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Reference:
    """One entry of the report's reference list, and when it applies."""

    key: str
    text: str
    applies: Callable[[Case, Results], bool] = lambda case, results: True


def _uses(basis: str) -> Callable[[Case, Results], bool]:
    return lambda case, results: basis in (results.discrete.basis, results.design.basis)


REFERENCES: tuple[Reference, ...] = (
    Reference(
        "paper",
        "“A Simplified Method of Estimating the Response of Light Aircraft to Continuous "
        "Atmospheric Turbulence,” Journal of Aircraft, Vol. 7, No. 5, Sept.–Oct. 1970 "
        "(the source of the method: Eqs. 1-23, Figs. 1-3, Tables 1-2). The project's copy "
        "of the paper is a text scan that carries neither the authors' names nor the page "
        "numbers; the issue is that of the synoptic printed on its last page (Liebeck, "
        "R. H. and Ormsbee, A. I., “Optimization of Airfoils for Maximum Lift,” Journal of "
        "Aircraft, Vol. 7, No. 5, pp. 409-415).",
    ),
    Reference(
        "pratt-walker",
        "Pratt, K. G. and Walker, W. G., “A Revised Gust-Load Formula and a Re-evaluation "
        "of V-G Data Taken on Civil Transport Airplanes From 1933 to 1950,” NACA "
        "Report 1206, National Advisory Committee for Aeronautics, 1954 (the K_g formula).",
    ),
    Reference(
        "pratt",
        "Pratt, K. G., “A Revised Formula for the Calculation of Gust Loads,” NACA "
        "TN 2964, National Advisory Committee for Aeronautics, 1953.",
    ),
    Reference(
        "houbolt",
        "Houbolt, J. C., Steiner, R. and Pratt, K. G., “Dynamic Response of Airplanes to "
        "Atmospheric Turbulence Including Flight Data on Input and Response,” NASA "
        "TR R-199, National Aeronautics and Space Administration, 1964 (Ā and N0).",
    ),
    Reference(
        "hoblit",
        "Hoblit, F. M. et al., “Development of a Power-Spectral Gust Design Procedure for "
        "Civil Aircraft,” FAA ADS-53, Federal Aviation Agency, Jan. 1966.",
    ),
    Reference(
        "far25-1965",
        "“Airworthiness Standards—Transport Category Airplanes,” Federal Aviation "
        "Regulations, Part 25, Federal Aviation Agency, Feb. 1965: 25.333(c), 25.341, "
        "25.351(b) (the discrete-gust basis far25-1965).",
        _uses("far25-1965"),
    ),
    Reference(
        "far23",
        "14 CFR Part 23, Airworthiness Standards: Normal, Utility, Acrobatic, and Commuter "
        "Category Airplanes, 23.333(c), 23.341(c) and 23.443, text before the 2017 rewrite "
        "(Amdt. 23-7 as amended through Amdt. 23-48, 1996) (the discrete-gust basis far23).",
        _uses("far23"),
    ),
    Reference(
        "appendix-g",
        "14 CFR Part 25, Appendix G, Continuous Gust Design Criteria, paragraphs (b), (c) "
        "and (d), 14 CFR 1-1-14 edition, pp. 599-600; removed by Amdt. 25-141, 79 FR 73467, "
        "Dec. 11, 2014 (the continuous-turbulence basis far25-appendix-g).",
        _uses("far25-appendix-g"),
    ),
    Reference(
        "amdt-25-141",
        "14 CFR 25.341(b), Continuous turbulence design criteria, as amended by "
        "Amdt. 25-141, 79 FR 73467, Dec. 11, 2014, correction 80 FR 2211 (FR Doc. "
        "2015-01205), effective Feb. 2015 (the continuous-turbulence basis "
        "far25-amdt-25-141).",
        _uses("far25-amdt-25-141"),
    ),
    Reference(
        "okabe-ito",
        "Okabe, M. and Ito, K., “Color Universal Design (CUD): How to Make Figures and "
        "Presentations That Are Friendly to Colorblind People,” J*FLY, 2008 (the palette of "
        "the charts).",
    ),
)


def references(case: Case, results: Results) -> list[Reference]:
    """The references of this report (regulation texts only for the bases it uses)."""
    return [r for r in REFERENCES if r.applies(case, results)]


# --------------------------------------------------------------------------------------
# The paper's sample calculation (Table 1 airplane)
# --------------------------------------------------------------------------------------

TABLE_1 = (
    ("flight.speed", "U", 244.0, "m/s", lambda c: c.flight.speed_mps),
    ("flight.density", "ρ", 0.675, "kg/m³", lambda c: c.flight.density_kgm3),
    ("aircraft.mass", "m", 7880.0, "kg", lambda c: c.aircraft.mass_kg),
    ("aircraft.pitch_inertia", "I_yy", 39600.0, "kg·m²", lambda c: c.aircraft.pitch_inertia_kgm2),
    ("aircraft.yaw_inertia", "I_zz", 69800.0, "kg·m²", lambda c: c.aircraft.yaw_inertia_kgm2),
    ("aircraft.wing_area", "S", 31.8, "m²", lambda c: c.aircraft.wing_area_m2),
    ("aircraft.mean_chord", "c̄", 2.6, "m", lambda c: c.aircraft.mean_chord_m),
    ("aircraft.span", "b", 13.6, "m", lambda c: c.aircraft.span_m),
    ("derivatives.CL_alpha", "C_Lα", 5.17, "", lambda c: c.derivatives.CL_alpha),
    ("derivatives.Cm_alpha", "C_mα", -1.03, "", lambda c: c.derivatives.Cm_alpha),
    ("derivatives.Cm_alphadot", "C_mα̇", -3.2, "", lambda c: c.derivatives.Cm_alphadot),
    ("derivatives.Cm_q", "C_mq", -6.8, "", lambda c: c.derivatives.Cm_q),
    ("derivatives.CY_beta", "C_yβ", -0.7918, "", lambda c: c.derivatives.CY_beta),
    ("derivatives.Cn_beta", "C_nβ", 0.11699, "", lambda c: c.derivatives.Cn_beta),
    ("derivatives.Cn_r", "C_nr", -0.14049, "", lambda c: c.derivatives.Cn_r),
    ("derivatives.vertical_tail.CY_beta", "(C_yβ)_VT", -0.50539, "",
     lambda c: c.derivatives.CY_beta_vt),
    ("derivatives.vertical_tail.CY_r", "(C_yr)_VT", 0.418, "", lambda c: c.derivatives.CY_r_vt),
    ("turbulence.scale", "L", 764.0, "m", lambda c: c.turbulence.scale_m),
    ("turbulence.attenuation.vertical", "a (vertical)", 0.8, "",
     lambda c: c.turbulence.attenuation_vertical),
    ("turbulence.attenuation.lateral", "a (lateral)", 0.8, "",
     lambda c: c.turbulence.attenuation_lateral),
)  # fmt: skip
"""The paper's Table 1, untangled (docs/method.md): key, symbol, value, SI unit, and the
case's value."""

PUBLISHED = (
    ("k0, longitudinal", "0.035", lambda r: r.longitudinal.k0),
    ("ζ, longitudinal", "0.29", lambda r: r.longitudinal.zeta),
    ("γ, longitudinal", "2.25", lambda r: r.longitudinal.gamma),
    ("s k0, longitudinal", "20.8", lambda r: r.longitudinal.sk0),
    ("R_β2, longitudinal", "0.155", lambda r: r.longitudinal.response_integrals.R2),
    ("R_β4, longitudinal", "0.185", lambda r: r.longitudinal.response_integrals.R4),
    ("R_β6, longitudinal (to β_max)", "1.0", lambda r: r.longitudinal.response_integrals.R6),
    ("Ā_n [g/(m/s)]", "0.079", lambda r: r.longitudinal.A_bar_g_per_mps),
    ("N0_n [1/s]", "2.4", lambda r: r.longitudinal.N0_per_s),
    ("k0, lateral", "0.02", lambda r: r.lateral.k0),
    ("ζ, lateral", "0.098", lambda r: r.lateral.zeta),
    ("γ, lateral", "2.83", lambda r: r.lateral.gamma),
    ("s k0, lateral", "12.0", lambda r: r.lateral.sk0),
    ("R_β2, lateral", "0.78", lambda r: r.lateral.response_integrals.R2),
    ("R_β4, lateral", "0.82", lambda r: r.lateral.response_integrals.R4),
    ("R_β6, lateral (to β_max)", "2.4", lambda r: r.lateral.response_integrals.R6),
    ("C_2", "−0.0395", lambda r: r.lateral.C2),
    ("Ā_yVT [N/(m/s)]", "“369 N/m/sec”", lambda r: r.lateral.A_bar_N_per_mps),
    ("N0_VT [1/s]", "1.04", lambda r: r.lateral.N0_per_s),
)
"""The paper's published sample results as printed, and the computed counterpart."""

TABLE_1_TOLERANCE = 1e-6


def paper_sample(case: Case, results: Results) -> dict | None:
    """The sample section's rows and remarks, or None when the case does not declare
    itself the paper's sample (``report.paper_sample``). Values here are SI, as the paper
    prints them."""
    if not case.report.paper_sample:
        return None
    differs = [
        {"key": key, "symbol": symbol, "paper": fmt(value, 5), "case": fmt(get(case), 5),
         "unit": unit}
        for key, symbol, value, unit, get in TABLE_1
        if abs(get(case) - value) > TABLE_1_TOLERANCE * max(abs(value), 1.0)
    ]  # fmt: skip
    rows = [{"name": name, "paper": printed, "computed": fmt(get(results))}
            for name, printed, get in PUBLISHED]  # fmt: skip
    A = results.lateral.A_bar_N_per_mps
    remarks = [
        f"Table 1 gives W = 26000 N, which does not fit m = 7880 kg (W = m g_0 = "
        f"{7880.0 * G0:.0f} N); the mass is used.",
        f"The paper's Ā_yVT = “369 N/m/sec” is the tail load per ft/s of gust velocity: "
        f"{fmt(A)} N/(m/s) × 0.3048 = {fmt(A * FT)} N/(ft/s), a slip of the paper's metric "
        f"conversion, not of the method.",
        "Table 1 gives no vertical-tail area, chord or lift-curve slope; the discrete tail "
        "load uses the case's (assumed) values, so it has no counterpart in the paper.",
        "The differences in the other values come from the paper's reading of its charts "
        "and its rounding; R_β6 and N0 depend on the truncation β_max, which the paper "
        "chose where R_β4 “ceased to increase appreciably”.",
    ]
    return {"table_1_differs": differs, "rows": rows, "remarks": remarks}
