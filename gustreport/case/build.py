"""From a parsed case mapping to the public :class:`~gustreport.case.model.Case`:
cross-field rules (mass or weight, density or altitude, regulation data), the standard
atmosphere, notices about the inputs, and the table of inputs as given and in SI.

Rules (CONTRACT.md, schema ``gustreport/case/v1``): every dimensional value is a string
with its unit; unknown keys are errors with a "did you mean"; a key given twice is an
error; exactly one of mass/weight; at least one of density/altitude; every error names
the file, the key path, the value and what was expected.
"""

from __future__ import annotations

import hashlib
import itertools
import math
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import pydantic

from gustreport import regulations
from gustreport.case import plausibility
from gustreport.case.atmosphere import isa_density, isa_pressure_altitude
from gustreport.case.messages import validation_error
from gustreport.case.model import (
    Aircraft,
    Case,
    Derivatives,
    DesignWeights,
    DocumentControl,
    Envelope,
    EnvelopeSpeed,
    Flight,
    FlightEnvelope,
    GustCoefficients,
    InputValue,
    Loading,
    Mission,
    MissionSegment,
    Regulation,
    ReportSettings,
    RevisionEntry,
    Signatory,
    Turbulence,
    VerticalTail,
)
from gustreport.case.schema import (
    ID_REGEX,
    SCHEMA,
    CaseFile,
    _Aircraft,
    _Derivatives,
    _Document,
    _Envelope,
    _Flight,
    _FlightEnvelope,
    _Mission,
    _Report,
    _Signatory,
    si_unit_of,
)
from gustreport.case.yaml_strict import read_yaml_document
from gustreport.core.constants import FT, G0, RHO0
from gustreport.errors import CaseError

ID_PATTERN = re.compile(ID_REGEX)

MIN_SENSIBLE_BETA_MAX = 3.0
"""Below this truncation of R_6 (in β = ω/ω0) the report warns that N0 means little."""

Z_MO_LIMIT_FT = 250_000.0
"""F_gz = 1 − Z_mo/250 000 ft (25.341(b)): Z_mo must stay below it."""

DENSITY_MISMATCH = 0.10
"""Relative difference between given density and ISA density that earns a report note."""


def load_case(path: str | Path) -> Case:
    """Read, validate and convert a case file to SI.

    Raises
    ------
    CaseError
        With the file, the key path, the value and what was expected.
    """
    path = Path(path)
    doc, data = read_yaml_document(path)
    try:
        return build_case(doc, data, str(path))
    except CaseError as exc:
        raise exc.with_file(str(path)) from None


def build_case(doc: Mapping[str, Any], data: bytes, source: str) -> Case:
    """Validate a parsed case mapping (``data`` are the file bytes, for the sha256)."""
    _check_header(doc)
    try:
        raw = CaseFile.model_validate(doc)
    except pydantic.ValidationError as exc:
        raise validation_error(exc) from None
    unusual = plausibility.check(_nondimensional_inputs(raw))
    aircraft = _aircraft(raw.aircraft)
    flight, flight_warnings = _flight(raw.flight)
    derivatives = _derivatives(raw.derivatives)
    t = raw.turbulence
    turbulence = Turbulence(
        t.scale, t.attenuation.vertical, t.attenuation.lateral, t.beta_max, t.spectrum
    )
    regulation, reg_warnings, reg_notices = _regulation(raw, aircraft, flight)
    messages = _messages(raw, aircraft, derivatives, regulation, (*unusual, *flight_warnings))
    inputs = _inputs(doc, raw)
    return Case(
        id=raw.id,
        title=raw.title,
        notes=raw.notes,
        source=source,
        sha256=hashlib.sha256(data).hexdigest(),
        aircraft=aircraft,
        derivatives=derivatives,
        flight=flight,
        turbulence=turbulence,
        regulation=regulation,
        mission=_mission(raw.mission),
        envelope=_envelope(raw.envelope),
        inputs=inputs,
        warnings=(*messages["warnings"], *reg_warnings),
        notices=(*reg_notices, *messages["notices"]),
        flight_envelope=_flight_envelope(raw.flight_envelope, aircraft),
        document=_document(raw.document),
        report=_report_settings(raw.report, inputs),
    )


