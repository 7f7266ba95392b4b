"""The front of the report as data: the design criteria and their paragraphs, the
summary of design values, the compliance matrix and the paper's Table 2.

Each is built from a list of builder functions, one per criterion, requirement or
Table 2 column, so that a new criterion (a tuned discrete gust of 25.341(a), a V-n
diagram) adds a column or a row by appending one function, without touching the
templates: ``CRITERIA``, ``REQUIREMENTS`` and ``TABLE2_COLUMNS``. A builder returns None
when its results are absent.

Texts here are the report's own formula strings (typeset by the ``sym`` filter: ``U_σ``
is U<sub>σ</sub>); numbers are SI until :class:`~gustreport.charts.units.Presentation`
formats them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from gustreport.analysis.results import Results
from gustreport.case import Case
from gustreport.charts.units import Presentation, fmt
from gustreport.render.inputs import exact_number

# --------------------------------------------------------------------------------------
# Paragraphs of the regulation bases
# --------------------------------------------------------------------------------------

PARAGRAPHS: dict[str, dict[str, str]] = {
    "far23": {
        "gust": "14 CFR 23.333(c)",
        "load_factor": "14 CFR 23.341(c)",
        "tail": "14 CFR 23.443(c)",
    },
    "far25-1965": {
        "gust": "FAR 25.333(c) (1965)",
        "load_factor": "FAR 25.341 (1965)",
        "tail": "FAR 25.351(b) (1965)",
    },
    "far25-appendix-g": {
        "design": "14 CFR 25 App. G (b)",
        "supplementary": "14 CFR 25 App. G (d)",
        "mission": "14 CFR 25 App. G (c)",
    },
    "far25-amdt-25-141": {"design": "14 CFR 25.341(b)"},
}
"""Short paragraph of each role of a regulation basis (the full citations are in the
results and the identification table)."""


def speed_point(name: str) -> str:
    """A speed point in the report's formula notation: ``'VC'`` → ``'V_C'`` (V<sub>C</sub>)."""
    return f"V_{name[1:]}" if len(name) > 1 and name[0] == "V" else name


def paragraph(basis: str, role: str) -> str:
    """The paragraph of ``role`` in ``basis``; the basis name where none is known."""
    return PARAGRAPHS.get(basis, {}).get(role, basis)


def continuous_paragraph(results: Results) -> str:
    d = results.design
    role = "supplementary" if d.envelope == "supplementary" else "design"
    return paragraph(d.basis, role)


# --------------------------------------------------------------------------------------
# Design criteria: the columns of the summary
# --------------------------------------------------------------------------------------

SUMMARY_QUANTITIES = (
    ("delta_n", "incremental normal load factor Δn", None),
    ("n_limit_pos", "limit load factor, positive (1 + Δn)", None),
    ("n_limit_neg", "limit load factor, negative (1 − Δn)", None),
    ("Y_vt", "vertical-tail side load Y_VT", "force"),
)
"""The rows of the summary: (key, name, kind of quantity; None: a load factor in g)."""


@dataclass(frozen=True)
class GustVelocity:
    """The gust velocity a criterion uses, with its airspeed reference (EAS or TAS)."""

    symbol: str  # "U_σ"
    value_mps: float
    reference: str  # "TAS" or "EAS"
    note: str = ""


@dataclass(frozen=True)
class Criterion:
    """One design criterion of the summary: a column of design values."""

    key: str
    title: str  # "continuous turbulence"
    method: str  # "Ā·U_σ, rms-based"
    paragraph: str  # "14 CFR 25 App. G (b)"
    section: str  # the section id that shows it
    values: dict[str, float | None]  # SUMMARY_QUANTITIES key -> SI value
    gust: GustVelocity | None = None
    tail_paragraph: str | None = None  # where the tail load has its own paragraph
    absent: dict[str, str] = field(default_factory=dict)  # key -> why there is no value


