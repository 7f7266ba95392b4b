"""Envelope sweeps: every altitude × speed × mass × loading of a case's ``envelope`` block.

FAR 25.341(b) and Appendix G ask for "all critical altitudes, weights, weight
distributions and speeds". Each condition is the case with its flight condition, mass and
derivatives replaced (:func:`condition_case`).

The whole chain is evaluated as arrays, one chunk of conditions at a time, with no
Python loop over conditions: ISA density, dimensional derivatives (Eqs. 5, 13), modes
(Eqs. 9, 15), response integrals (Eq. 19, one vectorised call per chunk for both planes),
Ā and N0 (Eqs. 20-23), discrete gust (Table 2, Pratt K_g) and design values (U_σ), and,
when the case asks for it (``regulation.tuned_gust``), the tuned discrete gust of
25.341(a) (U_ref, F_g, the response to 1−cos gusts over 30-350 ft: arrays over
conditions × gradients × frequency lines,
:func:`gustreport.core.tuned_gust.tuned_gust_design_values`).
Every formula is the core's, written once for floats and arrays, so a condition equals a
single run of it to rounding.

A single run is the authority on what the method refuses. Each stage of the chain flags
the conditions that its vectorised check cannot clear — a superset of the single run's
refusals (an unstable, undamped or overdamped mode, integrals outside their domain, an
altitude above a regulation table, a value that is not finite) — and runs that stage of
the single run (:mod:`gustreport.analysis.single`) for those conditions alone: its
:class:`~gustreport.errors.CaseError` becomes the row's reason (the row keeps its
condition and no numbers), and a condition it accepts keeps the values it computed. One
bad condition no longer stops the envelope. The tuned gust is a comparison beside the
others: where 25.341(a) gives no gust (above its U_ref table) or the response cannot be
computed, the row keeps its other values and the column ``tuned_reason`` gives the
single run's reason (a single run of such a condition refuses the case with it).

Chunks are independent (:func:`evaluate_chunk` is a module-level function of the case and
an index range), so they can run on any ``concurrent.futures`` executor, e.g. a Dask
cluster's: the results are identical, chunk by chunk.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import dataclasses
import math
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from gustreport import regulations
from gustreport.analysis import single
from gustreport.analysis.gust_derivatives import gust_derivatives_at
from gustreport.analysis.notices import CHART_BOX, regulation_notes
from gustreport.case import Aircraft, Case, Derivatives, Flight, isa_density
from gustreport.core import design, discrete, model, responses
from gustreport.core.constants import FT, RHO0, ZETA_MAX
from gustreport.core.integrals import IntegralDomainError, outside_domain, response_integrals
from gustreport.errors import CaseError
from gustreport.version import __version__

CHUNK = 8192
"""Conditions per chunk: the unit of vectorised evaluation, of progress and of the work
sent to an executor (bounds the memory of the intermediate arrays)."""


@dataclass(frozen=True)
class Condition:
    """One envelope condition."""

    index: int
    altitude_m: float  # ISA geopotential
    speed_point: str
    speed_tas_mps: float
    speed_eas_mps: float
    density_kgm3: float
    mass_kg: float
    loading: str


CONDITION_COLUMNS = (
    "index", "altitude_m", "altitude_ft", "speed_point", "speed_tas_mps", "speed_eas_mps",
    "density_kgm3", "mass_kg", "loading",
)  # fmt: skip
"""The columns of a condition: filled for every row, also a failed one."""

RESULT_COLUMNS = (
    "omega0_long_rad_s", "zeta_long", "ak0_long", "sk0_long", "K_phi", "A_bar_g_per_mps",
    "N0_n_per_s",
    "omega0_lat_rad_s", "zeta_lat", "ak0_lat", "sk0_lat", "K_vt", "A_bar_N_per_mps",
    "N0_vt_per_s",
    "U_sigma_mps", "design_delta_n", "design_n_limit_pos", "design_n_limit_neg",
    "design_Y_vt_N", "discrete_K_g", "discrete_U_de_mps", "discrete_delta_n",
    "discrete_Y_vt_N",
)  # fmt: skip
"""The computed values of a condition (floats; empty for a failed row)."""

TUNED_COLUMNS = (
    "tuned_U_ref_mps", "tuned_F_g", "tuned_delta_n", "tuned_n_limit_pos", "tuned_n_limit_neg",
    "tuned_critical_H_longitudinal_m", "tuned_Y_vt_N", "tuned_critical_H_lateral_m",
)  # fmt: skip
"""The tuned discrete gust of 25.341(a) at a condition (floats; empty when the case does
not ask for it, for a failed row, and for a condition with a ``tuned_reason``): U_ref at
the speed point (V_D: half), F_g at the altitude, Δn_max, n = 1 ± Δn_max and the critical
gust gradient H, Y_VT,max and its critical H."""

COLUMNS = (*CONDITION_COLUMNS, *RESULT_COLUMNS, "outside_charts", "reason")
"""Columns of envelope.csv, in order: ``outside_charts`` counts the parameters outside
the paper's charts (both planes); ``reason`` is empty for a computed row and says why a
failed row has no numbers (the error a single run of the condition gives)."""

TUNED_GUST_COLUMNS = (*COLUMNS, *TUNED_COLUMNS, "tuned_reason")
"""Columns of envelope.csv when the case asks for the tuned gust (``regulation.
tuned_gust``): :data:`COLUMNS`, then the tuned-gust columns (appended, so that the earlier
columns keep their places and a case without the tuned gust writes the table as before),
``tuned_reason`` saying why a computed row has no tuned-gust values (25.341(a) gives no
gust there, or its response cannot be computed)."""

CRITICAL = (
    ("design_delta_n", "continuous Δn = Ā_n U_σ"),
    ("design_Y_vt_N", "continuous Y_VT = Ā_yVT U_σ [N]"),
    ("discrete_delta_n", "discrete Δn (K_g)"),
    ("discrete_Y_vt_N", "discrete tail load (K_gt) [N]"),
)
"""Design values for which the envelope names the critical (largest) condition."""

TUNED_CRITICAL = (
    ("tuned_delta_n", "tuned gust Δn (25.341(a))", "tuned_critical_H_longitudinal_m"),
    ("tuned_Y_vt_N", "tuned gust Y_VT (25.341(a)) [N]", "tuned_critical_H_lateral_m"),
)
"""The tuned-gust design values with a critical condition (when the case asks for the
tuned gust): key, description, the column of its critical gust gradient."""

TUNED_CHUNK = 64
"""Conditions per chunk when the tuned gust is evaluated (about 4 s of work at 60 ms per
condition): progress stays visible and an executor gets work to share; the engine bounds
the memory itself."""

CONDITION_KEYS = ("index", "altitude_m", "altitude_ft", "speed_point", "speed_tas_mps",
                  "speed_eas_mps", "mass_kg", "loading")  # fmt: skip
"""The columns that identify a condition (envelope.yaml, the report, the console)."""

FAILURES_LISTED = 100
"""Failed conditions listed by envelope.yaml (all of them are rows of envelope.csv)."""


# --------------------------------------------------------------------------------------
# The table: columns of arrays, read as rows
# --------------------------------------------------------------------------------------


@dataclass
class EnvelopeTable(Sequence[dict[str, object]]):
    """Every condition of an envelope, stored by column (about 250 bytes per condition).

    A sequence of rows: ``table[i]`` is condition i as a dict keyed by :attr:`columns`
    (:data:`COLUMNS`, or :data:`TUNED_GUST_COLUMNS` for a case with the tuned gust;
    floats, None where there is no value), built on demand. :meth:`column` gives a
    column as a numpy array, :meth:`blocks` slices of all columns for the writers.
    """

    speed_points: tuple[str, ...]  # names of the speed-point codes (one per envelope speed)
    loadings: tuple[str, ...]  # names of the loading codes
    values: dict[str, NDArray[Any]]  # float columns (NaN: no value) and integer codes
    reasons: dict[int, str] = field(default_factory=dict)  # failed conditions: index → why
    tuned_reasons: dict[int, str] = field(default_factory=dict)  # no tuned gust: index → why
    columns: tuple[str, ...] = COLUMNS  # the table's columns, in order

    @classmethod
    def allocate(
        cls, size: int, speed_points: tuple[str, ...], loadings: tuple[str, ...],
        tuned: bool = False,
    ) -> EnvelopeTable:  # fmt: skip
        """An empty table of ``size`` conditions (``tuned``: with the tuned-gust columns)."""
        columns = TUNED_GUST_COLUMNS if tuned else COLUMNS
        values: dict[str, NDArray[Any]] = {"index": np.arange(size, dtype=np.int64)}
        for name in columns[1:]:
            if name not in ("speed_point", "loading", "outside_charts", "reason", "tuned_reason"):
                values[name] = np.full(size, np.nan)
        values["speed_point"] = np.zeros(size, dtype=np.int16)
        values["loading"] = np.zeros(size, dtype=np.int16)
        values["outside_charts"] = np.full(size, -1, dtype=np.int16)  # -1: failed
        return cls(speed_points, loadings, values, columns=columns)

    def fill(self, part: ChunkResult) -> None:
        """Copy one evaluated chunk into its slice."""
        sl = slice(part.start, part.stop)
        for name, arr in part.values.items():
            if name in self.values:  # the tuned-gust columns only in a table that has them
                self.values[name][sl] = arr
        self.reasons.update(part.reasons)
        self.tuned_reasons.update(part.tuned_reasons)

    def __len__(self) -> int:
        return int(self.values["index"].size)

    def __getitem__(self, i):  # type: ignore[override]
        if isinstance(i, slice):
            return [self[j] for j in range(*i.indices(len(self)))]
        if i < 0:
            i += len(self)
        if not 0 <= i < len(self):
            raise IndexError(i)
        row: dict[str, object] = {}
        for name in self.columns:
            if name == "index":
                row[name] = int(self.values[name][i])
            elif name == "speed_point":
                row[name] = self.speed_points[self.values[name][i]]
            elif name == "loading":
                row[name] = self.loadings[self.values[name][i]]
            elif name == "outside_charts":
                count = int(self.values[name][i])
                row[name] = None if count < 0 else count
            elif name == "reason":
                row[name] = self.reasons.get(i)
            elif name == "tuned_reason":
                row[name] = self.tuned_reasons.get(i)
            else:
                value = float(self.values[name][i])
                row[name] = None if math.isnan(value) else value
        return row

    def __iter__(self) -> Iterator[dict[str, object]]:
        for i in range(len(self)):
            yield self[i]

    def column(self, name: str) -> NDArray[Any]:
        """A column as an array: floats with NaN where there is no value; speed points
        and loadings as arrays of their names."""
        if name == "speed_point":
            return np.array(self.speed_points, dtype=object)[self.values[name]]
        if name == "loading":
            return np.array(self.loadings, dtype=object)[self.values[name]]
        return self.values[name]

    @property
    def failed(self) -> NDArray[np.bool_]:
        """True for the conditions that could not be evaluated."""
        return self.values["outside_charts"] < 0

    def blocks(self, size: int = CHUNK) -> Iterator[dict[str, Any]]:
        """Consecutive slices of every column of :attr:`columns`, for the table writers:
        float arrays (NaN: empty), integer arrays (masked where empty) and lists of text
        (None: empty)."""
        speed_points = np.array(self.speed_points, dtype=object)
        loadings = np.array(self.loadings, dtype=object)
        for start in range(0, len(self), size):
            sl = slice(start, min(start + size, len(self)))
            block: dict[str, Any] = {}
            for name in self.columns:
                if name == "speed_point":
                    block[name] = speed_points[self.values[name][sl]].tolist()
                elif name == "loading":
                    block[name] = loadings[self.values[name][sl]].tolist()
                elif name == "outside_charts":
                    count = self.values[name][sl]
                    block[name] = np.ma.masked_less(count, 0)
                elif name == "reason":
                    block[name] = [self.reasons.get(i) for i in range(sl.start, sl.stop)]
                elif name == "tuned_reason":
                    block[name] = [self.tuned_reasons.get(i) for i in range(sl.start, sl.stop)]
                else:
                    block[name] = self.values[name][sl]
            yield block


@dataclass(frozen=True)
class EnvelopeResult:
    """The evaluated envelope: ``rows`` (the table, a sequence of row dicts keyed by
    :data:`COLUMNS`), the critical rows by design value, and what the report and console
    must say (``warnings``: the case's, the regulation departures, the failed conditions;
    ``notices``: informative facts, e.g. conditions outside the paper's charts)."""

    case_id: str
    rows: EnvelopeTable
    critical: dict[str, dict[str, object]]
    warnings: tuple[str, ...] = ()
    notices: tuple[str, ...] = ()

    @property
    def failed_rows(self) -> list[dict[str, object]]:
        """The conditions that could not be evaluated, each with its reason."""
        return [self.rows[i] for i in sorted(self.rows.reasons)]

    @property
    def tuned_failed_rows(self) -> list[dict[str, object]]:
        """The computed conditions without tuned-gust values, each with its reason."""
        return [self.rows[i] for i in sorted(self.rows.tuned_reasons)]


# --------------------------------------------------------------------------------------
# The conditions of an envelope
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Grid:
    """The envelope's axes. Condition ``i`` is
    ``((altitude · n_speeds + speed) · n_masses + mass) · n_loadings + loading``."""

    altitudes_m: NDArray[np.float64]
    speed_points: tuple[str, ...]
    speed_tas_mps: NDArray[np.float64]  # NaN where the speed is given as EAS
    speed_eas_mps: NDArray[np.float64]  # NaN where the speed is given as TAS
    masses_kg: NDArray[np.float64]
    loadings: tuple[str, ...]
    derivatives: tuple[Derivatives, ...]  # one per loading

    @property
    def size(self) -> int:
        return (
            len(self.altitudes_m) * len(self.speed_points) * len(self.masses_kg)
            * len(self.loadings)
        )  # fmt: skip


def _grid(case: Case) -> _Grid:
    env = case.envelope
    if env is None:
        raise CaseError("the case has no envelope block", key="envelope", file=case.source)
    speeds = env.speeds
    loadings = [lo.name for lo in env.loadings] or ["as given"]
    return _Grid(
        np.asarray(env.altitudes_m, dtype=float),
        tuple(sp.speed_point for sp in speeds),
        np.array([np.nan if sp.speed_tas_mps is None else sp.speed_tas_mps for sp in speeds]),
        np.array([np.nan if sp.speed_eas_mps is None else sp.speed_eas_mps for sp in speeds]),
        np.asarray(env.masses_kg or (case.aircraft.mass_kg,), dtype=float),
        tuple(loadings),
        tuple(_derivatives_at(case, lo) for lo in loadings),
    )


@dataclass(frozen=True)
class _Conditions:
    """Conditions ``start`` to ``stop - 1`` as arrays (the condition columns)."""

    start: int
    index: NDArray[np.int64]
    altitude: NDArray[np.intp]  # axis indices
    speed: NDArray[np.intp]
    mass: NDArray[np.intp]
    loading: NDArray[np.intp]
    altitude_m: NDArray[np.float64]
    density_kgm3: NDArray[np.float64]
    speed_tas_mps: NDArray[np.float64]
    speed_eas_mps: NDArray[np.float64]
    mass_kg: NDArray[np.float64]


def _at_speed_point(case: Case, speed_point: str) -> Case:
    """The case with its flight condition's speed point replaced (the category rules
    depend on nothing else of the condition)."""
    return dataclasses.replace(
        case, flight=dataclasses.replace(case.flight, speed_point=speed_point)
    )


def _conditions(grid: _Grid, start: int, stop: int) -> _Conditions:
    index = np.arange(start, stop, dtype=np.int64)
    nl, nm, ns = len(grid.loadings), len(grid.masses_kg), len(grid.speed_points)
    loading, rest = index % nl, index // nl
    mass, rest = rest % nm, rest // nm
    speed, altitude = rest % ns, rest // ns
    # The ISA density of the chunk's altitudes only, in one evaluation.
    first = int(altitude[0]) if index.size else 0
    h = grid.altitudes_m[first : int(altitude[-1]) + 1] if index.size else grid.altitudes_m[:0]
    rho = isa_density(h, key="envelope.altitudes")[altitude - first]
    root = np.sqrt(RHO0 / rho)
    tas_given = grid.speed_tas_mps[speed]
    tas = np.where(np.isnan(tas_given), grid.speed_eas_mps[speed] * root, tas_given)
    return _Conditions(
        start, index, altitude, speed, mass, loading,
        grid.altitudes_m[altitude], rho, tas, tas / root, grid.masses_kg[mass],
    )  # fmt: skip


def conditions(case: Case) -> Iterator[Condition]:
    """Every combination of the case's envelope, in a fixed order (altitude, then speed,
    mass and loading)."""
    grid = _grid(case)
    for start in range(0, grid.size, CHUNK):
        c = _conditions(grid, start, min(start + CHUNK, grid.size))
        for i in range(c.index.size):
            yield _condition(grid, c, i)


def _condition(grid: _Grid, c: _Conditions, i: int) -> Condition:
    return Condition(
        int(c.index[i]),
        float(c.altitude_m[i]),
        grid.speed_points[c.speed[i]],
        float(c.speed_tas_mps[i]),
        float(c.speed_eas_mps[i]),
        float(c.density_kgm3[i]),
        float(c.mass_kg[i]),
        grid.loadings[c.loading[i]],
    )


def condition_case(case: Case, c: Condition) -> Case:
    """The case at one envelope condition (flight, mass and derivatives replaced)."""
    return _condition_case(case, c, _aircraft_at(case, c.mass_kg), _derivatives_at(case, c.loading))


def _aircraft_at(case: Case, mass_kg: float) -> Aircraft:
    ac = case.aircraft
    tail = ac.vertical_tail
    if tail is not None and tail.radius_of_gyration_assumed:
        k = math.sqrt(ac.yaw_inertia_kgm2 / mass_kg)  # the default follows the mass
        tail = dataclasses.replace(tail, yaw_radius_of_gyration_m=k)
    return dataclasses.replace(ac, mass_kg=mass_kg, vertical_tail=tail)


def _derivatives_at(case: Case, loading: str) -> Derivatives:
    for lo in case.envelope.loadings if case.envelope else ():
        if lo.name == loading:
            return dataclasses.replace(case.derivatives, **dict(lo.derivatives))
    return case.derivatives


def _condition_case(case: Case, c: Condition, aircraft: Aircraft, derivatives: Derivatives) -> Case:
    flight = Flight(
        speed_mps=c.speed_tas_mps,
        density_kgm3=c.density_kgm3,
        altitude_m=c.altitude_m,
        speed_point=c.speed_point,
        density_source="ISA",
        altitude_source="given",
        max_operating_altitude_m=case.flight.max_operating_altitude_m,
    )
    return dataclasses.replace(
        case, aircraft=aircraft, derivatives=derivatives, flight=flight, envelope=None, mission=None
    )


# --------------------------------------------------------------------------------------
# Evaluation
# --------------------------------------------------------------------------------------


def evaluate_envelope(
    case: Case,
    progress: Callable[[int, int], None] | None = None,
    *,
    executor: cf.Executor | None = None,
) -> EnvelopeResult:
    """Evaluate every envelope condition; ``progress(done, total)`` after each chunk.

    ``executor`` (any ``concurrent.futures`` executor, e.g. a Dask cluster's) evaluates
    the chunks; without one they are evaluated here, one after the other. The results
    are the same either way.

    Raises
    ------
    CaseError
        When the case has no envelope block, or an input error that concerns every
        condition alike (R_6 untruncated without attenuation). A condition the method
        refuses is a failed row instead.
    """
    grid = _grid(case)
    try:
        single._check_convergence(case)  # the same for every condition: refuse the envelope
    except CaseError as exc:
        raise exc.with_file(case.source) from None
    total = grid.size
    table = EnvelopeTable.allocate(
        total, grid.speed_points, grid.loadings, tuned=case.regulation.tuned_gust is not None
    )
    step = CHUNK if case.regulation.tuned_gust is None else min(CHUNK, TUNED_CHUNK)
    bounds = [(s, min(s + step, total)) for s in range(0, total, step)]
    done = 0
    if executor is None:
        parts: Iterator[ChunkResult] = (evaluate_chunk(case, s, e) for s, e in bounds)
    else:
        futures = [executor.submit(evaluate_chunk, case, s, e) for s, e in bounds]
        parts = (f.result() for f in cf.as_completed(futures))
    for part in parts:
        table.fill(part)
        done += part.stop - part.start
        if progress:
            progress(done, total)
    return EnvelopeResult(case.id, table, _critical(table), *_messages(case, grid, table))


@dataclass(frozen=True)
class ChunkResult:
    """The columns of conditions ``start`` to ``stop - 1`` and the reasons of its failed
    conditions (by envelope index)."""

    start: int
    stop: int
    values: dict[str, NDArray[Any]]
    reasons: dict[int, str]
    tuned_reasons: dict[int, str] = field(default_factory=dict)


def evaluate_chunk(case: Case, start: int, stop: int) -> ChunkResult:
    """Evaluate conditions ``start`` to ``stop - 1`` of the case's envelope (a module-level
    function of picklable arguments: any executor can run it)."""
    grid = _grid(case)
    c = _conditions(grid, start, stop)
    chain = _Chain(case, grid, c)
    with np.errstate(all="ignore"):  # refused conditions give NaN or inf: flagged below
        chain.run()
    return ChunkResult(start, stop, chain.columns(), chain.reasons, chain.tuned_reasons)


class _Chain:
    """One chunk through the stages of a single run, in its order; a condition that a
    stage refuses drops out of the later stages."""

    def __init__(self, case: Case, grid: _Grid, c: _Conditions) -> None:
        self.case, self.grid, self.c = case, grid, c
        self.n = c.index.size
        self.ok = np.ones(self.n, dtype=bool)
        self.reasons: dict[int, str] = {}
        self.tuned_reasons: dict[int, str] = {}  # computed conditions without a tuned gust
        self._cases: dict[int, Case] = {}
        self.v: dict[str, NDArray[np.float64]] = {}  # every computed quantity, by name

    def run(self) -> None:
        self.planes()  # Eqs. 5, 9, 13, 15
        self.integrals()  # Eq. 19
        self.responses()  # Eqs. 20-23
        self.discrete()  # Table 2 (Pratt K_g), 14 CFR 23.341(c), 23.443(c)
        self.design()  # U_σ, Ā·U_σ
        self.tuned_gust()  # 14 CFR 25.341(a), when the case asks for it
        self.outside_charts()

    # -- the single run, for the conditions a vectorised check cannot clear -------------

    def case_at(self, i: int) -> Case:
        if i not in self._cases:
            self._cases[i] = condition_case(self.case, _condition(self.grid, self.c, i))
        return self._cases[i]

    def settle(self, flagged: NDArray[np.bool_], stage: Callable[[Case, int], None]) -> None:
        """Run the single run's ``stage(case, i)`` for each flagged condition still in the
        chain: its CaseError fails the row; if it passes, it has stored its values."""
        for i in np.flatnonzero(flagged & self.ok):
            try:
                with single.extreme_inputs_as_case_errors():
                    stage(self.case_at(int(i)), int(i))
            except CaseError as exc:
                self.ok[i] = False
                self.reasons[int(self.c.index[i])] = str(exc)

    def store(self, i: int, **values: float | None) -> None:
        for name, value in values.items():
            self.v[name][i] = np.nan if value is None else value

    # -- stages ---------------------------------------------------------------------------

    def planes(self) -> None:
        """Dimensional derivatives, modes, C_2, gains and weights: the formulas of
        :func:`single.setup_planes` on arrays."""
        case, c, v = self.case, self.c, self.v
        ac, tb = case.aircraft, case.turbulence
        d = {name: np.array([getattr(x, name) for x in self.grid.derivatives])[c.loading]
             for name in ("CL_alpha", "Cm_alpha", "Cm_alphadot", "Cm_q", "CY_beta", "Cn_beta",
                          "Cn_r")}  # fmt: skip
        D = case.derivatives
        U, rho, m = c.speed_tas_mps, c.density_kgm3, c.mass_kg
        q = 0.5 * rho * U**2  # as Flight.dynamic_pressure_pa
        S, cbar, b = ac.wing_area_m2, ac.mean_chord_m, ac.span_m
        long_d = model.longitudinal_derivatives(
            q, S, cbar, m, ac.pitch_inertia_kgm2, U,
            d["CL_alpha"], d["Cm_alpha"], d["Cm_alphadot"], d["Cm_q"],
        )  # fmt: skip
        lat_d = model.lateral_derivatives(
            rho, U, S, b, m, ac.yaw_inertia_kgm2, d["CY_beta"], d["Cn_beta"], d["Cn_r"]
        )
        coef_n = model.short_period_coefficients(long_d, U)
        coef_y = model.flat_yaw_coefficients(lat_d, U)
        sp = model.mode_parameters(*coef_n, U, cbar, tb.scale_m, tb.attenuation_vertical)
        fy = model.mode_parameters(*coef_y, U, cbar, tb.scale_m, tb.attenuation_lateral)
        C2 = model.tail_load_parameter(fy, b, cbar, D.CY_r_vt, D.CY_beta_vt)
        v.update(
            CL_alpha=d["CL_alpha"],
            omega0_n=sp.omega0, zeta_n=sp.zeta, ak0_n=sp.ak0, sk0_n=sp.sk0,
            omega0_y=fy.omega0, zeta_y=fy.zeta, ak0_y=fy.ak0, sk0_y=fy.sk0,
            weight_n=responses.load_factor_weight(sp), gain_n=responses.load_factor_gain(sp),
            weight_y=C2**2, gain_y=responses.tail_load_gain(q, S, U, D.CY_beta_vt),
        )  # fmt: skip
        flagged = _not_finite(*(v[k] for k in v if k != "CL_alpha"))
        self.d = d  # the loadings' derivatives, for the tuned gust's gust derivatives
        v.update(  # Eqs. 5 and 13 dimensional, for the tuned gust
            Z_w=long_d.Z_w, M_w=long_d.M_w, M_wdot=long_d.M_wdot, M_q=long_d.M_q,
            Y_v=lat_d.Y_v, N_v=lat_d.N_v, N_r=lat_d.N_r,
        )  # fmt: skip
        for (omega0_sq, _damping, force), mode in ((coef_n, sp), (coef_y, fy)):
            # The single run's refusals (model.short_period, model.flat_yaw): a flagged
            # condition is checked by the single run, which decides and gives the reason.
            zeta_ok = (mode.zeta > 0) & (mode.zeta <= ZETA_MAX)
            flagged |= ~(omega0_sq > 0) | ~zeta_ok | (force == 0)
        self.settle(flagged, self._planes_at)

    def _planes_at(self, cc: Case, i: int) -> None:
        s = single.setup_planes(cc, cc.flight)
        sp, fy = s.short_period, s.flat_yaw
        self.store(
            i, CL_alpha=cc.derivatives.CL_alpha,
            omega0_n=sp.omega0, zeta_n=sp.zeta, ak0_n=sp.ak0, sk0_n=sp.sk0,
            omega0_y=fy.omega0, zeta_y=fy.zeta, ak0_y=fy.ak0, sk0_y=fy.sk0,
            weight_n=responses.load_factor_weight(sp), gain_n=s.gain_n,
            weight_y=s.C2**2, gain_y=s.gain_y,
            **{name: getattr(s.long_d, name) for name in ("Z_w", "M_w", "M_wdot", "M_q")},
            **{name: getattr(s.lat_d, name) for name in ("Y_v", "N_v", "N_r")},
        )  # fmt: skip

    def integrals(self) -> None:
        """R_0, R_2, R_4 and R_6 (to β_max) of both planes, one vectorised call: each
        distinct (a k0, s k0, ζ) once (loadings that change only longitudinal
        derivatives share their lateral mode)."""
        v = self.v
        for j in range(4):
            v[f"R{2 * j}_n"] = np.full(self.n, np.nan)
            v[f"R{2 * j}_y"] = np.full(self.n, np.nan)
        flagged = np.zeros(self.n, dtype=bool)
        for p in ("n", "y"):  # the domain of response_integrals (NaN is outside it)
            flagged |= outside_domain(v[f"ak0_{p}"], v[f"sk0_{p}"], v[f"zeta_{p}"])
        self.settle(flagged, self._integrals_at)
        rows = np.flatnonzero(self.ok & ~flagged)
        if not rows.size:
            return
        points = np.concatenate([
            np.stack([v[f"ak0_{p}"][rows], v[f"sk0_{p}"][rows], v[f"zeta_{p}"][rows]], axis=1)
            for p in ("n", "y")
        ])  # fmt: skip
        first, inverse = _distinct_rows(points)
        unique = points[first]
        try:
            tb = self.case.turbulence
            R = response_integrals(
                unique[:, 0], unique[:, 1], unique[:, 2], tb.beta_max, spectrum=tb.spectrum
            )[inverse]
        except (IntegralDomainError, ArithmeticError):
            # A point the vectorised call refuses: let the single run find which.
            self.settle(np.isin(np.arange(self.n), rows), self._integrals_at)
            return
        for k, p in enumerate(("n", "y")):
            part = R[k * rows.size : (k + 1) * rows.size]
            for j in range(4):
                v[f"R{2 * j}_{p}"][rows] = part[:, j]

    def _integrals_at(self, cc: Case, i: int) -> None:
        tb = cc.turbulence
        R_n, R_y = single.integrals(single.setup_planes(cc, cc.flight), tb.beta_max, tb.spectrum)
        for p, R in (("n", R_n), ("y", R_y)):
            self.store(i, **{f"R0_{p}": R.R0, f"R2_{p}": R.R2, f"R4_{p}": R.R4, f"R6_{p}": R.R6})

    def responses(self) -> None:
        """K, Ā and N0 of both planes (Eqs. 20-23)."""
        v = self.v
        for p in ("n", "y"):
            v[f"K_{p}"], v[f"A_bar_{p}"], v[f"N0_{p}"] = responses.response_factors(
                v[f"omega0_{p}"], v[f"weight_{p}"], v[f"gain_{p}"],
                v[f"R2_{p}"], v[f"R4_{p}"], v[f"R6_{p}"],
            )  # fmt: skip

    def discrete(self) -> None:
        """μ_g, K_g, U_de, Δn and the tail load (Table 2), as :func:`single.discrete_values`."""
        case, c, v = self.case, self.c, self.v
        ac = case.aircraft
        basis = regulations.load_discrete_basis(case.regulation.discrete)
        U_de = self._by_speed_point(
            lambda sp, h: discrete.derived_gust_velocity_array(basis, sp, h)
        )
        for name in ("K_g", "U_de", "delta_n_disc", "Y_vt_disc"):
            v[name] = np.full(self.n, np.nan)
        flagged = ~np.isfinite(U_de) | ~(v["CL_alpha"] > 0)
        self.settle(flagged, self._discrete_at)
        rows = self.ok & ~flagged
        tail = single.discrete_tail(case)
        if tail is not None and ac.vertical_tail.radius_of_gyration_assumed:  # type: ignore[union-attr]
            # the default follows the mass, as in condition_case
            tail = dataclasses.replace(
                tail, yaw_radius_of_gyration=np.sqrt(ac.yaw_inertia_kgm2 / c.mass_kg[rows])
            )
        try:
            g = discrete.discrete_gust_values(
                U_de[rows], c.mass_kg[rows], ac.wing_area_m2, ac.mean_chord_m,
                v["CL_alpha"][rows], c.density_kgm3[rows], c.speed_tas_mps[rows], tail,
            )  # fmt: skip
        except ValueError:  # a value the checks refuse: let the single run say which
            self.settle(rows, self._discrete_at)
            return
        v["K_g"][rows], v["U_de"][rows], v["delta_n_disc"][rows] = g.K_g, g.U_de_mps, g.delta_n
        if g.Y_vt_N is not None:
            v["Y_vt_disc"][rows] = g.Y_vt_N
        self._drop_not_required(rows)

    def _drop_not_required(self, rows: NDArray[np.bool_]) -> None:
        """The gusts the category does not require at a condition's speed point have no
        value ("not required for this category"), as in :func:`single.discrete_values`."""
        v = self.v
        points = np.array(self.grid.speed_points, dtype=object)[self.c.speed]
        for sp in dict.fromkeys(self.grid.speed_points):
            at = rows & (points == sp)
            req = single.discrete_requirement(_at_speed_point(self.case, sp))
            vertical = req.delta_n.required is not False
            lateral = req.Y_vt is not None and req.Y_vt.required is not False
            if not vertical:
                v["delta_n_disc"][at] = np.nan
            if not lateral:
                v["Y_vt_disc"][at] = np.nan
            if not (vertical or lateral):
                v["U_de"][at] = np.nan

    def _discrete_at(self, cc: Case, i: int) -> None:
        x = single.discrete_values(cc)
        self.store(i, K_g=x.K_g, U_de=x.U_de_mps, delta_n_disc=x.delta_n, Y_vt_disc=x.Y_vt_N)

    def design(self) -> None:
        """U_σ and the design values Ā·U_σ, as :func:`single.design_values`."""
        case, v = self.case, self.v
        reg = case.regulation
        basis = regulations.load_continuous_basis(reg.continuous)
        profile = single.flight_profile(case)
        U_sigma = self._by_speed_point(
            lambda sp, h: design.turbulence_intensity_array(
                basis, sp, h, profile, reg.supplementary_envelope
            )
        )
        for name in ("U_sigma", "delta_n_des", "Y_vt_des"):
            v[name] = np.full(self.n, np.nan)
        flagged = ~np.isfinite(U_sigma) | _not_finite(v["A_bar_n"], v["A_bar_y"])
        self.settle(flagged, self._design_at)
        rows = self.ok & ~flagged
        try:
            values = design.design_values(U_sigma[rows], v["A_bar_n"][rows], v["A_bar_y"][rows])
        except ValueError:  # a value the checks refuse: let the single run say which
            self.settle(rows, self._design_at)
            return
        v["U_sigma"][rows], v["delta_n_des"][rows] = values.U_sigma_mps, values.delta_n
        v["Y_vt_des"][rows] = values.Y_vt_N

    def _design_at(self, cc: Case, i: int) -> None:
        x = single.design_values(cc, *single.planes(cc, cc.flight))
        self.store(i, U_sigma=x.U_sigma_mps, delta_n_des=x.delta_n, Y_vt_des=x.Y_vt_N)

    def tuned_gust(self) -> None:
        """The tuned discrete gust of 25.341(a), as :func:`gustreport.analysis.tuned_gust.
        tuned_gust_values` for one case: U_ref at the speed point and altitude, F_g at the
        altitude, then the response of both planes to 1−cos gusts over the case's grid of
        gradients with its refinement (:func:`gustreport.core.tuned_gust.
        tuned_gust_design_values`, the single case's search, as arrays over conditions ×
        H × frequency in batches of bounded memory). A condition it cannot clear is
        settled by the single run's tuned-gust stage: its CaseError becomes the
        condition's ``tuned_reason``, and the row keeps its other values."""
        v, c, case = self.v, self.c, self.case
        for name in _TUNED:
            v[name] = np.full(self.n, np.nan)
        reg, ac, tb, D = case.regulation, case.aircraft, case.turbulence, case.derivatives
        if reg.tuned_gust is None:
            return
        from gustreport.core import tuned_gust as tg  # scipy's FFT: only when asked for

        basis = regulations.load_tuned_gust_basis(reg.tuned_gust)
        profile = design.FlightProfile(reg.R1, reg.R2, reg.Z_mo_m, reg.F_g)
        v["U_ref_t"] = self._by_speed_point(
            lambda sp, h: tg.reference_gust_velocity_array(basis, sp, h)
        )
        v["F_g_t"] = np.asarray(
            design.flight_profile_factor(profile, c.altitude_m, basis.F_gz_altitude_m.value)
        )
        dimensional = ("Z_w", "M_w", "M_wdot", "M_q", "Y_v", "N_v", "N_r")
        flagged = _not_finite(v["U_ref_t"], v["F_g_t"], *(v[k] for k in dimensional))
        self.settle_tuned(flagged)
        rows = np.flatnonzero(self.ok & ~flagged)
        if not rows.size:
            return
        U, rho, m = c.speed_tas_mps[rows], c.density_kgm3[rows], c.mass_kg[rows]
        q = 0.5 * rho * U**2  # as Flight.dynamic_pressure_pa
        gust: dict[str, NDArray[np.float64] | None] = {}
        if D.gust is not None:
            d = dataclasses.replace(D, **{k: x[rows] for k, x in self.d.items()})
            g = gust_derivatives_at(D.gust, d, q=q, U=U, rho=rho, mass_kg=m, aircraft=ac)
            gust = {"Z_w_gust": g.Z_w, "M_w_gust": g.M_w, "Y_v_gust": g.Y_v, "N_v_gust": g.N_v}
        t = tg.tuned_gust_design_values(
            model.LongitudinalDerivatives(*(v[k][rows] for k in dimensional[:4])),
            model.LateralDerivatives(*(v[k][rows] for k in dimensional[4:])),
            U=U, rho=rho, c=ac.mean_chord_m, b=ac.span_m, q=q, S=ac.wing_area_m2,
            CY_beta_vt=D.CY_beta_vt, CY_r_vt=D.CY_r_vt, a_vertical=tb.attenuation_vertical,
            a_lateral=tb.attenuation_lateral, U_ref_mps=v["U_ref_t"][rows],
            F_g=v["F_g_t"][rows], H_range_m=(basis.H_min_m.value, basis.H_max_m.value),
            H_reference_m=basis.H_reference_m.value, H_exponent=basis.H_exponent.value,
            **gust,
        )  # fmt: skip
        v["delta_n_t"][rows], v["H_n_t"][rows] = t.delta_n_max, t.critical_H_longitudinal_m
        v["Y_vt_t"][rows], v["H_y_t"][rows] = t.Y_vt_max_N, t.critical_H_lateral_m
        unsettled = np.zeros(self.n, dtype=bool)
        unsettled[rows] = _not_finite(t.delta_n_max, t.Y_vt_max_N)  # e.g. a mode not decaying
        self.settle_tuned(unsettled)

    def settle_tuned(self, flagged: NDArray[np.bool_]) -> None:
        """:meth:`settle` for the tuned gust: the single run's tuned-gust stage for each
        flagged condition still in the chain; its CaseError becomes the condition's
        ``tuned_reason`` (the row keeps its other values), else it stores its values."""
        from gustreport.analysis.tuned_gust import tuned_gust_values

        for i in np.flatnonzero(flagged & self.ok):
            cc = self.case_at(int(i))
            for name in _TUNED:
                self.v[name][i] = np.nan
            try:
                with single.extreme_inputs_as_case_errors():
                    s = single.setup_planes(cc, cc.flight)
                    t = tuned_gust_values(cc, s.long_d, s.lat_d)
            except CaseError as exc:
                self.tuned_reasons[int(self.c.index[i])] = str(exc)
                continue
            self.store(
                int(i), U_ref_t=t.U_ref_mps, F_g_t=t.flight_profile.F_g, delta_n_t=t.delta_n,
                H_n_t=t.critical_H_longitudinal_m, Y_vt_t=t.Y_vt_N, H_y_t=t.critical_H_lateral_m,
            )  # fmt: skip

    def outside_charts(self) -> None:
        """How many of a k0, s k0, ζ of both planes lie outside the paper's charts (the
        count of :func:`gustreport.analysis.notices.outside_charts` notices)."""
        count = np.zeros(self.n, dtype=np.int16)
        for p in ("n", "y"):
            for name in ("ak0", "sk0", "zeta"):
                lo, hi = CHART_BOX[name]
                value = self.v[f"{name}_{p}"]
                count += ~((lo <= value) & (value <= hi))
        self.v["outside_charts"] = np.where(self.ok, count, -1).astype(np.int16)

    def _by_speed_point(
        self, lookup: Callable[[str, NDArray[np.float64]], NDArray[np.float64]]
    ) -> NDArray[np.float64]:
        """A regulation table looked up at each condition's speed point and altitude (one
        vectorised look-up per speed point); NaN where the table refuses."""
        out = np.full(self.n, np.nan)
        points = np.array(self.grid.speed_points, dtype=object)[self.c.speed]
        for sp in dict.fromkeys(self.grid.speed_points):
            mask = points == sp
            with contextlib.suppress(ValueError):  # e.g. no such speed point: NaN, flagged
                out[mask] = lookup(sp, self.c.altitude_m[mask])
        return out

    def columns(self) -> dict[str, NDArray[Any]]:
        """The chunk's columns of :data:`COLUMNS` (NaN for the rows that failed)."""
        c, v, ok = self.c, self.v, self.ok

        def result(name: str) -> NDArray[np.float64]:
            return np.where(ok, v[name], np.nan)

        out: dict[str, NDArray[Any]] = {
            "altitude_m": c.altitude_m,
            "altitude_ft": c.altitude_m / FT,
            "speed_point": c.speed.astype(np.int16),
            "speed_tas_mps": c.speed_tas_mps,
            "speed_eas_mps": c.speed_eas_mps,
            "density_kgm3": c.density_kgm3,
            "mass_kg": c.mass_kg,
            "loading": c.loading.astype(np.int16),
            "outside_charts": v["outside_charts"],
        }
        names = {
            "omega0_long_rad_s": "omega0_n", "zeta_long": "zeta_n", "ak0_long": "ak0_n",
            "sk0_long": "sk0_n", "K_phi": "K_n", "A_bar_g_per_mps": "A_bar_n",
            "N0_n_per_s": "N0_n", "omega0_lat_rad_s": "omega0_y", "zeta_lat": "zeta_y",
            "ak0_lat": "ak0_y", "sk0_lat": "sk0_y", "K_vt": "K_y", "A_bar_N_per_mps": "A_bar_y",
            "N0_vt_per_s": "N0_y", "U_sigma_mps": "U_sigma", "design_delta_n": "delta_n_des",
            "design_Y_vt_N": "Y_vt_des", "discrete_K_g": "K_g", "discrete_U_de_mps": "U_de",
            "discrete_delta_n": "delta_n_disc", "discrete_Y_vt_N": "Y_vt_disc",
        }  # fmt: skip
        for column, name in names.items():
            out[column] = result(name)
        out["design_n_limit_pos"] = 1.0 + out["design_delta_n"]
        out["design_n_limit_neg"] = 1.0 - out["design_delta_n"]
        tuned = {
            "tuned_U_ref_mps": "U_ref_t", "tuned_F_g": "F_g_t", "tuned_delta_n": "delta_n_t",
            "tuned_critical_H_longitudinal_m": "H_n_t", "tuned_Y_vt_N": "Y_vt_t",
            "tuned_critical_H_lateral_m": "H_y_t",
        }  # fmt: skip
        for column, name in tuned.items():
            out[column] = result(name)
        out["tuned_n_limit_pos"] = 1.0 + out["tuned_delta_n"]
        out["tuned_n_limit_neg"] = 1.0 - out["tuned_delta_n"]
        return out


_TUNED = ("U_ref_t", "F_g_t", "delta_n_t", "H_n_t", "Y_vt_t", "H_y_t")
"""The chain's names of the tuned-gust values (columns ``tuned_*``)."""


def _distinct_rows(points: NDArray[np.float64]) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """(first, inverse): the index of one row per distinct row of ``points`` (exactly equal
    floats), and for every row the position of its own in ``first``, so that
    ``points[first][inverse] == points``.

    Rows are grouped by a hash of their bits (a sort of one integer per row, far cheaper
    than sorting the rows); a row whose group's first row differs from it (a collision)
    stays a group of its own, so the grouping is exact.
    """
    bits = np.ascontiguousarray(points).view(np.uint64)
    key = np.zeros(len(points), dtype=np.uint64)
    for k in range(bits.shape[1]):  # FNV-style mixing of the columns' bits
        key = (key ^ bits[:, k]) * np.uint64(0x100000001B3)
    _, first, inverse = np.unique(key, return_index=True, return_inverse=True)
    inverse = inverse.ravel()
    collided = np.flatnonzero(np.any(points[first][inverse] != points, axis=1))
    if collided.size:
        inverse[collided] = len(first) + np.arange(collided.size)
        first = np.concatenate([first, collided])
    return first, inverse


def _not_finite(*arrays: NDArray[np.float64]) -> NDArray[np.bool_]:
    bad = np.zeros(np.shape(arrays[0]), dtype=bool)
    for a in arrays:
        bad |= ~np.isfinite(a)
    return bad


# --------------------------------------------------------------------------------------
# Summary: critical conditions, warnings, envelope.yaml
# --------------------------------------------------------------------------------------


def _critical(table: EnvelopeTable) -> dict[str, dict[str, object]]:
    critical = {}
    for key in [k for k, _ in CRITICAL] + [k for k, _, _ in TUNED_CRITICAL]:
        if key not in table.values:  # a case without the tuned gust
            continue
        values = table.column(key)
        if np.all(np.isnan(values)):
            continue
        # First of equal maxima: the order of conditions is fixed, so this is reproducible.
        critical[key] = table[int(np.argmax(np.where(np.isnan(values), -np.inf, values)))]
    return critical


def _messages(
    case: Case, grid: _Grid, table: EnvelopeTable
) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(warnings, notices) of the envelope: the case's, the regulation departures at each
    speed point (as a single run there would give them), the failed conditions, and the
    conditions outside the paper's charts."""
    warnings = list(case.warnings)
    for k in range(len(grid.speed_points)):
        i = k * len(grid.masses_kg) * len(grid.loadings)  # the first condition at speed k
        first = _condition(grid, _conditions(grid, i, i + 1), 0)
        warnings += regulation_notes(condition_case(case, first))
    n, failed = len(table), len(table.reasons)
    if failed:
        warnings.append(
            f"envelope: {failed} of {n} conditions could not be evaluated; each is a row "
            f"with its reason and no numbers (envelope.csv, column reason)"
        )
    warnings += _tuned_gust_warnings(case, table)
    notices = list(case.notices)
    outside = int(np.count_nonzero(table.values["outside_charts"] > 0))
    if outside:
        notices.append(
            f"envelope: {outside} of {n} conditions have parameters outside the paper's "
            f"charts (column outside_charts); the integrals are computed exactly all the same"
        )
    notices += _tuned_gust_notices(case, table)
    return tuple(dict.fromkeys(warnings)), tuple(dict.fromkeys(notices))


def _tuned_gust_warnings(case: Case, table: EnvelopeTable) -> list[str]:
    """The conditions without tuned-gust values, and those above Z_mo (where a single run
    warns that F_g = 1)."""
    reg = case.regulation
    if reg.tuned_gust is None:
        return []
    n, out = len(table), []
    missing = len(table.tuned_reasons)
    if missing:
        out.append(
            f"envelope: regulation.tuned_gust: {missing} of {n} conditions have no tuned-gust "
            f"values (25.341(a) gives no gust there, or the response cannot be computed); "
            f"each has its reason (envelope.csv, column `tuned_reason`)"
        )
    above = int(np.count_nonzero(table.values["altitude_m"] > (reg.Z_mo_m or np.inf)))
    if above:
        out.append(
            f"envelope: {above} of {n} conditions are above the maximum operating altitude "
            f"Z_mo = {reg.Z_mo_m:.0f} m ({(reg.Z_mo_m or 0) / FT:.0f} ft): F_g = 1 there"
        )
    return out


def _tuned_gust_notices(case: Case, table: EnvelopeTable) -> list[str]:
    """As :func:`gustreport.analysis.notices.tuned_gust_notes` for one case: conditions
    whose critical gust gradient is an end of 25.341(a)(3)'s range."""
    if case.regulation.tuned_gust is None:
        return []
    basis = regulations.load_tuned_gust_basis(case.regulation.tuned_gust)
    out = []
    for what, column in (("Δn", "tuned_critical_H_longitudinal_m"),
                         ("Y_VT", "tuned_critical_H_lateral_m")):  # fmt: skip
        H = table.column(column)
        for end, name in ((basis.H_min_m.value, "shortest"), (basis.H_max_m.value, "longest")):
            count = int(np.count_nonzero(np.isclose(H, end, rtol=1e-9, atol=0.0)))
            if count:
                out.append(
                    f"envelope: regulation.tuned_gust: at {count} of {len(table)} conditions "
                    f"the critical gust gradient of {what} is the {name} of 25.341(a)(3) "
                    f"(H = {end:.4g} m, {end / FT:.0f} ft): the peak is still rising there"
                )
    return out


def critical_document(
    case: Case, result: EnvelopeResult, tables: Mapping[str, str] | None = None
) -> dict[str, Any]:
    """The critical condition of each design value, as written to envelope.yaml, with the
    failed conditions (the first :data:`FAILURES_LISTED`), the warnings and notices, and
    the sha256 of the table files written beside it (``tables``: name → sha256)."""
    critical = {}
    tuned = {key: H_column for key, _, H_column in TUNED_CRITICAL}
    for key, label in [*CRITICAL, *((k, d) for k, d, _ in TUNED_CRITICAL)]:
        row = result.critical.get(key)
        if row is None:
            continue
        item: dict[str, Any] = {"description": label, "value": row[key]}
        if key in tuned:  # the tuned gust's critical H and gust intensity
            item.update(critical_H_m=row[tuned[key]], U_ref_mps=row["tuned_U_ref_mps"],
                        F_g=row["tuned_F_g"])  # fmt: skip
        critical[key] = {**item, "condition": {k: row[k] for k in CONDITION_KEYS}}
    failed = result.failed_rows[:FAILURES_LISTED]
    doc: dict[str, Any] = {
        "schema": "gustreport/envelope/v1",
        "case": {"id": case.id, "title": case.title, "sha256": case.sha256},
        "software": {"name": "gustreport", "version": __version__},
        "spectrum": case.turbulence.spectrum,
        "conditions": len(result.rows),
        "critical": critical,
        "failed": len(result.rows.reasons),
        "failed_conditions": [
            {**{k: row[k] for k in CONDITION_KEYS}, "reason": row["reason"]} for row in failed
        ],
        "warnings": list(result.warnings),
        "notices": list(result.notices),
    }
    if case.regulation.tuned_gust is not None:
        doc["tuned_gust"] = _tuned_gust_document(case, result)
    if tables:
        doc["tables"] = {name: {"sha256": sha} for name, sha in tables.items()}
    return doc


def _tuned_gust_document(case: Case, result: EnvelopeResult) -> dict[str, Any]:
    """envelope.yaml's ``tuned_gust``: the basis, what its values are for this airplane,
    how many conditions have them, and the first :data:`FAILURES_LISTED` without."""
    from gustreport.analysis.notices import tuned_gust_applicability
    from gustreport.analysis.tuned_gust import METHOD

    basis = regulations.load_tuned_gust_basis(case.regulation.tuned_gust)  # type: ignore[arg-type]
    table = result.rows
    computed = int(np.count_nonzero(np.isfinite(table.column("tuned_delta_n"))))
    return {
        "basis": basis.name,
        "citation": " ".join(basis.citation.split()),
        "applicability": tuned_gust_applicability(case),
        "method": METHOD,
        "H_min_m": basis.H_min_m.value,
        "H_max_m": basis.H_max_m.value,
        "computed": computed,
        "without_values": len(table.tuned_reasons),
        "conditions_without_values": [
            {**{k: row[k] for k in CONDITION_KEYS}, "reason": row["tuned_reason"]}
            for row in result.tuned_failed_rows[:FAILURES_LISTED]
        ],
    }