def _nondimensional_inputs(raw: CaseFile) -> dict[str, float]:
    """Every derivative and lift slope of the case by its key, for the plausibility rules
    (the motion and gust derivatives, the envelope's loadings, the fin's lift slope)."""
    d = raw.derivatives
    values = {
        f"derivatives.{name}": value
        for name, value in d.model_dump(exclude={"vertical_tail", "gust"}).items()
    }
    values |= {f"derivatives.vertical_tail.{k}": v for k, v in d.vertical_tail.model_dump().items()}
    if d.gust is not None:
        values |= {
            f"derivatives.gust.{k}": v for k, v in d.gust.model_dump(exclude_none=True).items()
        }
    if raw.aircraft.vertical_tail is not None:
        values["aircraft.vertical_tail.lift_curve_slope"] = (
            raw.aircraft.vertical_tail.lift_curve_slope
        )
    for i, loading in enumerate((raw.envelope.loadings or ()) if raw.envelope else ()):
        values |= {
            f"envelope.loadings.{i}.{k}": v
            for k, v in loading.model_dump(exclude={"name"}, exclude_none=True).items()
        }
    return values


def _derivatives(d: _Derivatives) -> Derivatives:
    return Derivatives(
        d.CL_alpha, d.Cm_alpha, d.Cm_alphadot, d.Cm_q, d.CY_beta, d.Cn_beta, d.Cn_r,
        d.vertical_tail.CY_beta, d.vertical_tail.CY_r,
        None if d.gust is None else GustCoefficients(**d.gust.model_dump()),
    )  # fmt: skip


def _messages(
    raw: CaseFile,
    aircraft: Aircraft,
    derivatives: Derivatives,
    regulation: Regulation,
    flight_warnings: tuple[str, ...],
) -> dict[str, tuple[str, ...]]:
    """What the results, the console and the report must say about the inputs:
    ``warnings`` (an assumption made, or a value that is probably a mistake: ``--strict``
    refuses the case) and ``notices`` (informative facts)."""
    warnings: list[str] = list(flight_warnings)
    notices: list[str] = []
    beta_max = raw.turbulence.beta_max
    if beta_max is not None and beta_max < MIN_SENSIBLE_BETA_MAX:
        warnings.append(
            f"turbulence.beta_max = {beta_max:g} truncates R_6 at or below the resonance "
            f"(β = 1): N0 then says little about the response"
        )
    if aircraft.category is None:
        warnings.append(
            "aircraft.category not given: every gust of the regulation bases is applied at "
            "every speed point (e.g. the 66 fps V_B gust of far23, which 14 CFR "
            "23.333(c)(1)(iii) requires of commuter category airplanes only); give normal, "
            "utility, acrobatic, commuter or transport"
        )
    if aircraft.vertical_tail and aircraft.vertical_tail.radius_of_gyration_assumed:
        warnings.append(
            "aircraft.vertical_tail.yaw_radius_of_gyration not given: sqrt(I_zz/m) used"
        )
    if aircraft.vertical_tail is None:
        notices.append("aircraft.vertical_tail not given: no discrete tail load")
    if derivatives.gust is not None:
        notices.append(
            "derivatives.gust given: the closed forms (Eqs. 9-23) assume gust derivatives "
            "equal to the motion derivatives and do not use them; `gustreport verify` "
            "solves the equations of motion with them"
        )
    return {"warnings": tuple(warnings), "notices": tuple(notices)}