def _design_values(block: object) -> dict[str, float | None]:
    """Δn, the limit load factors and Y_VT of a results block (design, discrete and
    mission results name them alike)."""
    names = {"delta_n": "delta_n", "n_limit_pos": "n_limit_pos", "n_limit_neg": "n_limit_neg",
             "Y_vt": "Y_vt_N"}  # fmt: skip
    return {key: getattr(block, name) for key, name in names.items()}


def _shown(kind: str | None, value: float | None, units: Presentation) -> str:
    """A value of a summary table: in the report's units, or a load factor; — if absent."""
    if value is None:
        return "—"
    return units.number(kind, value) if kind else fmt(value)


def continuous_criterion(case: Case, results: Results) -> Criterion:
    d = results.design
    supplementary = " (supplementary envelope)" if d.envelope == "supplementary" else ""
    if "supplementary" in d.applicability and not supplementary:  # a Part 23 airplane
        supplementary = " (supplementary: not a Part 23 requirement)"
    return Criterion(
        key="continuous",
        title="continuous turbulence" + supplementary,
        method="Ā·U_σ (rms-based design level)",
        paragraph=continuous_paragraph(results),
        section="response",
        values=_design_values(d),
        gust=GustVelocity("U_σ", d.U_sigma_mps, "TAS"),
    )


def _not_required(results: Results) -> dict[str, str]:
    """The discrete values the category does not require at this speed point: why."""
    req = results.discrete.requirement
    if req is None:
        return {}
    out = {}
    if req.delta_n is not None and req.delta_n.required is False:
        out |= dict.fromkeys(("delta_n", "n_limit_pos", "n_limit_neg"), req.delta_n.status)
    if req.Y_vt is not None and req.Y_vt.required is False:
        out["Y_vt"] = req.Y_vt.status
    return out


def discrete_criterion(case: Case, results: Results) -> Criterion:
    d = results.discrete
    return Criterion(
        key="discrete",
        title="discrete gust (Pratt)",
        method="K_g, K_gt formulas (peak)",
        paragraph=paragraph(d.basis, "load_factor"),
        section="discrete",
        values=_design_values(d),
        gust=None if d.U_de_mps is None
        else GustVelocity("U_de", d.U_de_mps, "EAS", paragraph(d.basis, "gust")),
        tail_paragraph=paragraph(d.basis, "tail"),
        absent=_not_required(results),
    )  # fmt: skip


def mission_criterion(case: Case, results: Results) -> Criterion | None:
    m = results.mission
    if m is None:
        return None
    return Criterion(
        key="mission",
        title="mission analysis",
        method=f"exceeded {exact_number(m.rate_per_hour)} times per hour",
        paragraph=paragraph(results.design.basis, "mission"),
        section="mission",
        values=_design_values(m),
    )


def tuned_criterion(case: Case, results: Results) -> Criterion | None:
    t = results.tuned_gust
    if t is None:
        return None
    return Criterion(
        key="tuned",
        title="tuned discrete gust",
        method="1 − cos gusts, dynamic response (peak)",
        paragraph=TUNED_PARAGRAPH,
        section="discrete",
        values={
            "delta_n": t.delta_n,
            "n_limit_pos": t.n_limit_pos,
            "n_limit_neg": t.n_limit_neg,
            "Y_vt": t.Y_vt_N,
        },
        gust=GustVelocity("U_ref", t.U_ref_mps, "EAS", "14 CFR 25.341(a)(5)"),
    )


TUNED_PARAGRAPH = "14 CFR 25.341(a)"

CRITERIA: list[Callable[[Case, Results], Criterion | None]] = [
    continuous_criterion,
    discrete_criterion,
    tuned_criterion,
    mission_criterion,
]
"""The summary's columns, in order; append a builder to add a criterion."""


def criteria(case: Case, results: Results) -> list[Criterion]:
    return [c for make in CRITERIA if (c := make(case, results)) is not None]


