"""The case file's structure (pydantic): every key, its type, its unit dimension, its
meaning.

``CaseFile`` validates a parsed YAML mapping: unknown keys are refused, quantities are
converted to SI by :mod:`gustreport.case.units`, plain numbers are checked. The result is
still the file "as written"; :mod:`gustreport.case.build` makes the public ``Case``.
The speed points and regulation bases are those of the core and the regulation data,
spelled once.

Every key carries ``Field(description=..., examples=[...])``: the same model gives the
JSON Schema of the case format (:func:`case_json_schema`, ``gustreport schema``), with
the unit dimension of every quantity taken from its :class:`QuantityMarker`, and the
comments of the template that ``gustreport new`` writes.
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Callable
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field
from pydantic.fields import FieldInfo
from pydantic.json_schema import WithJsonSchema

from gustreport.case.units import (
    AREA,
    DENSITY,
    FORCE,
    INERTIA,
    LENGTH,
    MASS,
    SPEED,
    Dimension,
    parse_quantity,
)
from gustreport.core.constants import DEFAULT_BETA_MAX, G0, SPECTRA
from gustreport.core.discrete import SPEED_POINTS
from gustreport.regulations import CATEGORIES, CONTINUOUS_BASES, DISCRETE_BASES, TUNED_BASES

SCHEMA = "gustreport/case/v1"

ID_REGEX = r"[a-z0-9][a-z0-9._-]{0,63}"
"""A case id: it names the output folder, so it can never leave it."""

_NUMBER_THEN_UNIT = r"(\d+(\.\d*)?|\.\d+)([eE][-+]?\d+)?\s*[A-Za-z]"
QUANTITY_PATTERN = r"^\s*[-+]?" + _NUMBER_THEN_UNIT
"""JSON Schema hint for a quantity text: a number, then a unit (ECMA-262 regex). The
units themselves (and their dimension) are checked by :mod:`gustreport.case.units`."""
POSITIVE_QUANTITY_PATTERN = r"^\s*\+?" + _NUMBER_THEN_UNIT
"""The same without a minus sign, for quantities that must be positive."""


class QuantityMarker:
    """Annotated marker: a quantity of one dimension, converted to SI on validation."""

    def __init__(self, dim: Dimension, positive: bool = True) -> None:
        self.dim = dim
        self.positive = positive

    def __call__(self, value: Any) -> float:
        si = parse_quantity(value, self.dim)
        if self.positive and si <= 0:
            raise ValueError(f"must be positive: a {self.dim.name} > 0")
        return si

    def __get_pydantic_json_schema__(self, core_schema: Any, handler: Any) -> dict[str, Any]:
        # In the file a quantity is a text with its unit, whatever float it becomes.
        return {
            "type": "string",
            "pattern": POSITIVE_QUANTITY_PATTERN if self.positive else QUANTITY_PATTERN,
            "x-dimension": self.dim.name,
            "x-si-unit": self.dim.si_unit,
            "x-positive": self.positive,
        }


def _quantity(dim: Dimension, positive: bool = True) -> Any:
    q = QuantityMarker(dim, positive)
    return Annotated[float, BeforeValidator(q), q]


class WeightMarker(QuantityMarker):
    """A weight given as a force ('22000 lbf', '97.9 kN') or as a mass ('9980 kg'); SI N.

    Design weights are named as weights in the regulations but quoted as masses as often;
    a mass is converted with g0 (the same conversion as ``aircraft.mass``)."""

    def __init__(self) -> None:
        super().__init__(FORCE)

    def __call__(self, value: Any) -> float:
        try:
            return super().__call__(value)
        except ValueError as force_error:
            try:
                si = parse_quantity(value, MASS)
            except ValueError:
                raise force_error from None
            if si <= 0:
                raise ValueError("must be positive: a weight > 0") from None
            return si * G0


def _number_check(lo: float | None = None, lo_open: bool = True) -> Callable[[Any], Any]:
    def check(value: Any) -> Any:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            if isinstance(value, str):
                raise ValueError("a plain number is expected here, without a unit or quotes")
            raise ValueError("a plain number is expected")
        try:
            value = float(value)  # an integer of hundreds of digits overflows here
        except OverflowError:
            raise ValueError("must be a finite number (this one is too large)") from None
        if not math.isfinite(value):
            raise ValueError("must be a finite number")
        if lo is not None and (value <= lo if lo_open else value < lo):
            raise ValueError(f"must be {'>' if lo_open else '>='} {lo}")
        return value

    return check


def _fraction(value: Any) -> float:
    value = _number_check(0.0)(value)
    if value > 1:
        raise ValueError("must be a fraction, greater than 0 and at most 1")
    return value


# The JSON Schema states the bounds the validators check (the validators give the messages).
Number = Annotated[float, BeforeValidator(_number_check()), WithJsonSchema({"type": "number"})]
Fraction = Annotated[
    float,
    BeforeValidator(_fraction),
    WithJsonSchema({"type": "number", "exclusiveMinimum": 0, "maximum": 1}),
]
NonNegative = Annotated[
    float,
    BeforeValidator(_number_check(0.0, lo_open=False)),
    WithJsonSchema({"type": "number", "minimum": 0}),
]
Positive = Annotated[
    float,
    BeforeValidator(_number_check(0.0)),
    WithJsonSchema({"type": "number", "exclusiveMinimum": 0}),
]
Length = _quantity(LENGTH)
Area = _quantity(AREA)
Speed = _quantity(SPEED)
Mass = _quantity(MASS)
Force = _quantity(FORCE)
Inertia = _quantity(INERTIA)
Density = _quantity(DENSITY)
Altitude = _quantity(LENGTH, positive=False)
_weight = WeightMarker()
Weight = Annotated[float, BeforeValidator(_weight), _weight]


def _negative(value: Any) -> float:
    value = _number_check()(value)
    if value >= 0:
        raise ValueError("must be negative (a negative load factor or normal-force coefficient)")
    return value


Negative = Annotated[float, BeforeValidator(_negative)]


# --------------------------------------------------------------------------------------
# The file as written
# --------------------------------------------------------------------------------------


class _Strict(BaseModel):
    # Each model's validator is built when first used (the file's top model builds the
    # nested ones into its own), not once more for every nested model at import.
    model_config = ConfigDict(
        defer_build=True,
        extra="forbid",
        frozen=True,
        strict=True,
        field_title_generator=lambda name, info: info.alias or name,  # the key, as written
    )


class _VerticalTailGeometry(_Strict):
    area: Area = Field(
        description="Vertical-tail area S_t: in μ_gt and the discrete tail load "
        "Y_VT = q S_t a_t K_gt β_de (Table 2; 14 CFR 23.443).",
        examples=["5.4 m^2", "25 ft^2"],
    )
    lift_curve_slope: Positive = Field(
        description="Lift-curve slope a_t of the vertical tail, per radian: in μ_gt and "
        "the discrete tail load (Table 2).",
        examples=[3.0, 2.1],
    )
    mean_chord: Length = Field(
        description="Mean geometric chord c̄_t of the vertical tail: in "
        "μ_gt = 2W/(ρ c̄_t g a_t S_t)·(K/l_t)² (Table 2).",
        examples=["1.8 m", "3.8 ft"],
    )
    arm: Length = Field(
        description="Tail arm l_t, from the centre of gravity to the fin's centre of lift: "
        "in μ_gt (Table 2).",
        examples=["5.4 m", "13 ft"],
    )
    yaw_radius_of_gyration: Length | None = Field(
        None,
        description="Yaw radius of gyration K in μ_gt (Table 2). Optional: without it "
        "K = (I_zz/m)^½ is used, with a warning.",
        examples=["2.98 m", "4.89 ft"],
    )


class _DesignWeights(_Strict):
    maximum_takeoff: Weight = Field(
        description="Design maximum take-off weight MTOW (a force, or a mass converted with "
        "g0). The weight W of the limit manoeuvring load factor of 14 CFR 23.337(a)(1) / "
        "25.337(b) and of the V_C minimum of 23.335(a), and the denominator of R1 and R2 of "
        "25.341(a)(6).",
        examples=["22000 lbf", "9980 kg"],
    )
    maximum_landing: Weight | None = Field(
        default=None,
        description="Design maximum landing weight MLW; R1 = MLW/MTOW (25.341(a)(6)). "
        "Needed, with maximum_zero_fuel, when F_g is taken from the design weights.",
        examples=["20000 lbf"],
    )
    maximum_zero_fuel: Weight | None = Field(
        default=None,
        description="Design maximum zero-fuel weight MZFW; R2 = MZFW/MTOW (25.341(a)(6)).",
        examples=["17000 lbf"],
    )


class _Aircraft(_Strict):
    mass: Mass | None = Field(
        None,
        description="Airplane mass m (give exactly one of mass and weight): in Z_w, M_w "
        "(Eq. 5), Y_v (Eq. 13), the gain ρUSC_Lα/2W (Eq. 12), μ_g and μ_gt (Table 2).",
        examples=["7880 kg", "82.4 slug"],
    )
    weight: Force | None = Field(
        None,
        description="Airplane weight W = m·g0, g0 = 9.80665 m/s² (instead of mass).",
        examples=["77300 N", "2650 lbf"],
    )
    wing_area: Area = Field(
        description="Wing reference area S: in qS of the dimensional derivatives (Eqs. 5, "
        "13), the tail-load gain qS(C_yβ)_VT/U (Eq. 15) and the wing loading of μ_g "
        "(Table 2).",
        examples=["31.8 m^2", "174 ft^2"],
    )
    mean_chord: Length = Field(
        description="Wing mean geometric chord c̄: in M_w, M_ẇ, M_q (Eq. 5), "
        "k0 = c̄ω0/2U and s = 2L/c̄ in both planes (Eq. 9) and μ_g (Table 2).",
        examples=["2.6 m", "4.9 ft"],
    )
    span: Length = Field(
        description="Wing span b: in N_v, N_r (Eq. 13) and the yaw-rate term of C_2 (Eq. 15).",
        examples=["13.6 m", "36 ft"],
    )
    pitch_inertia: Inertia = Field(
        description="Pitch moment of inertia I_yy about the centre of gravity: in M_w, "
        "M_ẇ, M_q (Eq. 5).",
        examples=["39600 kg*m^2", "1346 slug*ft^2"],
    )
    yaw_inertia: Inertia = Field(
        description="Yaw moment of inertia I_zz about the centre of gravity: in N_v, N_r "
        "(Eq. 13) and the default yaw radius of gyration (I_zz/m)^½.",
        examples=["69800 kg*m^2", "1967 slug*ft^2"],
    )
    vertical_tail: _VerticalTailGeometry | None = Field(
        None,
        description="Vertical-tail geometry for the discrete tail load (K_gt, Table 2). "
        "Optional: without it there is no discrete tail load (a notice says so). The "
        "continuous tail load needs derivatives.vertical_tail, which is required.",
        examples=[
            {"area": "5.4 m^2", "lift_curve_slope": 3.0, "mean_chord": "1.8 m", "arm": "5.4 m"}
        ],
    )

    category: Literal[CATEGORIES] | None = Field(
        default=None,
        description="Certification category: normal, utility, acrobatic or commuter (14 CFR "
        "Part 23, 23.3) or transport (Part 25). It selects which discrete gusts are required "
        "at which speed point (e.g. the 66 fps gust at V_B for commuters only), the default "
        "regulation bases, the limit manoeuvring load factors and design-speed minima of the "
        "V-n diagram. Not given: a warning, and every gust of the chosen bases is applied.",
        examples=["normal", "transport"],
    )
    design_weights: _DesignWeights | None = Field(
        default=None,
        description="Design weights for the flight profile alleviation factor F_g of "
        "25.341(a)(6) (with flight.max_operating_altitude) and for the weight-dependent "
        "minima of the V-n diagram.",
        examples=[
            {
                "maximum_takeoff": "22000 lbf",
                "maximum_landing": "20000 lbf",
                "maximum_zero_fuel": "17000 lbf",
            }
        ],
    )

    # Checked by build.py with its messages; stated here for editors.
    model_config = ConfigDict(
        json_schema_extra={"oneOf": [{"required": ["mass"]}, {"required": ["weight"]}]}
    )


class _TailDerivatives(_Strict):
    CY_beta: Number = Field(
        description="Side-force slope of the vertical tail (C_yβ)_VT, per radian, not zero "
        "(negative in stability axes): the tail-load gain qS(C_yβ)_VT/U (Eq. 15) and C_2.",
        examples=[-0.50539, -0.30],
    )
    CY_r: Number = Field(
        description="Side force of the vertical tail due to yaw rate (C_yr)_VT, per radian "
        "of rb/2U: in C_2 (Eq. 15).",
        examples=[0.418, 0.214],
    )


class _GustCoefficients(_Strict):
    CL_alpha: Number | None = Field(
        None,
        description="Gust-input lift slope, per radian (Z_w' of Eq. 5); default: "
        "derivatives.CL_alpha.",
        examples=[4.8],
    )
    Cm_alpha: Number | None = Field(
        None,
        description="Gust-input pitching-moment slope, per radian (M_w' of Eq. 5); "
        "default: derivatives.Cm_alpha.",
        examples=[-0.7],
    )
    CY_beta: Number | None = Field(
        None,
        description="Gust-input side-force slope, per radian (Y_v' of Eq. 13); default: "
        "derivatives.CY_beta.",
        examples=[-0.75],
    )
    Cn_beta: Number | None = Field(
        None,
        description="Gust-input yawing-moment slope, per radian (N_v' of Eq. 13); default: "
        "derivatives.Cn_beta.",
        examples=[0.1],
    )


class _Derivatives(_Strict):
    CL_alpha: Positive = Field(
        description="Lift-curve slope C_Lα of the airplane, per radian, > 0: in Z_w "
        "(Eq. 5), the gain ρUSC_Lα/2W (Eq. 12), μ_g and the discrete Δn (Table 2).",
        examples=[5.17, 4.41],
    )
    Cm_alpha: Number = Field(
        description="Pitching-moment slope C_mα, per radian (negative when statically "
        "stable): in M_w (Eq. 5), hence ω0 (Eq. 9).",
        examples=[-1.03, -0.613],
    )
    Cm_alphadot: Number = Field(
        description="Pitching moment due to the rate of change of angle of attack C_mα̇, "
        "per radian of α̇c̄/2U: in M_ẇ (Eq. 5), hence ζ and γ (Eq. 9).",
        examples=[-3.2, -7.27],
    )
    Cm_q: Number = Field(
        description="Pitch damping C_mq, per radian of qc̄/2U: in M_q (Eq. 5), hence ζ "
        "and γ (Eq. 9).",
        examples=[-6.8, -12.4],
    )
    CY_beta: Number = Field(
        description="Side-force slope C_yβ of the airplane, per radian: in Y_v (Eq. 13), "
        "hence the flat-yaw mode ω0β, ζβ, γβ.",
        examples=[-0.7918, -0.393],
    )
    Cn_beta: Number = Field(
        description="Directional stability C_nβ, per radian (positive when stable): in "
        "N_v (Eq. 13), hence ω0β.",
        examples=[0.11699, 0.0587],
    )
    Cn_r: Number = Field(
        description="Yaw damping C_nr, per radian of rb/2U: in N_r (Eq. 13), hence ζβ and γβ.",
        examples=[-0.14049, -0.0937],
    )
    vertical_tail: _TailDerivatives = Field(
        description="The vertical tail's side-force derivatives. Required: they set the "
        "tail side load of the lateral plane (Eqs. 14, 15, 22, 23: C_2, Ā_yVT, N0_VT).",
        examples=[{"CY_beta": -0.50539, "CY_r": 0.418}],
    )
    gust: _GustCoefficients | None = Field(
        None,
        description="Optional gust-input derivatives where they differ from the motion "
        "derivatives (Z_w' ≠ Z_w, … in Eqs. 5 and 13). The closed forms (Eqs. 9-23) "
        "assume them equal and do not use these (a notice says so); `gustreport verify` "
        "solves the equations of motion with them.",
        examples=[{"CL_alpha": 4.8, "Cm_alpha": -0.7}],
    )


class _Flight(_Strict):
    speed: Speed = Field(
        description="True airspeed U: in every dimensional derivative (Eqs. 5, 13), "
        "k0 = c̄ω0/2U and s k0 = Lω0/U (Eq. 9); its equivalent airspeed sets the "
        "discrete gust loads (Table 2).",
        examples=["244 m/s", "220 ft/s", "130 kt"],
    )
    density: Density | None = Field(
        None,
        description="Air density ρ at the condition (give density, altitude or both). "
        "With both, the density is used and more than 10% from ISA is a warning.",
        examples=["0.675 kg/m^3", "0.00204 slug/ft^3"],
    )
    altitude: Altitude | None = Field(
        None,
        description="ISA pressure (geopotential) altitude: the ISA density when no "
        "density is given, and the altitude of the regulation tables (U_de, U_σ).",
        examples=["6100 m", "5000 ft"],
    )
    speed_point: Literal[SPEED_POINTS] = Field(
        description="Design speed of the condition, VB, VC or VD: selects U_de (Table 2) and U_σ.",
        examples=["VC"],
    )
    max_operating_altitude: Length | None = Field(
        default=None,
        description="Maximum operating altitude Z_mo (14 CFR 25.1527), ISA pressure altitude. "
        "Required whenever the flight profile alleviation factor F_g is used: F_g rises "
        "linearly from its sea-level value to 1.0 at Z_mo (25.341(a)(6)).",
        examples=["41000 ft", "12500 m"],
    )

    model_config = ConfigDict(
        json_schema_extra={"anyOf": [{"required": ["density"]}, {"required": ["altitude"]}]}
    )


class _Attenuation(_Strict):
    vertical: NonNegative = Field(
        description="a of the longitudinal plane (vertical gust), ≥ 0; the paper uses 0.8.",
        examples=[0.8],
    )
    lateral: NonNegative = Field(
        description="a of the lateral plane (lateral gust), ≥ 0; the paper uses 0.8.",
        examples=[0.8],
    )


class _Turbulence(_Strict):
    scale: Length = Field(
        description="Scale length L of the gust spectrum (von Kármán, Eq. 4); s = 2L/c̄ "
        "(Eq. 9). The regulations use 2,500 ft (762 m); another value is a warning.",
        examples=["764 m", "2500 ft"],
    )
    attenuation: _Attenuation = Field(
        description="Attenuation factors a of the unsteady lift, |φ(k)|² = exp(−a k) "
        "(Eq. 17), one per plane: in a k0 of the response integrals (Eq. 19).",
        examples=[{"vertical": 0.8, "lateral": 0.8}],
    )
    beta_max: Positive | None = Field(
        DEFAULT_BETA_MAX,
        description="Upper limit of R_6 in β = ω/ω0 (Eq. 19); N0 (Eqs. 21, 23) depends "
        "on it. null integrates to infinity (needs attenuation > 0). Default 10; below "
        "3 is a warning.",
        examples=[10, None],
    )
    spectrum: Literal[SPECTRA] = Field(
        default="von-karman",
        description="Gust spectrum: von-karman (Eq. 4, the paper's and the regulations') "
        "or dryden (MIL-F-8785C, MIL-HDBK-1797); the same attenuation, truncation and N0 "
        "convention apply to both",
        examples=["von-karman", "dryden"],
    )


class _FlightProfile(_Strict):
    R1: Fraction | None = Field(
        None,
        description="R1 = maximum landing weight / maximum take-off weight, in "
        "F_gm = (R2 tan(π R1/4))^½ (25.341(b)).",
        examples=[0.9],
    )
    R2: Fraction | None = Field(
        None,
        description="R2 = maximum zero-fuel weight / maximum take-off weight, in F_gm (25.341(b)).",
        examples=[0.8],
    )
    Z_mo: Length | None = Field(
        None,
        description="Maximum operating altitude Z_mo, below 250,000 ft: "
        "F_gz = 1 − Z_mo/250,000 ft; F_g rises linearly to 1 at Z_mo (25.341(b)).",
        examples=["41000 ft"],
    )
    F_g: Fraction | None = Field(
        None,
        description="Sea-level flight profile alleviation factor F_g given directly, in "
        "(0, 1] (instead of R1 and R2).",
        examples=[0.9],
    )


class _Regulation(_Strict):
    # Not given (not in ``model_fields_set``): chosen by the category (case/build.py).
    discrete: Literal[DISCRETE_BASES] = Field(
        "far25-1965",
        description="Basis of the discrete gust (U_de and K_g, Table 2): far25-1965 "
        "(pre-1996 FAR 25.333/25.341, the edition the paper cites) or far23 "
        "(14 CFR 23.333(c), 23.341). Not given: far23 for a Part 23 category, far25-1965 "
        "for transport or no category (a notice names the choice).",
        examples=["far25-1965", "far23"],
    )
    continuous: Literal[CONTINUOUS_BASES] = Field(
        "far25-appendix-g",
        description="Basis of the continuous-turbulence intensity U_σ of Ā·U_σ: "
        "far25-appendix-g or far25-amdt-25-141 (14 CFR 25.341(b)). Not given: "
        "far25-appendix-g (a notice names the choice; for a Part 23 airplane the "
        "continuous values are supplementary).",
        examples=["far25-appendix-g", "far25-amdt-25-141"],
    )
    supplementary_envelope: bool = Field(
        False,
        description="FAR 25 Appendix G (d): U_σ of 60 fps instead of 85 (goes with a "
        "mission analysis); only with far25-appendix-g.",
        examples=[False],
    )
    flight_profile: _FlightProfile | None = Field(
        None,
        description="Flight profile alleviation factor F_g of 25.341(b), needed by "
        "far25-amdt-25-141: F_g, or R1, R2 and Z_mo.",
        examples=[{"R1": 0.9, "R2": 0.8, "Z_mo": "41000 ft"}, {"F_g": 0.9, "Z_mo": "41000 ft"}],
    )
    tuned_gust: Literal[TUNED_BASES] | None = Field(
        default=None,
        description="Tuned discrete gust basis: far25-341a, the dynamic response to single "
        "1-cos gusts of 14 CFR 25.341(a) (Amdt. 25-141) over gust gradients of 30 to 350 ft, "
        "beside the Pratt K_g comparison. Needs F_g: aircraft.design_weights or "
        "regulation.flight_profile_alleviation, and flight.max_operating_altitude.",
        examples=["far25-341a"],
    )
    flight_profile_alleviation: Fraction | None = Field(
        default=None,
        description="Sea-level flight profile alleviation factor F_g of 25.341(a)(6), given "
        "directly instead of aircraft.design_weights; F_g at the case's altitude rises "
        "linearly from it to 1.0 at flight.max_operating_altitude, which is required.",
        examples=[0.9],
    )


class _SegmentDerivatives(_Strict):
    CL_alpha: Positive | None = Field(
        default=None, description="C_Lα of the segment [1/rad].", examples=[4.5]
    )
    Cm_alpha: Number | None = Field(
        default=None,
        description="C_mα at the segment's c.g. position [1/rad].",
        examples=[-0.55],
    )
    Cm_alphadot: Number | None = Field(
        default=None, description="C_mα̇ at the segment's c.g. [per c̄/2U].", examples=[-7.0]
    )
    Cm_q: Number | None = Field(
        default=None, description="C_mq at the segment's c.g. [per c̄/2U].", examples=[-12.0]
    )
    CY_beta: Number | None = Field(
        default=None, description="C_yβ of the segment [1/rad].", examples=[-0.39]
    )
    Cn_beta: Number | None = Field(
        default=None,
        description="C_nβ at the segment's c.g. position [1/rad].",
        examples=[0.06],
    )
    Cn_r: Number | None = Field(
        default=None, description="C_nr at the segment's c.g. [per b/2U].", examples=[-0.09]
    )


class _Segment(_Strict):
    name: str = Field(
        min_length=1,
        max_length=80,
        description="Name of the mission segment, shown in the report.",
        examples=["cruise"],
    )
    time_fraction: Positive = Field(
        description="Fraction t of the flight time spent in the segment (Appendix G (c)).",
        examples=[0.8],
    )
    altitude: Altitude = Field(
        description="ISA altitude of the segment; its density is the ISA density.",
        examples=["7500 ft"],
    )
    speed: Speed = Field(
        description="True airspeed of the segment.",
        examples=["140 kt"],
    )
    P1: NonNegative = Field(
        description="P1 of Appendix G Figures 1-2 at the segment's altitude, 0 to 1 "
        "(read from the regulation by you).",
        examples=[0.4],
    )
    b1: Speed = Field(
        description="b1 of Appendix G Figures 1-2: rms gust velocity of the first "
        "turbulence population.",
        examples=["3.0 ft/s"],
    )
    P2: NonNegative = Field(
        description="P2 of Appendix G Figures 1-2, 0 to 1.",
        examples=[0.001],
    )
    b2: Speed = Field(
        description="b2 of Appendix G Figures 1-2: rms gust velocity of the second "
        "turbulence population.",
        examples=["9 ft/s"],
    )
    mass: Mass | None = Field(
        default=None,
        description="The segment's mass (Appendix G (c)(1) defines weight and c.g. per "
        "segment); at most one of mass and weight; default the case's mass.",
        examples=["1250 kg"],
    )
    weight: Force | None = Field(
        default=None,
        description="The segment's weight, instead of mass.",
        examples=["2700 lbf"],
    )
    pitch_inertia: Inertia | None = Field(
        default=None,
        description="I_yy of the segment's loading; default the case's.",
        examples=["1300 slug*ft^2"],
    )
    yaw_inertia: Inertia | None = Field(
        default=None,
        description="I_zz of the segment's loading; default the case's.",
        examples=["1900 slug*ft^2"],
    )
    derivatives: _SegmentDerivatives | None = Field(
        default=None,
        description="Derivatives that differ in this segment, e.g. at its c.g. position; "
        "the others are the case's.",
        examples=[{"Cm_alpha": -0.55, "Cm_q": -11.8}],
    )


class _Mission(_Strict):
    rate_per_hour: Positive = Field(
        2.0e-5,
        description="Exceedance rate per flight hour that defines the limit load "
        "(Appendix G (c): 2 × 10⁻⁵).",
        examples=[2.0e-5],
    )
    segments: list[_Segment] = Field(
        min_length=1,
        max_length=200,
        description="The mission segments; their time fractions add up to at most 1.",
        examples=[
            [
                {
                    "name": "cruise",
                    "time_fraction": 0.8,
                    "altitude": "7500 ft",
                    "speed": "140 kt",
                    "P1": 0.4,
                    "b1": "3.0 ft/s",
                    "P2": 0.001,
                    "b2": "9 ft/s",
                }
            ]
        ],
    )


class _AltitudeRange(_Strict):
    from_: Altitude = Field(
        alias="from",
        description="First ISA altitude of the range.",
        examples=["0 ft"],
    )
    to: Altitude = Field(
        description="Last ISA altitude of the range (at or above from).",
        examples=["20000 ft"],
    )
    step: Length = Field(
        description="Altitude step of the range.",
        examples=["1000 ft"],
    )


class _EnvelopeSpeed(_Strict):
    speed_point: Literal[SPEED_POINTS] = Field(
        description="Design speed, VB, VC or VD: selects U_de and U_σ.",
        examples=["VC"],
    )
    speed: Speed | None = Field(
        None,
        description="True airspeed (give exactly one of speed and equivalent_airspeed).",
        examples=["140 m/s"],
    )
    equivalent_airspeed: Speed | None = Field(
        None,
        description="Equivalent airspeed; TAS = EAS·(ρ0/ρ)^½ at each altitude.",
        examples=["195 kt"],
    )

    model_config = ConfigDict(
        json_schema_extra={
            "oneOf": [{"required": ["speed"]}, {"required": ["equivalent_airspeed"]}]
        }
    )


_OVERRIDE = "overrides derivatives.{} for this loading."


class _Loading(_Strict):
    name: str = Field(
        min_length=1,
        max_length=80,
        description="Name of the loading (e.g. a centre-of-gravity position).",
        examples=["forward c.g."],
    )
    CL_alpha: Number | None = Field(
        None, description="C_Lα, per radian; " + _OVERRIDE.format("CL_alpha"), examples=[4.7]
    )
    Cm_alpha: Number | None = Field(
        None, description="C_mα, per radian; " + _OVERRIDE.format("Cm_alpha"), examples=[-1.25]
    )
    Cm_alphadot: Number | None = Field(
        None,
        description="C_mα̇, per radian of α̇c̄/2U; " + _OVERRIDE.format("Cm_alphadot"),
        examples=[-6.0],
    )
    Cm_q: Number | None = Field(
        None,
        description="C_mq, per radian of qc̄/2U; " + _OVERRIDE.format("Cm_q"),
        examples=[-14.5],
    )
    CY_beta: Number | None = Field(
        None, description="C_yβ, per radian; " + _OVERRIDE.format("CY_beta"), examples=[-0.6]
    )
    Cn_beta: Number | None = Field(
        None, description="C_nβ, per radian; " + _OVERRIDE.format("Cn_beta"), examples=[0.095]
    )
    Cn_r: Number | None = Field(
        None,
        description="C_nr, per radian of rb/2U; " + _OVERRIDE.format("Cn_r"),
        examples=[-0.12],
    )


class _Envelope(_Strict):
    altitudes: list[Altitude] | None = Field(
        default=None,
        min_length=1,
        description="ISA altitudes to evaluate (give exactly one of altitudes and altitude_range).",
        examples=[["0 ft", "10000 ft", "20000 ft"]],
    )
    altitude_range: _AltitudeRange | None = Field(
        None,
        description="Evenly spaced ISA altitudes: from, to, step.",
        examples=[{"from": "0 ft", "to": "20000 ft", "step": "1000 ft"}],
    )
    speeds: list[_EnvelopeSpeed] = Field(
        min_length=1,
        description="Speed points with their true or equivalent airspeeds.",
        examples=[
            [
                {"speed_point": "VC", "equivalent_airspeed": "195 kt"},
                {"speed_point": "VD", "speed": "140 m/s"},
            ]
        ],
    )
    masses: list[Mass] | None = Field(
        default=None,
        min_length=1,
        description="Masses to evaluate; default: the case's mass. A defaulted yaw "
        "radius of gyration follows the mass.",
        examples=[["1900 kg", "2495 kg"]],
    )
    loadings: list[_Loading] | None = Field(
        default=None,
        min_length=1,
        description="Named loadings (e.g. centre-of-gravity positions) that override "
        "derivatives; default: the case's derivatives.",
        examples=[[{"name": "forward c.g.", "Cm_alpha": -1.25, "Cm_q": -14.5}]],
    )

    model_config = ConfigDict(
        json_schema_extra={"oneOf": [{"required": ["altitudes"]}, {"required": ["altitude_range"]}]}
    )


class _LoadFactors(_Strict):
    positive: Positive | None = Field(
        default=None,
        description="Positive limit manoeuvring load factor n_1 used in design; default the "
        "category's minimum (23.337(a), 25.337(b)).",
        examples=[3.8],
    )
    negative: Negative | None = Field(
        default=None,
        description="Negative limit manoeuvring load factor n_2 at V_C; default the "
        "category's minimum (23.337(b), 25.337(c)).",
        examples=[-1.52],
    )
    flaps: Positive | None = Field(
        default=None,
        description="Positive limit load factor with flaps extended at V_F; default 2.0 "
        "(23.345(a)(1), 25.345(a)(1)).",
        examples=[2.0],
    )


class _FlightEnvelope(_Strict):
    CN_max: Positive | None = Field(
        default=None,
        description="Maximum normal-force coefficient C_N,max, flaps retracted (the positive "
        "stall line); exactly one of CN_max and stall_speed.",
        examples=[1.45],
    )
    stall_speed: Speed | None = Field(
        default=None,
        description="1-g stall speed V_S1, flaps retracted, at the case's weight, equivalent "
        "airspeed; C_N,max follows from it.",
        examples=["56 kt"],
    )
    CN_min: Negative | None = Field(
        default=None,
        description="Negative maximum normal-force coefficient (the negative stall line); "
        "without it the negative stall boundary is not drawn.",
        examples=[-0.85],
    )
    VA: Speed | None = Field(
        default=None,
        description="Design manoeuvring speed V_A, EAS; default its minimum V_S sqrt(n_1) "
        "(23.335(c), 25.335(c)).",
        examples=["112 kt"],
    )
    VB: Speed | None = Field(
        default=None,
        description="Design speed for maximum gust intensity V_B, EAS (commuter, 23.335(d); "
        "transport, 25.335(d)).",
        examples=["120 kt"],
    )
    VC: Speed = Field(
        description="Design cruising speed V_C, EAS (23.335(a), 25.335(a)).",
        examples=["140 kt"],
    )
    VD: Speed = Field(
        description="Design dive speed V_D, EAS (23.335(b), 25.335(b)).",
        examples=["196 kt"],
    )
    VF: Speed | None = Field(
        default=None,
        description="Design flap speed V_F, EAS (23.345(b), 25.335(e)); draws the flap "
        "envelope with CN_max_flaps or flap_stall_speed.",
        examples=["85 kt"],
    )
    CN_max_flaps: Positive | None = Field(
        default=None,
        description="C_N,max with the flaps fully extended; at most one of CN_max_flaps and "
        "flap_stall_speed.",
        examples=[2.0],
    )
    flap_stall_speed: Speed | None = Field(
        default=None,
        description="1-g stall speed with the flaps fully extended V_SF (V_S0), EAS.",
        examples=["48 kt"],
    )
    load_factors: _LoadFactors | None = Field(
        default=None,
        description="Limit load factors used in design; each defaults to the category's "
        "minimum. Needed when aircraft.category is not given.",
        examples=[{"positive": 3.8, "negative": -1.52, "flaps": 2.0}],
    )


REPORT_UNITS = ("SI", "US", "both")
"""Presentation units of the report (``report.units``); results.yaml is SI always."""


def _label(value: Any) -> str:
    """A short identifier written by hand (a document number, a revision letter): text,
    or an integer, which YAML reads from ``revision: 2`` (kept as written)."""
    if isinstance(value, bool) or not isinstance(value, (str, int)):
        raise ValueError("expected text such as 'C' or 'GR-0042' (quote a number with a point)")
    text = str(value).strip()
    if not text:
        raise ValueError("must not be empty")
    return text


def _date(value: Any) -> dt.date:
    """An ISO date: YAML reads ``2026-12-01`` as a date; a quoted ISO string is accepted."""
    if isinstance(value, dt.datetime):
        raise ValueError("expected a date such as 2026-12-01, without a time")
    if isinstance(value, dt.date):
        return value
    if isinstance(value, str):
        try:
            return dt.date.fromisoformat(value.strip())
        except ValueError:
            pass
    raise ValueError("expected a date such as 2026-12-01 (ISO 8601, year-month-day)")


Label = Annotated[str, BeforeValidator(_label), Field(max_length=64)]
DocumentDate = Annotated[dt.date, BeforeValidator(_date)]


class _Signatory(_Strict):
    name: str = Field(
        min_length=1,
        max_length=120,
        description="Name as printed on the title page",
        examples=["A. Engineer"],
    )
    role: str = Field(
        default="",
        max_length=120,
        description="Function or department, printed beside the name",
        examples=["Loads"],
    )


class _RevisionEntry(_Strict):
    revision: Label = Field(description="Revision letter or number", examples=["A"])
    date: DocumentDate = Field(description="Date of issue (ISO 8601)", examples=["2026-10-02"])
    description: str = Field(
        min_length=1,
        max_length=500,
        description="What the revision changed",
        examples=["first issue"],
    )


class _Document(_Strict):
    number: Label = Field(description="Document number of the loads report", examples=["GR-0042"])
    revision: Label = Field(description="Current revision of the report", examples=["C"])
    date: DocumentDate | None = Field(
        default=None,
        description="Date of the current revision (ISO 8601); default: the report date",
        examples=["2026-12-01"],
    )
    prepared: _Signatory | None = Field(
        default=None,
        description="Who prepared the report: name and role",
        examples=[{"name": "A. Engineer", "role": "Loads"}],
    )
    checked: _Signatory | None = Field(
        default=None,
        description="Who checked it",
        examples=[{"name": "B. Engineer", "role": "Stress"}],
    )
    approved: _Signatory | None = Field(
        default=None,
        description="Who approved it",
        examples=[{"name": "C. Engineer", "role": "Chief of Structures"}],
    )
    history: list[_RevisionEntry] = Field(
        default_factory=list,
        max_length=200,
        description="Revision history, oldest first",
        examples=[[{"revision": "A", "date": "2026-10-02", "description": "first issue"}]],
    )
    distribution: str = Field(
        default="",
        max_length=500,
        description="Distribution statement printed on the title page",
        examples=["Internal"],
    )
    notice: str = Field(
        default="",
        max_length=1000,
        description="Proprietary or export-control notice, printed on every page",
        examples=["Proprietary"],
    )


class _Report(_Strict):
    units: Literal[REPORT_UNITS] | None = Field(
        default=None,
        description="Units of the report's tables and charts: SI, US (lbf, lb, ft, ft/s, kt, "
        "slug·ft²) or both (SI with US beside it); results.yaml stays SI. Default: the "
        "units most of the case file's values are written in",
        examples=["US"],
    )
    paper_sample: bool = Field(
        default=False,
        description="The case is the paper's Table 1 airplane: the report adds the paper's "
        "published sample results beside the computed ones, with the misprints of "
        "Table 1 and of the sample's tail load",
        examples=[True],
    )


class CaseFile(_Strict):
    schema_: Literal[SCHEMA] = Field(
        alias="schema",
        description="The case-file format and its version.",
        examples=[SCHEMA],
    )
    id: str = Field(
        description="Case identifier: names the output folder out/<id>/. Lower-case "
        "letters, digits, '.', '_' or '-', starting with a letter or digit, at most 64 "
        "characters.",
        examples=["paper-sample", "c182-vc-5000ft"],
        json_schema_extra={"pattern": f"^{ID_REGEX}$"},  # checked by build.py
    )
    title: str = Field(
        min_length=1,
        max_length=200,
        description="One-line title, on the report's first page and in batch summaries.",
        examples=["Executive jet of the paper's sample calculations (Table 1)"],
    )
    notes: str = Field(
        default="",
        max_length=20_000,
        description="Free text shown (escaped) in the report: where the values come "
        "from, what was assumed.",
        examples=["Tail geometry assumed; not given in the paper."],
    )
    aircraft: _Aircraft = Field(
        description="Mass, geometry and inertias of the airplane.",
        examples=[
            {
                "mass": "7880 kg",
                "wing_area": "31.8 m^2",
                "mean_chord": "2.6 m",
                "span": "13.6 m",
                "pitch_inertia": "39600 kg*m^2",
                "yaw_inertia": "69800 kg*m^2",
            }
        ],
    )
    derivatives: _Derivatives = Field(
        description="Nondimensional stability derivatives in stability axes, plain "
        "numbers per radian (rate derivatives per radian of qc̄/2U or rb/2U).",
        examples=[
            {
                "CL_alpha": 5.17,
                "Cm_alpha": -1.03,
                "Cm_alphadot": -3.2,
                "Cm_q": -6.8,
                "CY_beta": -0.7918,
                "Cn_beta": 0.11699,
                "Cn_r": -0.14049,
                "vertical_tail": {"CY_beta": -0.50539, "CY_r": 0.418},
            }
        ],
    )
    flight: _Flight = Field(
        description="The flight condition: true airspeed, density and/or ISA altitude, "
        "speed point.",
        examples=[{"speed": "244 m/s", "altitude": "6100 m", "speed_point": "VC"}],
    )
    turbulence: _Turbulence = Field(
        description="The gust field: von Kármán scale, unsteady-lift attenuation, "
        "truncation of R_6.",
        examples=[
            {"scale": "2500 ft", "attenuation": {"vertical": 0.8, "lateral": 0.8}, "beta_max": 10}
        ],
    )
    regulation: _Regulation = Field(
        _Regulation(),
        description="Regulation bases of the discrete and continuous design values "
        "(optional; the defaults are shown in the report).",
        examples=[{"discrete": "far23", "continuous": "far25-appendix-g"}],
    )
    mission: _Mission | None = Field(
        None,
        description="Optional FAR 25 Appendix G (c) mission analysis: design loads "
        "exceeded rate_per_hour.",
        examples=[
            {
                "segments": [
                    {
                        "name": "cruise",
                        "time_fraction": 0.8,
                        "altitude": "7500 ft",
                        "speed": "140 kt",
                        "P1": 0.4,
                        "b1": "3.0 ft/s",
                        "P2": 0.001,
                        "b2": "9 ft/s",
                    }
                ]
            }
        ],
    )
    envelope: _Envelope | None = Field(
        None,
        description="Optional sweep for `gustreport envelope`: every combination of "
        "altitude, speed, mass and loading.",
        examples=[
            {
                "altitudes": ["0 ft", "10000 ft"],
                "speeds": [{"speed_point": "VC", "equivalent_airspeed": "195 kt"}],
            }
        ],
    )

    flight_envelope: _FlightEnvelope | None = Field(
        default=None,
        description="Data of the V-n diagram (14 CFR 23.333(d), 25.333): C_N,max or the "
        "stall speed, the design speeds V_A, V_B, V_C, V_D, V_F (EAS), optional limit load "
        "factors. The report draws the manoeuvre envelope with the gust lines of the "
        "discrete basis at the case's weight and altitude, checks the speeds against the "
        "minima of 23.335 (25.335) and says which governs at each design speed.",
        examples=[{"CN_max": 1.45, "VC": "140 kt", "VD": "196 kt"}],
    )
    report: _Report | None = Field(
        default=None,
        description="How the report presents the results (units; the paper's sample)",
        examples=[{"units": "US"}],
    )
    document: _Document | None = Field(
        default=None,
        description="Document control of the report: number and revision required; "
        "without it every page says 'uncontrolled draft'",
        examples=[{"number": "GR-0042", "revision": "C"}],
    )


# --------------------------------------------------------------------------------------
# The JSON Schema of the case format, from the model above
# --------------------------------------------------------------------------------------

JSON_SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"


def case_json_schema() -> dict[str, Any]:
    """The JSON Schema (draft 2020-12) of the case format, generated from
    :class:`CaseFile`: every key with its description and examples; a quantity is a
    string whose unit dimension is in ``x-dimension`` (and its SI unit in ``x-si-unit``),
    also said at the end of its description.

    >>> schema = case_json_schema()
    >>> schema["$schema"], schema["additionalProperties"]
    ('https://json-schema.org/draft/2020-12/schema', False)
    >>> speed = schema["$defs"]["_Flight"]["properties"]["speed"]
    >>> speed["type"], speed["x-dimension"], speed["x-si-unit"]
    ('string', 'speed', 'm/s')
    """
    body = CaseFile.model_json_schema(by_alias=True, mode="validation")
    for definition in [body, *body.get("$defs", {}).values()]:
        for prop in definition.get("properties", {}).values():
            _describe_unit(prop)
    return {
        "$schema": JSON_SCHEMA_DIALECT,
        "title": f"gustreport case file ({SCHEMA})",
        "description": "One airplane condition for gustreport: the two-plane "
        "power-spectral gust method beside the discrete K_g method. Dimensional values "
        "are strings with their unit; derivatives are plain numbers per radian. "
        "Cross-field rules (exactly one of mass and weight, ...) and the physics "
        "(stable modes, convergent integrals) are checked by `gustreport validate`.",
        **{k: v for k, v in body.items() if k != "title"},
    }


def _describe_unit(prop: dict[str, Any]) -> None:
    """Append a quantity's dimension and SI unit to its description; hoist the markers
    of an optional quantity (anyOf [quantity, null]) to the property itself."""
    # The quantity itself, a member of anyOf (optional), or the items of a list of them.
    candidates = [prop, *prop.get("anyOf", ())]
    candidates += [c["items"] for c in candidates if "items" in c]
    quantity = next((c for c in candidates if "x-dimension" in c), None)
    if quantity is None:
        return
    dim, si = quantity["x-dimension"], quantity["x-si-unit"]
    prop.setdefault("x-dimension", dim)
    prop.setdefault("x-si-unit", si)
    article = "An" if dim[0] in "aeiou" else "A"
    text = f"{article} {dim} with its unit (SI: {si})."
    prop["description"] = f"{prop['description']} {text}" if prop.get("description") else text


# --------------------------------------------------------------------------------------
# Introspection: which keys a mapping takes, which unit a key has
# --------------------------------------------------------------------------------------


def model_at(loc: tuple[Any, ...]) -> type[BaseModel] | None:
    model: type[BaseModel] = CaseFile
    for part in loc:
        if isinstance(part, int) or str(part).isdigit():
            continue  # an index into a list of mappings (mission.segments.0)
        field = model.model_fields.get(str(part))
        if field is None:
            return None
        nested = _nested_model(field.annotation)
        if nested is None:
            return None
        model = nested
    return model


def _nested_model(annotation: Any) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in getattr(annotation, "__args__", ()):
        found = _nested_model(arg)
        if found is not None:
            return found
    return None


def known_keys(loc: tuple[Any, ...]) -> list[str]:
    model = model_at(loc)
    if model is None:
        return []
    return [f.alias or name for name, f in model.model_fields.items()]


def si_unit_of(loc: tuple[str, ...]) -> str:
    # The items of a list (envelope.masses.0) have their list's unit; keys may be aliases.
    loc = tuple(p for p in loc if not str(p).isdigit())
    model = model_at(loc[:-1])
    field = None
    if model is not None:
        field = next((f for n, f in model.model_fields.items() if loc[-1] in (n, f.alias)), None)
    if field is None:
        return ""
    marker = _quantity_marker(field.metadata) or _quantity_marker_in(field.annotation)
    return marker.dim.si_unit if marker else ""


def _quantity_marker(metadata: Any) -> QuantityMarker | None:
    return next((m for m in metadata if isinstance(m, QuantityMarker)), None)


def _quantity_marker_in(annotation: Any) -> QuantityMarker | None:
    # Optional quantities keep their marker inside the Annotated member of the union,
    # lists of quantities (envelope.masses) inside the list's item type.
    for arg in getattr(annotation, "__args__", ()):
        marker = _quantity_marker(getattr(arg, "__metadata__", ())) or _quantity_marker_in(arg)
        if marker:
            return marker
    return None


def field_at(loc: tuple[str, ...]) -> FieldInfo | None:
    """The field of a key path as written in the file (``("turbulence", "scale")``;
    aliases such as ``from`` included), or None for an unknown key."""
    model = model_at(loc[:-1])
    if model is None:
        return None
    return next((f for name, f in model.model_fields.items() if (f.alias or name) == loc[-1]), None)


def dimension_of(loc: tuple[str, ...]) -> Dimension | None:
    """The unit dimension of a quantity key, or None for any other key.

    >>> dimension_of(("flight", "speed")).si_unit, dimension_of(("derivatives", "Cm_q"))
    ('m/s', None)
    """
    field = field_at(loc)
    if field is None:
        return None
    marker = _quantity_marker(field.metadata) or _quantity_marker_in(field.annotation)
    return marker.dim if marker else None