def _check_header(doc: Mapping[str, Any]) -> None:
    schema = doc.get("schema")
    if schema != SCHEMA:
        raise CaseError(
            "missing or unknown schema" if schema is not None else "missing key",
            key="schema",
            value=schema,
            expected=f"'{SCHEMA}'",
        )
    case_id = doc.get("id")
    if not isinstance(case_id, str) or not ID_PATTERN.fullmatch(case_id):
        raise CaseError(
            "not a safe case id (it names the output folder)",
            key="id",
            value=case_id,
            expected="lower-case letters, digits, '.', '_' or '-', starting with a letter "
            "or digit, at most 64 characters",
        )


def _aircraft(a: _Aircraft) -> Aircraft:
    if (a.mass is None) == (a.weight is None):
        raise CaseError(
            "give exactly one of mass and weight"
            + (" (both given)" if a.mass is not None else " (neither given)"),
            key="aircraft.mass",
            expected="either 'mass: 7880 kg' or 'weight: 77300 N'",
        )
    mass = a.mass if a.mass is not None else a.weight / G0  # type: ignore[operator]
    tail = None
    if a.vertical_tail is not None:
        vt = a.vertical_tail
        k = vt.yaw_radius_of_gyration
        tail = VerticalTail(
            vt.area,
            vt.lift_curve_slope,
            vt.mean_chord,
            vt.arm,
            k if k is not None else math.sqrt(a.yaw_inertia / mass),
            k is None,
        )
    return Aircraft(
        mass, a.wing_area, a.mean_chord, a.span, a.pitch_inertia, a.yaw_inertia, tail,
        a.category, _design_weights(a),
    )  # fmt: skip


def _design_weights(a: _Aircraft) -> DesignWeights | None:
    w = a.design_weights
    if w is None:
        return None
    for name in ("maximum_landing", "maximum_zero_fuel"):
        if getattr(w, name) is not None and getattr(w, name) > w.maximum_takeoff * (1 + 1e-12):
            raise CaseError(
                f"the {name.replace('_', ' ')} weight exceeds the maximum take-off weight "
                "(R1 = MLW/MTOW and R2 = MZFW/MTOW of 25.341(a)(6) must be at most 1)",
                key=f"aircraft.design_weights.{name}",
                value=f"{getattr(w, name):.6g} N",
                expected=f"at most maximum_takeoff ({w.maximum_takeoff:.6g} N)",
            )

    def mass(x: float | None) -> float | None:
        return None if x is None else x / G0

    return DesignWeights(w.maximum_takeoff / G0, mass(w.maximum_landing), mass(w.maximum_zero_fuel))


def _flight(f: _Flight) -> tuple[Flight, tuple[str, ...]]:
    warnings: list[str] = []
    if f.density is None and f.altitude is None:
        raise CaseError(
            "give density or altitude (or both)",
            key="flight.density",
            expected="'density: 0.675 kg/m^3' or 'altitude: 20000 ft' (ISA)",
        )
    if f.altitude is not None:
        isa = isa_density(f.altitude, key="flight.altitude")
        altitude, altitude_source = f.altitude, "given"
    if f.density is None:
        density, density_source = isa, "ISA"
    else:
        density, density_source = f.density, "given"
        if f.altitude is None:
            altitude = isa_pressure_altitude(density, key="flight.density")
            altitude_source = "ISA altitude of the given density"
            warnings.append(
                f"flight.altitude not given: the regulation tables use the ISA altitude "
                f"of the given density, {altitude:.0f} m ({altitude / FT:.0f} ft)"
            )
        elif abs(density / isa - 1) > DENSITY_MISMATCH:
            warnings.append(
                f"flight.density {density:.4g} kg/m^3 differs from ISA at "
                f"{altitude:.0f} m ({isa:.4g} kg/m^3) by {100 * (density / isa - 1):+.1f}%: "
                f"the given density is used"
            )
    flight = Flight(
        f.speed, density, altitude, f.speed_point, density_source, altitude_source,
        f.max_operating_altitude,
    )  # fmt: skip
    try:
        finite = math.isfinite(flight.dynamic_pressure_pa)
    except OverflowError:  # float ** 2 raises instead of giving inf
        finite = False
    if not finite:
        raise CaseError(
            "the dynamic pressure ½ρU² overflows",
            key="flight.speed",
            value=f"{f.speed:.4g} m/s",
            expected="an airspeed of a real airplane",
        )
    return flight, tuple(warnings)