def summary_rows(found: list[Criterion], units: Presentation) -> list[dict]:
    """One row per design quantity, one cell per criterion (formatted, with the unit); a
    value a criterion does not give says why ("not required for this category")."""
    rows = []
    for key, name, kind in SUMMARY_QUANTITIES:
        cells = [c.absent.get(key) or _shown(kind, c.values.get(key), units) for c in found]
        rows.append({"name": name, "unit": units.label(kind) if kind else "g", "cells": cells})
    return rows


def gust_rows(found: list[Criterion], units: Presentation) -> list[dict]:
    """The gust velocity of each criterion: one row per criterion, so that an equivalent
    airspeed (discrete gust) and a true airspeed (continuous turbulence) never share a
    row."""
    return [
        {
            "criterion": c.title,
            "symbol": c.gust.symbol,
            "value": units.number("gust_velocity", c.gust.value_mps),
            "unit": units.label("gust_velocity"),
            "reference": c.gust.reference,
            "paragraph": c.gust.note or c.paragraph,
        }
        for c in found
        if c.gust is not None
    ]


# --------------------------------------------------------------------------------------
# Compliance matrix
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Requirement:
    """One row of the compliance matrix: what a paragraph asks for, where the report
    shows it, the value, and whether it is shown."""

    requirement: str
    paragraph: str
    where: tuple[str, ...]  # section ids (and "fig:<name>" for figures)
    value: str
    status: str
    remarks: tuple[str, ...] = field(default_factory=tuple)


SHOWN = "shown"


def _limits(c: Criterion) -> str:
    return (
        f"n = {fmt(c.values['n_limit_pos'])} and {fmt(c.values['n_limit_neg'])} "
        f"(Δn = {fmt(c.values['delta_n'])})"
    )


def discrete_load_factor_requirement(
    case: Case, results: Results, units: Presentation
) -> Requirement:
    c = discrete_criterion(case, results)
    at = speed_point(case.flight.speed_point)
    if "delta_n" in c.absent:
        return Requirement(
            f"Gust load factors, discrete gust U_de at {at}",
            c.paragraph,
            ("summary", "discrete"),
            "—",
            c.absent["delta_n"],
        )
    gust = units.quantity("gust_velocity", results.discrete.U_de_mps)
    return Requirement(
        requirement=f"Gust load factors, discrete gust U_de at {at}",
        paragraph=c.paragraph,
        where=("summary", "discrete"),
        value=f"{_limits(c)}, U_de = {gust} EAS",
        status=SHOWN,
    )


def discrete_tail_requirement(case: Case, results: Results, units: Presentation) -> Requirement:
    d = results.discrete
    para = paragraph(d.basis, "tail")
    absent = _not_required(results).get("Y_vt")
    if absent is not None:
        at = speed_point(case.flight.speed_point)
        return Requirement(
            f"Vertical-tail gust load, discrete lateral gust at {at}", para, ("discrete",),
            "—", absent,
        )  # fmt: skip
    if d.Y_vt_N is None:
        return Requirement(
            "Vertical-tail gust load, discrete lateral gust",
            para,
            ("discrete",),
            "—",
            "not computed: the case has no aircraft.vertical_tail geometry",
        )
    remarks = []
    tail = case.aircraft.vertical_tail
    if tail is not None and tail.radius_of_gyration_assumed:
        remarks.append("yaw radius of gyration assumed, (I_zz/m)^½ (a warning)")
    if case.flight.speed_point != "VC":
        remarks.append(
            f"computed at {speed_point(case.flight.speed_point)}; the paragraph applies it at V_C"
        )
    return Requirement(
        "Vertical-tail gust load, discrete lateral gust",
        para,
        ("summary", "discrete"),
        f"Y_VT = {units.quantity('force', d.Y_vt_N)}",
        SHOWN,
        tuple(remarks),
    )


SUPPLEMENTARY_STATUS = "shown, supplementary: not a requirement of the case's basis"
"""The status of a Part 25 continuous-turbulence row in a Part 23 report (App. G, 25.341(b)
are not Part 23 requirements; the values are shown beside the discrete gust)."""


def _continuous_status(results: Results) -> str:
    """Shown; for a Part 23 airplane, shown as supplementary (results.design.applicability)."""
    return SUPPLEMENTARY_STATUS if is_supplementary(results) else SHOWN


