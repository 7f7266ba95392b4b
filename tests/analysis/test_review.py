"""Case reviews: what a revision changed (inputs, every design value), the flags where the
conclusion may change, the warnings that came and went, and the curves to overlay."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest

from gustreport import analyze, load_case
from gustreport.analysis import curves
from gustreport.analysis import review as review_module
from gustreport.analysis.compare import DESIGN_KEYS
from gustreport.analysis.results import leaves
from gustreport.analysis.review import (
    DESIGN_VALUES,
    NO_CHANGE,
    governing_method,
    overlay_curves,
    review_cases,
    review_flags,
)
from gustreport.errors import CaseError
from tests.conftest import SAMPLE, edited_sample

KT_EXACT = "474.29805615550754 kt"  # 244 m/s * 3600 / 1852


def edited(folder: Path, name: str, *replacements: tuple[str, str]) -> Path:
    return edited_sample(folder / name, *replacements)


def reordered(folder: Path) -> Path:
    """The sample with its top-level blocks in another order and comments added."""
    text = SAMPLE.read_text(encoding="utf-8")
    blocks = {b.split(":", 1)[0]: b for b in re.split(r"(?m)^(?=\S)", text) if b}
    order = ["schema", "id", "title", "notes", "flight", "turbulence", "derivatives"]
    order += [k for k in blocks if k not in order]
    body = "".join(blocks[k] for k in order).replace("speed: 244 m/s", "speed: 244 m/s  # TAS")
    path = folder / "reordered.yaml"
    path.write_text("# the same case, blocks reordered\n" + body, encoding="utf-8")
    assert path.read_bytes() != SAMPLE.read_bytes()
    return path


def rows_by_key(rows) -> dict:
    return {row.key: row for row in rows}


# --------------------------------------------------------------------------------------
# File to file
# --------------------------------------------------------------------------------------


def test_changed_derivative_lists_the_input_and_every_design_value_first(tmp_path):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    review = review_cases(SAMPLE, new)
    assert review.changed
    [row] = review.inputs
    assert (row.key, row.old, row.new, row.kind) == (
        "derivatives.Cm_alpha",
        "-1.03",
        "-0.9",
        "changed",
    )
    assert row.rel_change == pytest.approx(0.13 / 1.03, rel=1e-12)  # (−0.9 + 1.03)/1.03

    # Every design value of diff, changed or not, each old beside new as analyze() gives.
    design = rows_by_key(review.design)
    assert set(DESIGN_KEYS) <= set(design)
    a = dict(leaves(analyze(load_case(SAMPLE)).to_dict()))
    b = dict(leaves(analyze(load_case(new)).to_dict()))
    for key, row in design.items():
        assert (row.old, row.new) == (a[key], b[key]), key
        if row.kind == "changed":
            assert row.change == pytest.approx(b[key] - a[key], rel=1e-12, abs=1e-300)
            assert row.rel_change == pytest.approx((b[key] - a[key]) / abs(a[key]), rel=1e-12)
    # C_mα acts on the short period only: the continuous Δn changes, Pratt's K_g does not.
    assert design["design.delta_n"].kind == "changed"
    assert design["discrete.delta_n"].kind == "same"
    assert design["lateral.A_bar_N_per_mps"].kind == "same"
    # Other results: what changed besides the design values, without them.
    others = {row.key for row in review.results}
    assert "longitudinal.derivatives.M_w" in others and "longitudinal.zeta" in others
    assert not others & set(design) and "warnings" not in others
    assert rows_by_key(review.results)["longitudinal.derivatives.M_w"].unit == "1/(m·s)"
    assert review.flags == ()  # K_g still governs Δn, and the governing Δn did not rise
    assert review.summary().startswith("paper-sample: 1 input changed, ")
    assert review.summary().endswith("no flags")


def test_comments_and_key_order_only_is_no_change_in_inputs_or_results(tmp_path):
    review = review_cases(SAMPLE, reordered(tmp_path))
    assert not review.changed
    assert review.old.sha256 != review.new.sha256  # different files, the same case
    assert review.inputs == () and review.results == () and review.flags == ()
    assert review.messages == ()
    assert {row.kind for row in review.design} == {"same"}
    assert review.summary() == f"paper-sample: {NO_CHANGE}"
    assert NO_CHANGE == "no change in inputs or results"


def test_a_unit_rewrite_of_the_same_value_is_listed_but_not_a_change(tmp_path):
    new = edited(tmp_path, "kt.yaml", ("speed: 244 m/s", f"speed: {KT_EXACT}"))
    review = review_cases(SAMPLE, new)
    assert not review.changed
    [row] = review.rewritten
    assert (row.key, row.old, row.new, row.kind) == (
        "flight.speed",
        "244 m/s",
        KT_EXACT,
        "rewritten",
    )
    assert row.old_si == row.new_si == pytest.approx(244.0, rel=1e-15) and row.unit == "m/s"


def test_the_review_names_the_files_as_given_and_keeps_their_bytes(tmp_path):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    review = review_cases(SAMPLE, new)
    assert review.old.label == str(SAMPLE) and review.new.label == str(new)
    assert review.old.data == SAMPLE.read_bytes() and review.new.data == new.read_bytes()
    assert review.old.results.case.source == SAMPLE.name
    assert (review.old.origin, review.old.git, review.new.file_name) == ("file", None, "new.yaml")


# --------------------------------------------------------------------------------------
# Flags
# --------------------------------------------------------------------------------------


def test_a_larger_tail_lift_slope_swaps_the_governing_tail_load_and_raises_it(tmp_path):
    new = edited(tmp_path, "tail.yaml", ("lift_curve_slope: 3.0", "lift_curve_slope: 5.0"))
    review = review_cases(SAMPLE, new)
    old = review.old.results
    # Table 2 by hand from the old values: μ_gt ∝ 1/a_t, K_gt = 0.88 μ/(5.3 + μ),
    # Y_VT ∝ a_t K_gt (U_de, q and S_t unchanged).
    mu = old.discrete.mu_gt * 3.0 / 5.0
    k_gt = 0.88 * mu / (5.3 + mu)
    y_discrete = old.discrete.Y_vt_N * (5.0 / 3.0) * k_gt / old.discrete.K_gt
    y_continuous = old.lateral.A_bar_N_per_mps * old.design.U_sigma_mps  # unchanged
    assert old.discrete.Y_vt_N < y_continuous < y_discrete  # continuous governed, then Pratt
    assert review.new.results.discrete.Y_vt_N == pytest.approx(y_discrete, rel=1e-12)

    kinds = [(f.kind, f.keys) for f in review.flags]
    assert kinds == [
        ("method", ("design.Y_vt_N", "discrete.Y_vt_N")),
        ("limit", ("design.Y_vt_N", "discrete.Y_vt_N")),
    ]
    method, limit = review.flags
    assert "continuous turbulence" in method.message and "Pratt discrete gust" in method.message
    assert f"{y_discrete:.0f} N" in limit.message
    assert f"{100 * (y_discrete / y_continuous - 1):+.3g}%" in limit.message
    tail = review.governing[1]
    assert (tail.old_method.name, tail.new_method.name) == ("continuous", "discrete")
    design = rows_by_key(review.design)
    assert design["discrete.Y_vt_N"].flags == (1, 2) and design["design.Y_vt_N"].flags == (1, 2)
    assert design["design.delta_n"].flags == ()
    assert "2 flags: Y_VT now governed by the Pratt discrete gust" in review.summary()


def test_the_method_that_governs_and_its_ties():
    values = {"design.delta_n": 2.09, "discrete.delta_n": 2.88, "tuned_gust.delta_n": 3.1}
    method, value = governing_method(values, "delta_n")
    assert (method.name, value) == ("tuned", 3.1)
    # Equal to 1e-12: the earlier method of METHODS keeps it (no flag from round-off).
    method, _ = governing_method(
        {"design.delta_n": 2.0, "discrete.delta_n": 2.0 + 1e-13}, "delta_n"
    )
    assert method.name == "continuous"
    assert governing_method({"design.Y_vt_N": None}, "Y_vt_N") == (None, None)


def test_tuned_gust_when_present_can_take_over_the_normal_load_factor():
    old = {"design.delta_n": 2.09, "discrete.delta_n": 2.88}
    new = {**old, "tuned_gust.delta_n": 3.2, "tuned_gust.n_limit_pos": 4.2,
           "tuned_gust.n_limit_neg": -2.2}  # fmt: skip
    old |= {"discrete.n_limit_pos": 3.88, "discrete.n_limit_neg": -1.88}
    flags = review_flags(old, new)
    assert [f.kind for f in flags] == ["method", "limit"]
    assert flags[0].keys == ("discrete.delta_n", "tuned_gust.delta_n")
    assert "tuned discrete gust (25.341(a))" in flags[0].message
    assert "+3.88/-1.88 g → +4.2/-2.2 g" in flags[1].message  # the limit load factors


def test_a_lower_governing_load_is_not_a_limit_flag():
    old = {"design.delta_n": 2.09, "discrete.delta_n": 2.88, "design.Y_vt_N": 3.1e4}
    new = {"design.delta_n": 2.5, "discrete.delta_n": 2.80, "design.Y_vt_N": 3.1e4}
    assert review_flags(old, new) == ()
    assert review_flags(old, old) == ()


def test_a_negative_limit_load_factor_crossing_zero_g_is_flagged():
    old = {"design.delta_n": 0.9, "design.n_limit_pos": 1.9, "design.n_limit_neg": 0.1}
    new = {"design.delta_n": 1.1, "design.n_limit_pos": 2.1, "design.n_limit_neg": -0.1}
    kinds = {f.kind: f for f in review_flags(old, new)}
    assert set(kinds) == {"limit", "sign"}
    assert kinds["sign"].keys == ("design.n_limit_neg",)
    assert "now reaches a negative load factor" in kinds["sign"].message
    back = {f.kind: f for f in review_flags(new, old)}
    assert set(back) == {"sign"} and "no longer reaches" in back["sign"].message


def test_a_gust_load_factor_crossing_the_manoeuvring_limit_is_flagged_both_ways():
    old = {"discrete.n_limit_pos": 3.63, "discrete.n_limit_neg": -1.63,
           "flight_envelope.load_factors.positive": 3.8,
           "flight_envelope.load_factors.negative": -1.52}  # fmt: skip
    new = {**old, "discrete.n_limit_pos": 3.87, "discrete.n_limit_neg": -1.87}
    up = [f for f in review_flags(old, new) if f.kind == "manoeuvre"]
    assert [f.keys for f in up] == [
        ("discrete.n_limit_pos", "flight_envelope.load_factors.positive")
    ]  # the negative side was beyond n_2 = -1.52 in both revisions: no crossing
    assert "now exceeds the positive limit manoeuvring load factor n_1" in up[0].message
    assert "the gust sets the positive limit load" in up[0].message
    down = [f for f in review_flags(new, old) if f.kind == "manoeuvre"]
    assert len(down) == 1 and "no longer exceeds" in down[0].message
    # the limit itself may move: a lower n_2 the old gust did not reach
    lower = {**old, "flight_envelope.load_factors.negative": -1.7}
    neg = [f for f in review_flags(old, lower) if f.kind == "manoeuvre"]
    assert [f.keys[0] for f in neg] == ["discrete.n_limit_neg"]
    assert "no longer exceeds the negative" in neg[0].message
    # without the V-n block in both revisions there is nothing to cross
    bare = {k: v for k, v in old.items() if not k.startswith("flight_envelope")}
    assert [f for f in review_flags(bare, new) if f.kind == "manoeuvre"] == []


def test_a_steeper_lift_curve_takes_the_singles_gust_past_its_3_8_g(tmp_path):
    """utility-single-us: C_Lα 4.41 -> 4.9 /rad raises the Pratt gust's n = 1 + Δn above
    the category's limit manoeuvring load factor, 3.8 g (23.337(a)(1): n = 2.1 +
    24,000/(W + 10,000) need not be more than 3.8; W = 2,200 lb gives 3.97, so 3.8)."""
    from tests.conftest import CASES

    base = CASES / "utility-single-us.yaml"
    new = tmp_path / "steeper.yaml"
    text = base.read_text(encoding="utf-8")
    assert text.count("CL_alpha: 4.41") == 1
    new.write_text(text.replace("CL_alpha: 4.41", "CL_alpha: 4.9"), encoding="utf-8")
    review = review_cases(base, new)
    n_old = review.old.results.discrete.n_limit_pos
    n_new = review.new.results.discrete.n_limit_pos
    assert 2.1 + 24_000 / (2_200 + 10_000) > 3.8
    assert review.new.results.flight_envelope.load_factors.positive == 3.8
    assert n_old < 3.8 < n_new
    flags = [f for f in review.flags if f.kind == "manoeuvre"]
    assert [f.keys[0] for f in flags] == ["discrete.n_limit_pos"]


def test_unchanged_design_values_show_no_relative_change(tmp_path):
    """β_max truncates only the N0 integrals (Eqs. 22, 23): Ā (untruncated R_0, R_2, R_4)
    and so the continuous Δn come out equal to rounding, the discrete values exactly.
    Their rows say 0, not the rounding residue of two equal analyses."""
    new = edited(tmp_path, "b.yaml", ("beta_max: 10", "beta_max: 12"))
    rows = rows_by_key(review_cases(SAMPLE, new).design)
    keys = ("design.delta_n", "design.n_limit_pos", "design.Y_vt_N", "discrete.delta_n")
    for key in keys:
        assert rows[key].kind == "same"
        assert rows[key].rel_change == 0.0 and rows[key].change == 0.0


def test_an_operating_point_leaving_the_papers_charts_is_flagged(tmp_path):
    # a k0 = a c̄ω0/(2U): a = 0.8 gives 0.0289; a = 12 gives 12/0.8 times that, past 0.4.
    new = edited(tmp_path, "a.yaml", ("vertical: 0.8", "vertical: 12.0"))
    review = review_cases(SAMPLE, new)
    ak0_old = review.old.results.longitudinal.ak0
    assert ak0_old * 12.0 / 0.8 == pytest.approx(review.new.results.longitudinal.ak0, rel=1e-12)
    assert ak0_old * 12.0 / 0.8 > 0.4 > ak0_old
    chart = [f for f in review.flags if f.kind == "chart-range"]
    assert [f.keys for f in chart] == [("longitudinal.ak0",)]
    assert "outside the paper's charts (0.004 to 0.4)" in chart[0].message
    assert rows_by_key(review.results)["longitudinal.ak0"].flags == (
        review.flags.index(chart[0]) + 1,
    )
    # The notice of the new revision appeared.
    appeared = [m for m in review.messages if m.status == "appeared"]
    assert [(m.kind, "ak0" in m.text) for m in appeared] == [("notice", True)]


# --------------------------------------------------------------------------------------
# Warnings and notices
# --------------------------------------------------------------------------------------


def test_a_warning_that_disappears_is_listed(tmp_path):
    new = edited(
        tmp_path,
        "k.yaml",
        ("    arm: 5.4 m\n", "    arm: 5.4 m\n    yaw_radius_of_gyration: 2.98 m\n"),
    )
    review = review_cases(SAMPLE, new)
    [gone] = review.messages
    assert (gone.kind, gone.status) == ("warning", "disappeared")
    assert "yaw_radius_of_gyration" in gone.text
    # kept in both revisions: only the sample's notice that its two bases are different
    # editions of Part 25 (issue 12)
    assert [text for _, text in review.kept_messages if "different editions" not in text] == []
    [row] = review.inputs
    assert (row.key, row.kind, row.new) == (
        "aircraft.vertical_tail.yaw_radius_of_gyration",
        "added",
        "2.98 m",
    )


# --------------------------------------------------------------------------------------
# Curves and errors
# --------------------------------------------------------------------------------------


def test_overlay_curves_are_each_revisions_own(tmp_path):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    review = review_cases(SAMPLE, new)
    overlay = overlay_curves(review)
    for side, path in ((0, SAMPLE), (1, new)):
        results = analyze(load_case(path))
        s = curves.spectra_curves(results)
        np.testing.assert_array_equal(overlay.spectra[side].phi_n, s.phi_n)
        np.testing.assert_array_equal(overlay.spectra[side].phi_y, s.phi_y)
        n0 = curves.n0_curves(results)
        np.testing.assert_array_equal(
            overlay.n0[side].N0_per_s["longitudinal"], n0.N0_per_s["longitudinal"]
        )
        assert overlay.n0_at_beta_max[side]["longitudinal"] == results.longitudinal.N0_per_s
    assert not np.array_equal(overlay.spectra[0].phi_n, overlay.spectra[1].phi_n)
    bars = {(b.key, b.method.name): b for b in overlay.design}
    assert set(bars) == {("delta_n", "continuous"), ("delta_n", "discrete"),
                         ("Y_vt_N", "continuous"), ("Y_vt_N", "discrete")}  # fmt: skip
    assert bars[("delta_n", "continuous")].old == review.old.results.design.delta_n
    assert bars[("delta_n", "continuous")].new == review.new.results.design.delta_n


def test_design_values_start_with_diffs_design_keys():
    keys = [key for key, _, _ in DESIGN_VALUES]
    assert set(DESIGN_KEYS) <= set(keys) and len(keys) == len(set(keys))
    assert all(label and unit for _, label, unit in DESIGN_VALUES)


def test_a_results_file_is_refused(tmp_path):
    from gustreport.output.serialize import results_yaml

    path = tmp_path / "results.yaml"
    path.write_text(results_yaml(analyze(load_case(SAMPLE))), encoding="utf-8")
    with pytest.raises(CaseError, match="a results file: a review compares two case files"):
        review_cases(path, SAMPLE)


def test_an_invalid_old_revision_is_named_by_its_label(tmp_path):
    bad = edited(tmp_path, "bad.yaml", ("wing_area: 31.8 m^2", "wing_aera: 31.8 m^2"))
    with pytest.raises(CaseError) as info:
        review_cases(bad, SAMPLE, old_label="HEAD~1:cases/paper-sample.yaml")
    assert str(info.value).startswith("HEAD~1:cases/paper-sample.yaml: aircraft.wing_aera")


def test_a_file_edited_during_the_review_is_an_input_error(tmp_path, monkeypatch):
    new = edited(tmp_path, "new.yaml", ("Cm_alpha: -1.03", "Cm_alpha: -0.9"))
    real = review_module.diff_cases

    def edit_then_diff(a, b):
        new.write_text(new.read_text(encoding="utf-8") + "# edited\n", encoding="utf-8")
        return real(a, b)

    monkeypatch.setattr(review_module, "diff_cases", edit_then_diff)
    with pytest.raises(CaseError, match="changed while it was being reviewed"):
        review_cases(SAMPLE, new)