def _regulation(
    raw: CaseFile, aircraft: Aircraft, flight: Flight
) -> tuple[Regulation, list[str], list[str]]:
    """The bases (those not given chosen by the category, with a notice naming them) and
    the flight profile alleviation data, from whichever keys give them."""
    r = raw.regulation
    given = r.model_fields_set  # the keys written in the case file
    notices: list[str] = []
    bases = {"discrete": r.discrete, "continuous": r.continuous}
    chosen = []
    rules = (
        None if aircraft.category is None else regulations.load_category_rules(aircraft.category)
    )
    for role in ("discrete", "continuous"):
        if role in given:
            continue
        chosen.append(role)
        if rules is not None:
            bases[role] = getattr(rules, f"default_{role}")
            why = f"the default for the {rules.name} category (14 CFR Part {rules.part})"
        else:
            why = "the default when aircraft.category is not given"
        notices.append(f"regulation.{role} not given: {bases[role]} used, {why}")
    if r.supplementary_envelope and bases["continuous"] != "far25-appendix-g":
        raise CaseError(
            "a supplementary design envelope exists only in FAR 25 Appendix G (d)",
            key="regulation.supplementary_envelope",
            value=True,
            expected="false, or continuous: far25-appendix-g",
        )
    uses = bases["continuous"] == "far25-amdt-25-141" or r.tuned_gust is not None
    profile, source, warnings = _flight_profile(raw, aircraft, flight, uses)
    if uses and profile is None:
        users = [n for n in (bases["continuous"], r.tuned_gust) if n in _F_G_BASES]
        raise CaseError(
            f"{' and '.join(users)} needs the flight profile alleviation factor F_g",
            key="regulation.flight_profile",
            value=None,
            expected="F_g, or R1, R2 and Z_mo (regulation.flight_profile); or "
            "aircraft.design_weights or regulation.flight_profile_alleviation, with "
            "flight.max_operating_altitude (25.341(a)(6))",
        )
    serves_vn = source == "aircraft.design_weights" and raw.flight_envelope is not None
    if not uses and source and not serves_vn:
        warnings.append(
            f"{source} given but not used: {bases['continuous']} has no flight profile "
            f"alleviation factor and regulation.tuned_gust is not set"
        )
    R1, R2, Z_mo, F_g = profile if profile is not None else (None, None, None, None)
    if profile is not None and uses and flight.altitude_m > Z_mo:
        warnings.append(
            f"flight.altitude {flight.altitude_m:.0f} m is above the maximum operating "
            f"altitude Z_mo = {Z_mo:.0f} m ({Z_mo / FT:.0f} ft): F_g = 1 there"
        )
    regulation = Regulation(
        bases["discrete"], bases["continuous"], r.supplementary_envelope, R1, R2, Z_mo, F_g,
        r.tuned_gust, tuple(chosen), source if uses else "",
    )  # fmt: skip
    return regulation, warnings, notices


_F_G_BASES = ("far25-amdt-25-141", "far25-341a")