def is_supplementary(results: Results) -> bool:
    """Whether the continuous-turbulence values are supplementary to the case's basis."""
    return results.design.applicability.startswith("supplementary")


def continuous_load_factor_requirement(
    case: Case, results: Results, units: Presentation
) -> Requirement:
    c = continuous_criterion(case, results)
    gust = units.quantity("gust_velocity", results.design.U_sigma_mps)
    return Requirement(
        "Continuous turbulence, design envelope: load factors",
        c.paragraph,
        ("summary", "response"),
        f"{_limits(c)}, U_σ = {gust} TAS",
        _continuous_status(results),
    )


def continuous_tail_requirement(case: Case, results: Results, units: Presentation) -> Requirement:
    return Requirement(
        "Continuous turbulence, design envelope: vertical-tail load",
        continuous_paragraph(results),
        ("summary", "response"),
        f"Y_VT = {units.quantity('force', results.design.Y_vt_N)}",
        _continuous_status(results),
    )


def mission_requirement(case: Case, results: Results, units: Presentation) -> Requirement | None:
    if results.design.basis != "far25-appendix-g":
        return None  # 25.341(b) has no mission analysis
    para = paragraph("far25-appendix-g", "mission")
    m = results.mission
    if m is None:
        return Requirement(
            "Continuous turbulence, mission analysis",
            para,
            ("summary",),
            "—",
            "not computed: the case has no mission block",
        )
    c = mission_criterion(case, results)
    assert c is not None
    return Requirement(
        "Continuous turbulence, mission analysis",
        para,
        ("summary", "mission"),
        f"{_limits(c)}; Y_VT = {units.quantity('force', m.Y_vt_N)}",
        _continuous_status(results),
        ("P_1, b_1, P_2, b_2 are the case's input (the regulation's Figs. 1 and 2), not checked",),
    )


def tuned_requirement(case: Case, results: Results, units: Presentation) -> Requirement | None:
    t = results.tuned_gust
    if t is None:
        if case.aircraft.category not in ("transport", None):
            return None  # a Part 23 airplane: 25.341(a) is not its requirement
        return Requirement(
            "Tuned discrete gusts, dynamic response (vertical and lateral)",
            TUNED_PARAGRAPH,
            ("summary",),
            "—",
            "not computed: not requested (regulation.tuned_gust)",
        )
    c = tuned_criterion(case, results)
    assert c is not None
    return Requirement(
        "Tuned discrete gusts, dynamic response (vertical and lateral)",
        TUNED_PARAGRAPH,
        ("summary", "discrete"),
        f"{_limits(c)}; Y_VT = {units.quantity('force', t.Y_vt_N)}",
        SHOWN,
        (t.applicability,) if t.applicability else (),
    )


def envelope_requirement(case: Case, results: Results, units: Presentation) -> Requirement | None:
    if case.envelope is None:
        return None
    return Requirement(
        "Critical condition over the flight envelope",
        "the case's envelope block",
        ("envelope",),
        f"{case.envelope.size} conditions evaluated",
        SHOWN,
    )


REQUIREMENTS: list[Callable[[Case, Results, Presentation], Requirement | None]] = [
    discrete_load_factor_requirement,
    discrete_tail_requirement,
    continuous_load_factor_requirement,
    continuous_tail_requirement,
    tuned_requirement,
    mission_requirement,
    envelope_requirement,
]
"""The compliance matrix's rows, in order; append a builder to add a requirement."""


def compliance_matrix(case: Case, results: Results, units: Presentation) -> list[Requirement]:
    return [r for make in REQUIREMENTS if (r := make(case, results, units)) is not None]


# --------------------------------------------------------------------------------------
# The paper's Table 2: spectral beside discrete factors
# --------------------------------------------------------------------------------------

