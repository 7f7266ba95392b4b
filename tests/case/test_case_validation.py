"""Every case-file rule, each with a deliberately bad case file.

For each: exit status 2, a message naming the file, the key and what was expected,
no traceback, and nothing written under the output folder.
"""

from __future__ import annotations

import time

import pytest

from tests.conftest import del_key, files_under, sample_doc, set_key, write_case

SAMPLE_TEXT_SPEED = "  speed: 244 m/s\n"


def bad(**edits):
    doc = sample_doc()
    for dotted, value in edits.items():
        dotted = dotted.replace("__", ".")
        if value is DELETE:
            del_key(doc, dotted)
        else:
            set_key(doc, dotted, value)
    return doc


DELETE = object()

CASES = {
    # id: (document, key in message, fragments that must appear)
    "bare-number": (
        bad(aircraft__wing_area=31.8),
        "aircraft.wing_area",
        ["bare number", "area", "31.8 m^2"],
    ),
    "wrong-dimension": (bad(flight__speed="244 m"), "flight.speed", ["not a speed", "244 m"]),
    "unknown-unit": (bad(flight__speed="244 furlongz/s"), "flight.speed", ["unknown unit"]),
    "not-a-quantity": (bad(aircraft__span="wide"), "aircraft.span", ["number followed by a unit"]),
    "unknown-key": (
        bad(aircraft__wing_aera="31.8 m^2"),
        "aircraft.wing_aera",
        ["unknown key", "did you mean 'wing_area'"],
    ),
    "unknown-top-key": (bad(turbulance={}), "turbulance", ["did you mean 'turbulence'"]),
    "mass-and-weight": (
        bad(aircraft__weight="77300 N"),
        "aircraft.mass",
        ["exactly one of mass and weight", "both"],
    ),
    "no-mass": (bad(aircraft__mass=DELETE), "aircraft.mass", ["neither"]),
    "weight-in-lb": (
        bad(aircraft__mass=DELETE, aircraft__weight="17000 lb"),
        "aircraft.weight",
        ["not a force", "lbf"],
    ),
    "no-density-or-altitude": (
        bad(flight__density=DELETE, flight__altitude=DELETE),
        "flight.density",
        ["density or altitude"],
    ),
    "negative-span": (bad(aircraft__span="-13.6 m"), "aircraft.span", ["must be positive"]),
    "zero-chord": (bad(aircraft__mean_chord="0 m"), "aircraft.mean_chord", ["must be positive"]),
    "nan-derivative": (bad(derivatives__Cm_q=float("nan")), "derivatives.Cm_q", ["finite"]),
    "inf-derivative": (bad(derivatives__CL_alpha=float("inf")), "derivatives.CL_alpha", ["finite"]),
    "derivative-with-unit": (
        bad(derivatives__CL_alpha="5.17 /rad"),
        "derivatives.CL_alpha",
        ["plain number"],
    ),
    "bool-derivative": (bad(derivatives__Cn_r=True), "derivatives.Cn_r", ["plain number"]),
    "speed-point": (
        bad(flight__speed_point="VE"),
        "flight.speed_point",
        ["not an accepted value", "'VB', 'VC' or 'VD'"],
    ),
    "id-traversal": (bad(id="../evil"), "id", ["safe case id", "../evil"]),
    "id-upper": (bad(id="Paper"), "id", ["safe case id"]),
    "id-slash": (bad(id="a/b"), "id", ["safe case id"]),
    "id-empty": (bad(id=""), "id", ["safe case id"]),
    "id-number": (bad(id=12), "id", ["safe case id"]),
    "schema": (bad(schema="gustreport/case/v0"), "schema", ["unknown schema", "v1"]),
    "no-schema": (bad(schema=DELETE), "schema", ["missing"]),
    "missing-derivative": (
        bad(derivatives__Cm_q=DELETE),
        "derivatives.Cm_q",
        ["required key is missing"],
    ),
    "block-not-mapping": (bad(aircraft=5), "aircraft", ["mapping"]),
    "unstable-pitch": (
        bad(derivatives__Cm_alpha=1.03),
        "derivatives.Cm_alpha",
        ["statically unstable", "short period"],
    ),
    "unstable-yaw": (
        bad(derivatives__Cn_beta=-0.2),
        "derivatives.Cn_beta",
        ["statically unstable", "flat-yaw"],
    ),
    "undamped-yaw": (
        bad(derivatives__Cn_r=0.0, derivatives__CY_beta=0.0),
        "derivatives.Cn_r, derivatives.CY_beta",
        ["not damped"],
    ),
    "divergent-R6": (
        bad(turbulence__attenuation={"vertical": 0.0, "lateral": 0.8}, turbulence__beta_max=None),
        "turbulence.attenuation.vertical",
        ["R_6 diverges", "finite beta_max"],
    ),
    "negative-attenuation": (
        bad(turbulence__attenuation={"vertical": -0.1, "lateral": 0.8}),
        "turbulence.attenuation.vertical",
        [">= 0"],
    ),
    "zero-beta-max": (bad(turbulence__beta_max=0), "turbulence.beta_max", ["> 0"]),
    "altitude-range": (
        bad(flight__density=DELETE, flight__altitude="200 km"),
        "flight.altitude",
        ["outside the standard atmosphere"],
    ),
    "discrete-basis": (
        bad(regulation__discrete="far99"),
        "regulation.discrete",
        ["'far23' or 'far25-1965'"],
    ),
    "amdt-141-needs-profile": (
        bad(regulation__continuous="far25-amdt-25-141"),
        "regulation.flight_profile",
        ["F_g", "R1, R2 and Z_mo"],
    ),
    # found in review: inputs that once crashed, hung or rescaled silently
    "huge-integer": (bad(derivatives__CL_alpha=10**400), "derivatives.CL_alpha", ["too large"]),
    "overflowing-speed": (bad(flight__speed="1e300 m/s"), "flight.speed", ["overflows"]),
    "zero-tail-slope": (
        bad(derivatives__vertical_tail__CY_beta=0.0),
        "derivatives.vertical_tail.CY_beta",
        ["side-force slope is zero"],
    ),
    "negative-lift-slope": (bad(derivatives__CL_alpha=-5.17), "derivatives.CL_alpha", ["> 0"]),
    "unit-power-tower": (
        bad(aircraft__mean_chord="2.6 ft^(2^(2^(2^(2^(2^2)))))/ft"),
        "aircraft.mean_chord",
        ["not a number followed by a unit"],
    ),
    "unit-division-by-zero": (
        bad(aircraft__mean_chord="2.6 m^(1/0)"),
        "aircraft.mean_chord",
        ["not a number followed by a unit"],
    ),
    "dimensionless-unit": (bad(flight__speed="244 m/s/deg"), "flight.speed", ["dimensionless deg"]),
    "percent-unit": (
        bad(aircraft__span="13.6 m*percent"),
        "aircraft.span",
        ["dimensionless percent"],
    ),
    "fraction-R1": (
        bad(
            regulation__continuous="far25-amdt-25-141",
            regulation__flight_profile={"R1": 1.5, "R2": 0.8, "Z_mo": "41000 ft"},
        ),
        "regulation.flight_profile.R1",
        ["fraction"],
    ),
    "extreme-Cm_alpha": (
        bad(derivatives__Cm_alpha=-1e30),
        "derivatives.Cm_alpha",
        ["no finite answer"],
    ),
    "extreme-Cn_beta": (
        bad(derivatives__Cn_beta=1e200),
        "derivatives.Cn_beta",
        ["no finite answer"],
    ),
    "extreme-attenuation": (
        bad(turbulence__attenuation={"vertical": 1e30, "lateral": 0.8}),
        "turbulence.attenuation.vertical",
        ["no finite answer", "ak0"],
    ),
    "extreme-tail-arm": (
        bad(aircraft__vertical_tail__arm="1e-200 m"),
        "aircraft.vertical_tail.arm",
        ["no finite answer"],
    ),
    "Z_mo-too-high": (
        bad(
            regulation__continuous="far25-amdt-25-141",
            regulation__flight_profile={"F_g": 0.9, "Z_mo": "300000 ft"},
        ),
        "regulation.flight_profile.Z_mo",
        ["250,000 ft"],
    ),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_case_is_rejected(name, tmp_path, run_cli):
    doc, key, fragments = CASES[name]
    path = write_case(tmp_path, doc)
    out = tmp_path / "out"
    status, _, stderr = run_cli("run", path, "--out", out, "--no-pdf")
    assert status == 2
    assert str(path) in stderr, stderr
    assert key, name  # every rule names its key
    assert f"error: {path}: {key}" in stderr, stderr  # the key right after the file
    for fragment in fragments:
        assert fragment in stderr, (fragment, stderr)
    assert "Traceback" not in stderr
    assert files_under(out) == [] if out.exists() else True


TEXT_CASES = {
    "duplicate-key": (
        lambda t: t.replace(SAMPLE_TEXT_SPEED, SAMPLE_TEXT_SPEED + "  speed: 250 m/s\n"),
        ["'speed' is given twice", "line"],
    ),
    "alias": (
        lambda t: t.replace("  span: 13.6 m", "  span: &s 13.6 m\n  mean_chord_x: *s"),
        ["anchors", "not allowed"],
    ),
    "not-yaml": (lambda t: "aircraft: [1, 2\n", ["not valid YAML"]),
    "two-documents": (lambda t: t + "---\n" + t, ["2 YAML documents"]),
    "top-level-list": (lambda t: "- 1\n- 2\n", ["top level is not a mapping"]),
    "mapping-as-key": (lambda t: t + "? {a: 1}\n: 1\n", ["key must be a plain name"]),
}


@pytest.mark.parametrize("name", sorted(TEXT_CASES))
def test_bad_yaml_text_is_rejected(name, tmp_path, run_cli):
    from tests.conftest import SAMPLE

    edit, fragments = TEXT_CASES[name]
    text = edit(SAMPLE.read_text())
    path = write_case(tmp_path, text)
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    assert status == 2
    assert str(path) in stderr
    for fragment in fragments:
        assert fragment in stderr, (fragment, stderr)
    assert not (tmp_path / "out").exists() or files_under(tmp_path / "out") == []


def test_alias_expansion_bomb_fails_fast(tmp_path, run_cli):
    lines = ["a0: &a0 [lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    for i in range(1, 12):
        lines.append(f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]")
    path = write_case(tmp_path, "\n".join(lines) + "\n")
    start = time.perf_counter()
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out")
    assert time.perf_counter() - start < 2.0
    assert status == 2
    assert "not allowed in case files" in stderr


@pytest.mark.parametrize(
    "data, fragment",
    [
        (bytes(range(256)) * 4, "NUL bytes"),
        (b"\xff\xfe\x80\x81 binary junk \xc3\x28", "not UTF-8"),
        (b"x" * 1_000_001, "larger than"),
    ],
)
def test_binary_and_oversize_files_fail_fast(data, fragment, tmp_path, run_cli):
    path = tmp_path / "junk.yaml"
    path.write_bytes(data)
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out")
    assert status == 2
    assert fragment in stderr and str(path) in stderr


def test_missing_file(tmp_path, run_cli):
    status, _, stderr = run_cli("run", tmp_path / "nope.yaml", "--out", tmp_path / "out")
    assert status == 2
    assert "nope.yaml" in stderr and "cannot read" in stderr


def test_good_cases_still_run_beside_a_bad_one(tmp_path, run_cli):
    good = write_case(tmp_path, sample_doc(), "good.yaml")
    broken = write_case(tmp_path, bad(id="second", aircraft__span=13.6), "bad.yaml")
    other = write_case(tmp_path, bad(id="third"), "third.yaml")
    out = tmp_path / "out"
    status, _, stderr = run_cli("run", good, broken, other, "--out", out, "--no-pdf")
    assert status == 2
    assert (out / "paper-sample" / "results.yaml").is_file()
    assert (out / "third" / "results.yaml").is_file()
    assert not (out / "second").exists()
    assert "bad.yaml" in stderr and "aircraft.span" in stderr


def test_duplicate_id_in_one_run(tmp_path, run_cli):
    """Both files are refused (not the second only): which revision the folder should
    describe is the user's decision. Each error names both files."""
    a = write_case(tmp_path, sample_doc(), "a.yaml")
    b = write_case(tmp_path, sample_doc(), "b.yaml")
    status, _, stderr = run_cli("run", a, b, "--out", tmp_path / "out", "--no-pdf")
    assert status == 2
    errors = [line for line in stderr.splitlines() if line.startswith("error: ")]
    assert [e.split(": ")[1] for e in errors] == [str(a), str(b)]
    for e in errors:
        assert "'paper-sample' is used by 2 files" in e and str(a) in e and str(b) in e
    assert not (tmp_path / "out" / "paper-sample").exists()


def test_internal_error_exits_1(tmp_path, run_cli, monkeypatch):
    import gustreport.commands.pipeline as pipeline

    def boom(case):
        raise RuntimeError("deliberate")

    monkeypatch.setattr(pipeline, "analyze", boom)
    path = write_case(tmp_path, sample_doc())
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out", "--no-pdf")
    assert status == 1
    assert "internal error" in stderr and "deliberate" in stderr


def test_invalid_rerun_keeps_previous_outputs(tmp_path, run_cli):
    out = tmp_path / "out"
    path = write_case(tmp_path, sample_doc())
    assert run_cli("run", path, "--out", out, "--no-pdf")[0] == 0
    before = (out / "paper-sample" / "results.yaml").read_bytes()
    write_case(tmp_path, bad(derivatives__Cm_alpha=1.5))
    assert run_cli("run", path, "--out", out, "--no-pdf")[0] == 2
    assert (out / "paper-sample" / "results.yaml").read_bytes() == before
    assert [p.name for p in out.iterdir()] == ["paper-sample"]


def test_all_problems_of_a_file_are_listed_misspelling_first(tmp_path, run_cli):
    doc = sample_doc()
    doc["aircraft"]["wing_aera"] = doc["aircraft"].pop("wing_area")
    doc["flight"]["speed"] = 244
    path = write_case(tmp_path, doc)
    status, _, stderr = run_cli("run", path, "--out", tmp_path / "out")
    assert status == 2
    first, *rest = stderr.strip().splitlines()
    assert "aircraft.wing_aera: unknown key; did you mean 'wing_area'?" in first
    assert any("also: aircraft.wing_area: required key is missing" in r for r in rest)
    assert any("also: flight.speed: a bare number" in r for r in rest)


def test_bad_output_folder_is_an_input_error(tmp_path, run_cli):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    status, _, stderr = run_cli("run", write_case(tmp_path, sample_doc()), "--out", blocker,
                                "--no-pdf")  # fmt: skip
    assert status == 2 and "cannot write" in stderr and "Traceback" not in stderr


def test_results_only_rerun_of_a_changed_case_removes_stale_reports(tmp_path, run_cli):
    """A report must never describe another revision of the case than results.yaml."""
    out = tmp_path / "out"
    path = write_case(tmp_path, sample_doc())
    folder = out / "paper-sample"
    assert run_cli("run", path, "--out", out)[0] == 0
    assert run_cli("run", path, "--out", out, "--no-pdf", "--force")[0] == 0
    assert (folder / "report.pdf").exists()  # same revision, same results.yaml: kept
    doc = sample_doc()
    doc["flight"]["speed"] = "200 m/s"
    write_case(tmp_path, doc)
    assert run_cli("run", path, "--out", out, "--no-pdf")[0] == 0
    assert sorted(p.name for p in folder.iterdir()) == ["manifest.yaml", "results.yaml"]