def _flight_profile(
    raw: CaseFile, aircraft: Aircraft, flight: Flight, used: bool
) -> tuple[tuple[float | None, float | None, float, float | None] | None, str, list[str]]:
    """(R1, R2, Z_mo, sea-level F_g) of 25.341(a)(6) and the keys they come from.

    Each quantity may be given in one place only: R1 and R2 in regulation.flight_profile or
    as aircraft.design_weights; the sea-level F_g in regulation.flight_profile or as
    regulation.flight_profile_alleviation; Z_mo in regulation.flight_profile or as
    flight.max_operating_altitude. Z_mo is required with either: 25.341(a)(6) has F_g rise
    linearly to 1.0 at Z_mo, and a sea-level value used at every altitude would be
    unconservative above sea level. Data that no basis uses are only named (``used``
    False: the caller warns).
    """
    # One function on purpose: the checks depend on each other in this order (a value
    # given twice, F_g given both ways, Z_mo required once F_g is used) over the same key
    # lists; split, those lists would be passed from piece to piece.
    fp = raw.regulation.flight_profile
    fp_R = fp is not None and (fp.R1 is not None or fp.R2 is not None)
    weights = aircraft.design_weights
    F_g_keys = [k for k, v in (
        ("regulation.flight_profile.F_g", None if fp is None else fp.F_g),
        ("regulation.flight_profile_alleviation", raw.regulation.flight_profile_alleviation),
    ) if v is not None]  # fmt: skip
    ratios = weights is not None and (
        weights.maximum_landing_kg is not None or weights.maximum_zero_fuel_kg is not None
    )
    R_keys = [k for k, v in (
        ("regulation.flight_profile.R1, R2", fp_R),
        ("aircraft.design_weights", ratios),
    ) if v]  # fmt: skip
    Z_keys = [k for k, v in (
        ("regulation.flight_profile.Z_mo", None if fp is None else fp.Z_mo),
        ("flight.max_operating_altitude", flight.max_operating_altitude_m),
    ) if v is not None]  # fmt: skip
    for keys, what in ((F_g_keys, "the sea-level F_g"), (R_keys, "R1 and R2"), (Z_keys, "Z_mo")):
        if len(keys) > 1:
            raise CaseError(
                f"{what} given twice ({' and '.join(keys)})",
                key=keys[-1],
                expected="one of them",
            )
    if F_g_keys and R_keys:
        raise CaseError(
            f"F_g given both directly ({F_g_keys[0]}) and through R1 and R2 ({R_keys[0]})",
            key=F_g_keys[0],
            expected="the sea-level F_g, or the weights, not both",
        )
    if not (F_g_keys or R_keys):
        # Z_mo alone is the maximum operating altitude, harmless without F_g
        if fp is not None and fp.Z_mo is not None:
            return None, "regulation.flight_profile", []
        return None, "", []
    F_g_key = (F_g_keys or R_keys)[0]
    if not used:
        return None, " and ".join(dict.fromkeys([*F_g_keys, *R_keys, *Z_keys])), []
    if not Z_keys:
        raise CaseError(
            f"{F_g_key} given without the maximum operating altitude Z_mo: 25.341(a)(6) has "
            "F_g rise linearly from its sea-level value to 1.0 at Z_mo; without it the "
            "sea-level value would be applied at every altitude (unconservative above sea "
            "level)",
            key=F_g_key,
            expected="flight.max_operating_altitude (e.g. '41000 ft'), or "
            "regulation.flight_profile.Z_mo",
        )
    Z_mo = fp.Z_mo if fp is not None and fp.Z_mo is not None else flight.max_operating_altitude_m
    assert Z_mo is not None
    if Z_mo >= Z_MO_LIMIT_FT * FT:
        raise CaseError(
            "maximum operating altitude at or above 250,000 ft (F_gz would be ≤ 0)",
            key=Z_keys[0],
            value=f"{Z_mo / FT:.0f} ft",
            expected="below 250,000 ft",
        )
    if R_keys and fp_R:
        assert fp is not None
        if fp.R1 is None or fp.R2 is None:
            raise CaseError(
                "R1 and R2 go together (MLW/MTOW and MZFW/MTOW)",
                key="regulation.flight_profile.R2"
                if fp.R2 is None
                else "regulation.flight_profile.R1",
                expected="both R1 and R2, or aircraft.design_weights",
            )
        R1, R2 = fp.R1, fp.R2
    elif R_keys:
        assert weights is not None
        R1, R2 = weights.R1, weights.R2
        if R1 is None or R2 is None:
            missing = "maximum_landing" if R1 is None else "maximum_zero_fuel"
            raise CaseError(
                "F_g from the design weights needs all three: R1 = MLW/MTOW, R2 = MZFW/MTOW",
                key=f"aircraft.design_weights.{missing}",
                expected="maximum_takeoff, maximum_landing and maximum_zero_fuel",
            )
    else:
        R1 = R2 = None
    F_g = None
    if F_g_keys:
        F_g = (
            fp.F_g
            if fp is not None and fp.F_g is not None
            else raw.regulation.flight_profile_alleviation
        )
    source = " and ".join(dict.fromkeys([*F_g_keys, *R_keys, *Z_keys]))
    return (R1, R2, Z_mo, F_g), source, []