TABLE2_ITEMS = (
    ("K", "normal load factor: alleviation factor", None),
    ("mu", "normal load factor: mass ratio", None),
    ("delta_n", "normal load factor: Δn [g]", None),
    ("K_vt", "vertical tail: alleviation factor", None),
    ("mu_vt", "vertical tail: mass ratio", None),
    ("Y_vt", "vertical tail: Y_VT", "force"),
)
"""The rows of Table 2: (key, name, kind of quantity; None: a number)."""


@dataclass(frozen=True)
class Table2Column:
    """One column of Table 2: its title, paragraph, and a (value, formula) per item."""

    title: str
    paragraph: str
    cells: dict[str, tuple[float | None, str]]


def spectral_column(case: Case, results: Results) -> Table2Column:
    lo, la, c = results.longitudinal, results.lateral, results.design
    return Table2Column(
        "spectral (continuous turbulence)",
        continuous_paragraph(results),
        {
            "K": (lo.K_phi, "K_Φ = (R_β4 + e_n R_β2)^½"),
            "delta_n": (c.delta_n, "(ρUSC_Lα/2W) K_Φ U_σ"),
            "K_vt": (la.K_vt, "K_VT = (R_β4 + C_2² R_β2)^½"),
            "Y_vt": (c.Y_vt_N, "(qS(C_yβ)_VT/U) K_VT U_σ"),
        },
    )


def discrete_column(case: Case, results: Results) -> Table2Column:
    d = results.discrete
    return Table2Column(
        "discrete gust (Pratt)",
        paragraph(d.basis, "load_factor"),
        {
            "K": (d.K_g, "K_g = 0.88 μ_g/(5.3 + μ_g)"),
            "mu": (d.mu_g, "μ_g = 2(W/S)/(ρ c̄ C_Lα g)"),
            "delta_n": (d.delta_n, "ρ_0 U_de V_e C_Lα K_g/(2 W/S)"),
            "K_vt": (d.K_gt, "K_gt = 0.88 μ_gt/(5.3 + μ_gt)"),
            "mu_vt": (d.mu_gt, "μ_gt = 2W/(ρ c̄_t g a_t S_t) (K/l_t)²"),
            "Y_vt": (d.Y_vt_N, "ρ_0 U_de V_e a_t S_t K_gt/2"),
        },
    )


def tuned_column(case: Case, results: Results) -> Table2Column | None:
    """The tuned discrete gust of 25.341(a): its K is the peak over the sharp-edge value of
    U_ds at the critical H."""
    t = results.tuned_gust
    if t is None:
        return None
    return Table2Column(
        "tuned discrete gust",
        TUNED_PARAGRAPH,
        {
            "K": (t.longitudinal.K_equivalent, "Δn_max/(ρ_0 U_ds V_e S C_Lα/2W)"),
            "delta_n": (t.delta_n, "max over H of the peak |Δn(t)|"),
            "K_vt": (t.lateral.K_equivalent, "Y_VT,max/(ρ_0 U_ds V_e S |C_yβ,VT|/2)"),
            "Y_vt": (t.Y_vt_N, "max over H of the peak |Y_VT(t)|"),
        },
    )


TABLE2_COLUMNS: list[Callable[[Case, Results], Table2Column | None]] = [
    spectral_column,
    discrete_column,
    tuned_column,
]
"""Table 2's columns, in order; append a builder to add one (a tuned discrete gust)."""


def table2(case: Case, results: Results, units: Presentation) -> dict:
    """Columns and rows of Table 2, each cell a formatted value and its formula."""
    columns = [c for make in TABLE2_COLUMNS if (c := make(case, results)) is not None]
    rows = []
    for key, name, kind in TABLE2_ITEMS:
        cells = []
        absent = _not_required(results)
        for col in columns:
            value, formula = col.cells.get(key, (None, ""))
            shown = _shown(kind, value, units)
            if value is None and col.title.startswith("discrete") and key in absent:
                shown = absent[key]
            cells.append({"value": shown, "formula": formula})
        label = f"{name} [{units.label(kind)}]" if kind else name
        rows.append({"name": label, "cells": cells})
    return {"columns": columns, "rows": rows}