def _mission(m: _Mission | None) -> Mission | None:
    if m is None:
        return None
    total = sum(s.time_fraction for s in m.segments)
    if total > 1 + 1e-9:
        raise CaseError(
            "mission time fractions add up to more than 1",
            key="mission.segments",
            value=round(total, 6),
            expected="fractions of flight time summing to at most 1",
        )
    segments = []
    for i, s in enumerate(m.segments):
        for name in ("P1", "P2"):
            if getattr(s, name) > 1:
                raise CaseError(
                    "a probability above 1",
                    key=f"mission.segments.{i}.{name}",
                    value=getattr(s, name),
                    expected="a number from 0 to 1",
                )
        rho = isa_density(s.altitude, key=f"mission.segments.{i}.altitude")
        if s.mass is not None and s.weight is not None:
            raise CaseError(
                "give at most one of mass and weight",
                key=f"mission.segments.{i}.mass",
                expected="'mass: 1250 kg' or 'weight: 2700 lbf'",
            )
        mass = s.mass if s.weight is None else s.weight / G0
        overrides = () if s.derivatives is None else s.derivatives.model_dump(exclude_none=True)
        segments.append(
            MissionSegment(
                s.name, s.time_fraction, s.altitude, s.speed, rho, s.P1, s.b1, s.P2, s.b2,
                mass, s.pitch_inertia, s.yaw_inertia, tuple(dict(overrides).items()),
            )
        )  # fmt: skip
    return Mission(m.rate_per_hour, tuple(segments))


def _flight_envelope(e: _FlightEnvelope | None, aircraft: Aircraft) -> FlightEnvelope | None:
    """The V-n data; C_N,max from the stall speed V_S1 = (2 W/(ρ0 S C_N,max))^½ when given so."""
    if e is None:
        return None
    if (e.CN_max is None) == (e.stall_speed is None):
        raise CaseError(
            "give exactly one of CN_max and stall_speed"
            + (" (both given)" if e.CN_max is not None else " (neither given)"),
            key="flight_envelope.CN_max",
            expected="'CN_max: 1.45' or 'stall_speed: 56 kt' (V_S1, EAS, flaps retracted)",
        )
    if e.CN_max_flaps is not None and e.flap_stall_speed is not None:
        raise CaseError(
            "give at most one of CN_max_flaps and flap_stall_speed",
            key="flight_envelope.CN_max_flaps",
        )
    wing_loading = aircraft.weight_N / aircraft.wing_area_m2

    def CN_of(V: float) -> float:
        return 2.0 * wing_loading / (RHO0 * V**2)

    CN_max = e.CN_max if e.CN_max is not None else CN_of(e.stall_speed)  # type: ignore[arg-type]
    CN_flaps = e.CN_max_flaps
    if CN_flaps is None and e.flap_stall_speed is not None:
        CN_flaps = CN_of(e.flap_stall_speed)
    order = [("VA", e.VA), ("VB", e.VB), ("VC", e.VC), ("VD", e.VD)]
    known = [(k, v) for k, v in order if v is not None]
    for (k1, v1), (k2, v2) in itertools.pairwise(known):
        if v2 < v1 and not (k1 == "VA" and k2 == "VB"):
            raise CaseError(
                f"{k2} is below {k1}",
                key=f"flight_envelope.{k2}",
                value=f"{v2:.4g} m/s",
                expected=f"at least {k1} = {v1:.4g} m/s (design speeds ascend V_A/V_B, V_C, V_D)",
            )
    if e.VF is not None and CN_flaps is None:
        raise CaseError(
            "V_F given without the flap C_N,max",
            key="flight_envelope.VF",
            expected="CN_max_flaps or flap_stall_speed as well",
        )
    lf = e.load_factors
    if aircraft.category is None and (lf is None or lf.positive is None or lf.negative is None):
        raise CaseError(
            "without aircraft.category the limit manoeuvring load factors are unknown",
            key="flight_envelope.load_factors",
            expected="aircraft.category, or load_factors: {positive: 3.8, negative: -1.52}",
        )
    return FlightEnvelope(
        CN_max=CN_max,
        CN_max_source="given" if e.CN_max is not None else "from flight_envelope.stall_speed",
        CN_min=e.CN_min,
        VA=e.VA,
        VB=e.VB,
        VC=e.VC,
        VD=e.VD,
        VF=e.VF,
        CN_max_flaps=CN_flaps,
        n_positive=None if lf is None else lf.positive,
        n_negative=None if lf is None else lf.negative,
        n_flaps=None if lf is None else lf.flaps,
    )


MAX_ENVELOPE_CONDITIONS = 1_000_000
"""The largest envelope (altitudes x speeds x masses x loadings) a case may ask for."""


def _envelope(e: _Envelope | None) -> Envelope | None:
    """The envelope block, its size and altitude range checked from the block itself
    before any altitude is listed or any density computed (a range with a 1 ft step
    would otherwise cost minutes before a word is said)."""
    if e is None:
        return None
    altitudes = _envelope_altitudes(e)
    speeds = []
    for i, sp in enumerate(e.speeds):
        if (sp.speed is None) == (sp.equivalent_airspeed is None):
            raise CaseError(
                "give exactly one of speed (true airspeed) and equivalent_airspeed",
                key=f"envelope.speeds.{i}",
            )
        speeds.append(EnvelopeSpeed(sp.speed_point, sp.speed, sp.equivalent_airspeed))
    loadings = tuple(
        Loading(lo.name, tuple(lo.model_dump(exclude={"name"}, exclude_none=True).items()))
        for lo in e.loadings or ()
    )
    return Envelope(altitudes, tuple(speeds), tuple(e.masses or ()), loadings)


def _envelope_altitudes(e: _Envelope) -> tuple[float, ...]:
    if (e.altitudes is None) == (e.altitude_range is None):
        raise CaseError(
            "give exactly one of altitudes and altitude_range",
            key="envelope.altitudes",
            expected="'altitudes: [0 ft, 10000 ft]' or "
            "'altitude_range: {from: 0 ft, to: 20000 ft, step: 1000 ft}'",
        )
    others = len(e.speeds) * len(e.masses or (None,)) * len(e.loadings or (None,))
    if e.altitude_range is not None:
        r = e.altitude_range
        if r.to < r.from_:
            raise CaseError(
                "the range ends below its start",
                key="envelope.altitude_range.to",
                expected="'to' at or above 'from'",
            )
        for name, h in (("from", r.from_), ("to", r.to)):
            isa_density(h, key=f"envelope.altitude_range.{name}")
        count = math.floor((r.to - r.from_) / r.step * (1 + 1e-12)) + 1
        _check_envelope_size(count, others, "envelope.altitude_range.step")
        return tuple(r.from_ + i * r.step for i in range(count))
    altitudes = tuple(e.altitudes or ())
    _check_envelope_size(len(altitudes), others, "envelope.altitudes")
    # Every altitude inside the atmosphere, in one vectorised evaluation (the error names
    # envelope.altitudes.<i>, the first outside).
    isa_density(np.asarray(altitudes, dtype=float), key="envelope.altitudes")
    return altitudes


def _check_envelope_size(altitudes: int, others: int, key: str) -> None:
    if altitudes * others > MAX_ENVELOPE_CONDITIONS:
        raise CaseError(
            f"the envelope has {altitudes * others:,} conditions ({altitudes:,} altitudes "
            f"x {others:,} speeds, masses and loadings)",
            key=key,
            expected=f"at most {MAX_ENVELOPE_CONDITIONS:,} conditions",
        )


def _inputs(doc: Mapping[str, Any], raw: CaseFile) -> tuple[InputValue, ...]:
    dumped = raw.model_dump(by_alias=True)
    rows: list[InputValue] = []

    def walk(given: Any, si: Any, path: tuple[str, ...]) -> None:
        if isinstance(given, Mapping):
            for k, v in given.items():
                walk(v, si.get(k) if isinstance(si, Mapping) else None, (*path, str(k)))
            return
        if isinstance(given, list):
            for i, v in enumerate(given):
                walk(v, si[i] if isinstance(si, list) else None, (*path, str(i)))
            return
        if path[0] in ("schema", "id", "title", "notes", "report", "document"):
            return
        shown = "null" if given is None else str(given)
        rows.append(InputValue(".".join(path), shown, si, si_unit_of(path)))

    walk(doc, dumped, ())
    return tuple(rows)


# --------------------------------------------------------------------------------------
# Document control and the report's presentation units
# --------------------------------------------------------------------------------------

US_UNIT_NAMES = frozenset(
    {
        "ft", "foot", "feet", "in", "inch", "inches", "mi", "mile", "miles", "nmi",
        "kt", "kts", "knot", "knots", "mph", "fps",
        "lb", "lbs", "lbm", "lbf", "pound", "pounds", "pound_force",
        "slug", "slugs", "psf", "psi",
    }
)  # fmt: skip
"""Unit names of the US customary system as case files write them (``'140 kt'``)."""

_UNIT_WORD = re.compile(r"[A-Za-z_]+")


def _signatory(s: _Signatory | None) -> Signatory | None:
    return None if s is None else Signatory(s.name, s.role)


def _document(d: _Document | None) -> DocumentControl | None:
    if d is None:
        return None
    return DocumentControl(
        number=d.number,
        revision=d.revision,
        date=d.date,
        prepared=_signatory(d.prepared),
        checked=_signatory(d.checked),
        approved=_signatory(d.approved),
        history=tuple(RevisionEntry(h.revision, h.date, h.description) for h in d.history),
        distribution=d.distribution,
        notice=d.notice,
    )


def units_written(inputs: tuple[InputValue, ...]) -> tuple[int, int]:
    """How many of the case file's quantities are written in SI (metric) units and how
    many in US customary units: ``(si, us)``. A value counts as US when any unit of its
    text is a US unit (``'1346 slug*ft^2'``)."""
    us = si = 0
    for item in inputs:
        if not item.si_unit:
            continue  # a plain number or a name, not a quantity
        unit = item.given.lstrip("+-.0123456789eE ")
        if US_UNIT_NAMES.intersection(_UNIT_WORD.findall(unit)):
            us += 1
        else:
            si += 1
    return si, us


def _report_settings(r: _Report | None, inputs: tuple[InputValue, ...]) -> ReportSettings:
    """``report.units`` as given, else the units most of the file's quantities use (SI
    when as many are written in each)."""
    paper_sample = r is not None and r.paper_sample
    if r is not None and r.units is not None:
        return ReportSettings(r.units, "given (report.units)", paper_sample)
    si, us = units_written(inputs)
    units = "US" if us > si else "SI"
    basis = (
        f"default: {max(si, us)} of the case file's {si + us} quantities are written in "
        f"{'US' if units == 'US' else 'SI'} units"
    )
    return ReportSettings(units, basis, paper_sample)
