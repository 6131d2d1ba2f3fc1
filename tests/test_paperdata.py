"""The transcription of the paper's numbers (data/paper) and its loader (rotorlib.paper.data).

These tests check shape, units and internal consistency of the transcription, and spot-check
values that the paper states twice (a speed in rev/min and in Hz, a Table 5 boundary that the text
repeats): a typo in one copy shows up as a disagreement. Comparisons are exact for transcribed
numbers (they are copied, not computed); the only tolerances are for unit conversions of rounded
printed values, stated where they are used.
"""

from __future__ import annotations

import itertools
import math
import re
from collections import Counter

import pytest

from rotorlib import load_rotor
from rotorlib.errors import InputError
from rotorlib.paper import data as pd
from rotorlib.paper.data import paper_table, paper_tables, paper_value, table5

HEADERS = {
    "table1_rig": ["parameter", "value", "unit", "source", "note"],
    "table3_case2": ["parameter", "value", "unit", "source", "note"],
    "table2_case1": ["mode", "branch", "speed_rpm", "model", "frequency_hz", "source", "note"],
    "table4_case2": ["mode", "branch", "speed_rpm", "model", "frequency_hz", "source", "note"],
    "table5_simulation": ["loading", "speed_from_rpm", "speed_to_rpm", "from_inclusive",
                          "to_inclusive", "features", "synchronous", "category", "source", "note"],
    "table5_experiment": ["loading", "speed_from_rpm", "speed_to_rpm", "from_inclusive",
                          "to_inclusive", "features", "synchronous", "category", "source", "note"],
    "text_speeds": ["case_or_condition", "quantity", "value", "unit", "kind", "source", "note"],
}
ROWS = {"table1_rig": 31, "table3_case2": 26, "table2_case1": 36, "table4_case2": 16,
        "table5_simulation": 11, "table5_experiment": 13, "text_speeds": 105}

# Where each Table 5 half ends per loading condition, as printed. The shorter condition leaves a gap
# up to the other one's end (nothing printed there); the last row's note must say so.
TABLE5_START = 600
TABLE5_END = {("simulation", 1): 15000, ("simulation", 2): 16000,
              ("experiment", 1): 14064, ("experiment", 2): 14178}
TABLE5_GAPS = {("simulation", 1): (15000, 16000), ("experiment", 1): (14064, 14178)}

FEATURE = re.compile(r"^\d?f(r|n1|n2)([+-]\d?f(r|n1|n2))*$")


# -------------------------------------------------------------------------------------------------
# Every file
# -------------------------------------------------------------------------------------------------

def test_the_tables_are_the_expected_files():
    assert paper_tables() == sorted(HEADERS)


@pytest.mark.parametrize("name", sorted(HEADERS))
def test_columns_row_counts_and_sources(name):
    rows = paper_table(name)
    assert len(rows) == ROWS[name]
    for row in rows:
        assert list(row) == HEADERS[name]
        assert row["source"].strip(), row
        # every column but note is filled in
        assert all(v != "" for k, v in row.items() if k != "note"), row


def test_loader_accepts_csv_suffix_and_returns_fresh_copies():
    rows = paper_table("table2_case1.csv")
    rows[0]["frequency_hz"] = -1.0
    rows.clear()
    assert paper_table("table2_case1")[0]["frequency_hz"] == 13.79


def test_loader_types():
    t2 = paper_table("table2_case1")[0]
    assert type(t2["mode"]) is int and type(t2["speed_rpm"]) is int
    assert type(t2["frequency_hz"]) is float
    t5 = table5(1, "simulation")[0]
    assert type(t5["speed_from_rpm"]) is int and type(t5["from_inclusive"]) is bool
    assert type(t5["synchronous"]) is bool and type(t5["loading"]) is int
    assert type(paper_table("text_speeds")[0]["value"]) is float
    assert type(paper_table("table1_rig")[0]["value"]) is float


# -------------------------------------------------------------------------------------------------
# Loader errors
# -------------------------------------------------------------------------------------------------

def test_unknown_table_lists_the_tables():
    with pytest.raises(InputError) as err:
        paper_table("table6")
    msg = str(err.value)
    assert "'table6'" in msg and all(name in msg for name in HEADERS)


def test_unknown_case_lists_the_cases():
    with pytest.raises(InputError) as err:
        paper_value("case4", "whip_onset")
    msg = str(err.value)
    assert "'case4'" in msg and "case3_lmm" in msg and "lc2_exp" in msg


def test_unknown_quantity_lists_the_quantities_of_that_case():
    with pytest.raises(InputError) as err:
        paper_value("lc1_sim", "point_B")  # printed without a speed, so not transcribed
    msg = str(err.value)
    assert "'point_B'" in msg and "point_A" in msg and "point_E" in msg
    assert "whirl_frequency" not in msg  # only the quantities of lc1_sim


@pytest.mark.parametrize("lc, kind", [(0, "simulation"), (3, "experiment"), (True, "simulation"),
                                      (1, "sim"), (2, "Simulation")])
def test_table5_rejects_other_arguments(lc, kind):
    with pytest.raises(InputError, match="allowed"):
        table5(lc, kind)


@pytest.fixture
def scratch_paper_data(tmp_path, monkeypatch):
    """Point the loader at an empty folder (and forget cached files) for malformed-file tests."""
    monkeypatch.setattr(pd, "PAPER_DATA", tmp_path)
    pd._read.cache_clear()
    yield tmp_path
    pd._read.cache_clear()


def test_a_bad_cell_names_file_line_column_and_value(scratch_paper_data):
    text = "loading,synchronous,source\n1,yes,Table 5\n"
    (scratch_paper_data / "t.csv").write_text(text)
    with pytest.raises(InputError) as err:
        paper_table("t")
    assert str(err.value) == "t.csv: line 2: synchronous = 'yes': allowed: true or false"


def test_a_ragged_row_is_refused(scratch_paper_data):
    (scratch_paper_data / "t.csv").write_text("mode,source\n1,Table 2,extra\n")
    with pytest.raises(InputError, match=r"t\.csv: line 2: wrong number of cells"):
        paper_table("t")


# -------------------------------------------------------------------------------------------------
# Tables 1 and 3
# -------------------------------------------------------------------------------------------------

def _params(name):
    rows = paper_table(name)
    assert len({r["parameter"] for r in rows}) == len(rows), "parameter names repeat"
    return {r["parameter"]: r for r in rows}


def test_table1_spot_values_and_the_jn_typo():
    t1 = _params("table1_rig")
    assert [t1[f"m{i}"]["value"] for i in range(1, 6)] == [0.0439, 0.02343, 0.5919, 0.5919, 0.09633]
    assert t1["Jp2"]["value"] == 0.2929e-6 and t1["Jd5"]["value"] == 8.780e-6
    for k in ("Jp3", "Jp5"):
        assert "printed J_n" in t1[k]["note"]
    assert (t1["c"]["value"], t1["D"]["value"], t1["L"]["value"]) == (0.3, 25.0, 10.0)
    assert {t1[k]["unit"] for k in ("c", "D", "L")} == {"mm"}
    assert t1["k_blx"]["value"] == 2e8 and t1["c_bly"]["value"] == 2e3
    assert t1["rho"]["value"] == 7800


def test_table3_spot_values_and_the_impossible_inertias():
    t3 = _params("table3_case2")
    assert [t3[f"m{i}"]["value"] for i in range(1, 5)] == [0.07, 0.7, 0.7, 0.08]
    assert t3["Jd2"]["value"] == 3.6762e-3
    assert t3["L"]["value"] == 17.8 and t3["c"]["value"] == 0.152
    # kept as printed, flagged: a rigid body of revolution has Jd >= Jp / 2
    for i in (1, 4):
        assert t3[f"Jd{i}"]["value"] < t3[f"Jp{i}"]["value"] / 2
        assert "impossible" in t3[f"Jd{i}"]["note"]
    for i in (2, 3):
        assert t3[f"Jd{i}"]["value"] >= t3[f"Jp{i}"]["value"] / 2


def test_shipped_rig_description_carries_table1():
    """The rotor descriptions must not drift from the transcription (Table 1 in SI: mm -> m)."""
    t1 = {k: r["value"] for k, r in _params("table1_rig").items()}
    rig = load_rotor("data/rig.toml")
    pts = {p.node: p for p in rig.points}
    for i in range(1, 6):
        assert (pts[i].mass, pts[i].Jp, pts[i].Jd) == (t1[f"m{i}"], t1[f"Jp{i}"], t1[f"Jd{i}"])
    (b,) = rig.bearings
    assert (b.kxx, b.kyy, b.cxx, b.cyy) == (t1["k_blx"], t1["k_bly"], t1["c_blx"], t1["c_bly"])
    j = rig.journal
    # 1e-12 relative: only the mm -> m conversion rounds
    assert math.isclose(j.clearance, t1["c"] * 1e-3, rel_tol=1e-12)
    assert math.isclose(j.diameter, t1["D"] * 1e-3, rel_tol=1e-12)
    assert math.isclose(j.length, t1["L"] * 1e-3, rel_tol=1e-12)
    assert j.viscosity == t1["eta"] and rig.damping.ratios == (t1["xi1"], t1["xi2"])
    assert [u.me for u in rig.unbalances] == [t1["u1"], t1["u2"]]


def test_shipped_case2_description_carries_table3():
    t3 = {k: r["value"] for k, r in _params("table3_case2").items()}
    rotor = load_rotor("data/case2_muszynska.toml")
    pts = {p.node: p for p in rotor.points}
    for i in range(1, 5):
        assert (pts[i].mass, pts[i].Jp, pts[i].Jd) == (t3[f"m{i}"], t3[f"Jp{i}"], t3[f"Jd{i}"])
    j = rotor.journal
    assert math.isclose(j.clearance, t3["c"] * 1e-3, rel_tol=1e-12)
    assert math.isclose(j.length, t3["L"] * 1e-3, rel_tol=1e-12)
    assert rotor.bearings[0].kxx == t3["k_bearing"] * 1e6
    assert [u.me for u in rotor.unbalances] == [t3["u1_fig6b"], t3["u2_fig6b"]]


# -------------------------------------------------------------------------------------------------
# Tables 2 and 4
# -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("name, modes, models", [
    ("table2_case1", (1, 2, 3), ("FEM_ref45", "ANSYS", "LMM")),
    ("table4_case2", (1, 2), ("ANSYS", "LMM")),
])
def test_natural_frequency_tables_shape_and_whirl_order(name, modes, models):
    rows = paper_table(name)
    # modes x speeds x (two lines) x models
    assert len(rows) == len(modes) * 2 * 2 * len(models)
    count = Counter((r["mode"], r["speed_rpm"], r["model"]) for r in rows)
    assert set(count) == {(m, s, mo) for m in modes for s in (0, 4000) for mo in models}
    assert set(count.values()) == {2}
    for mode in modes:
        for model in models:
            pair = {s: [r for r in rows
                        if (r["mode"], r["speed_rpm"], r["model"]) == (mode, s, model)]
                    for s in (0, 4000)}
            # at rest the pair is degenerate: both lines equal, no branch
            assert [r["branch"] for r in pair[0]] == ["--", "--"]
            assert pair[0][0]["frequency_hz"] == pair[0][1]["frequency_hz"]
            # spinning: the lower line is BW, the upper FW, split around the rest value
            bw, fw = pair[4000]
            assert (bw["branch"], fw["branch"]) == ("BW", "FW")
            assert bw["frequency_hz"] <= pair[0][0]["frequency_hz"] <= fw["frequency_hz"]
    for r in rows:
        assert 0 < r["frequency_hz"] < 1000
        assert r["source"] == {"table2_case1": "Table 2", "table4_case2": "Table 4"}[name]


def test_table2_and_table4_spot_values():
    def f(name, mode, speed, model, branch):
        (r,) = [r for r in paper_table(name) if (r["mode"], r["speed_rpm"], r["model"], r["branch"])
                == (mode, speed, model, branch)]
        return r["frequency_hz"]

    assert f("table2_case1", 1, 4000, "FEM_ref45", "BW") == 13.59
    assert f("table2_case1", 2, 4000, "ANSYS", "FW") == 47.08
    assert f("table2_case1", 3, 4000, "LMM", "FW") == 125.71
    assert f("table2_case1", 3, 4000, "FEM_ref45", "BW") == 95.52
    assert f("table4_case2", 1, 4000, "LMM", "BW") == 19.64
    assert f("table4_case2", 2, 4000, "ANSYS", "FW") == 76.59
    # Sect. 3.2: "natural frequencies by LMM are slightly larger than those by ANSYS"
    lines: dict[tuple, list[float]] = {}
    for r in paper_table("table4_case2"):
        lines.setdefault((r["model"], r["mode"], r["speed_rpm"]), []).append(r["frequency_hz"])
    for mode in (1, 2):
        for speed in (0, 4000):
            lmm, ansys = lines["LMM", mode, speed], lines["ANSYS", mode, speed]
            assert all(a < b for a, b in zip(ansys, lmm, strict=True)), (mode, speed)


# -------------------------------------------------------------------------------------------------
# Table 5
# -------------------------------------------------------------------------------------------------

@pytest.mark.parametrize("kind, lc", sorted(TABLE5_END))
def test_table5_ranges_ordered_contiguous_and_covering(kind, lc):
    rows = table5(lc, kind)
    assert rows and all(r["source"] == f"Table 5 {kind}" for r in rows)
    assert rows[0]["speed_from_rpm"] == TABLE5_START and rows[0]["from_inclusive"]
    for r in rows:
        assert r["speed_from_rpm"] < r["speed_to_rpm"], r
        assert 0 <= r["speed_from_rpm"] and r["speed_to_rpm"] <= 20000
    for a, b in itertools.pairwise(rows):
        assert a["speed_to_rpm"] == b["speed_from_rpm"], (a, b)
        # exactly one side owns the boundary: both would overlap, neither would leave a hole
        assert a["to_inclusive"] != b["from_inclusive"], (a, b)
    assert rows[-1]["speed_to_rpm"] == TABLE5_END[kind, lc] and rows[-1]["to_inclusive"]
    if (kind, lc) in TABLE5_GAPS:
        lo, hi = TABLE5_GAPS[kind, lc]
        assert rows[-1]["speed_to_rpm"] == lo and TABLE5_END[kind, 3 - lc] == hi
        assert f"nothing is printed for {lo} < speed <= {hi}" in rows[-1]["note"]


@pytest.mark.parametrize("kind", ["simulation", "experiment"])
def test_table5_features_category_and_synchronous_flag(kind):
    for r in paper_table(f"table5_{kind}"):
        feats = r["features"].split("; ")
        assert all(FEATURE.match(f) for f in feats), r["features"]
        assert len(set(feats)) == len(feats), r["features"]
        n1, n2 = any("fn1" in f for f in feats), any("fn2" in f for f in feats)
        expected = {(True, True): "fn1+fn2", (True, False): "fn1", (False, True): "fn2",
                    (False, False): "synchronous"}[n1, n2]
        assert r["category"] == expected, r
        assert r["synchronous"] == (expected == "synchronous"), r
        assert "fr" in feats or not r["synchronous"]


def test_table5_typos_are_recorded():
    sim = table5(1, "simulation") + table5(2, "simulation")
    notes = {(r["loading"], r["speed_from_rpm"]): r["note"] for r in sim}
    assert "stray 'C'" in notes[1, 2730]
    assert "stray '8'" in notes[2, 2890]
    assert "'f_n1, f_n1" in notes[2, 9280] and "'f_r, f_r'" in notes[2, 9280]
    row = next(r for r in sim if (r["loading"], r["speed_from_rpm"]) == (2, 9280))
    assert row["features"] == "fn1; fr-3fn1; fr-2fn1; fr-fn1; fr; fr+fn1; fr+2fn1"


def test_table5_spot_values():
    lc2 = table5(2, "simulation")
    assert [(r["speed_from_rpm"], r["category"]) for r in lc2] == [
        (600, "synchronous"), (2890, "fn1"), (4300, "synchronous"), (9280, "fn1"),
        (11700, "fn1+fn2"), (13800, "synchronous"), (14100, "fn1+fn2")]
    assert lc2[-1]["features"] == "fn1; 2fn1; fr-3fn1; fr-2fn1; fr-2fn2; fr-fn2; fn2; fr"
    exp2 = table5(2, "experiment")
    assert [r["category"] for r in exp2][-2:] == ["fn2", "fn1+fn2"]
    # printed "11719 < w <= 14178"
    assert (exp2[-1]["from_inclusive"], exp2[-1]["to_inclusive"]) == (False, True)
    assert table5(1, "experiment")[1]["features"] == "fr; fn1; fr+fn1; 2fr; 3fr"


def _boundaries(lc, kind):
    rows = table5(lc, kind)
    return {r["speed_from_rpm"] for r in rows} | {r["speed_to_rpm"] for r in rows}


def test_table5_boundaries_the_text_repeats():
    """Boundaries that Sects. 3.3, 4.2, 5.1 and 5.2 state again agree with the table.

    Where they disagree, the notes say so; the last lines check that those really disagree.
    """
    sim1, sim2 = _boundaries(1, "simulation"), _boundaries(2, "simulation")
    exp1, exp2 = _boundaries(1, "experiment"), _boundaries(2, "experiment")
    # Case 3 is the condition-1 rotor: whirl read at 2730, whip locked until 3250
    assert paper_value("case3_lmm", "whirl_frequency_speed") in sim1
    assert paper_value("case3_lmm", "whip_lockup_to") in sim1
    for q in ("synchronous_from", "synchronous_to", "fn2_sharp_increase", "oil_whirl_from"):
        assert paper_value("lc2_sim", q) in sim2, q
    for q in ("first_turning_point", "second_turning_point", "third_turning_point"):
        assert paper_value("lc1_exp", q) in exp1, q
    for q in ("first_turning_point", "second_turning_point", "third_turning_point",
              "fourth_turning_point"):
        assert paper_value("lc2_exp", q) in exp2, q
    # the disagreements the notes record; 4453 is the table's condition-1 value
    assert paper_value("lc2_exp", "first_mode_whip_end") in exp1 - exp2
    resumed = next(r for r in table5(2, "experiment") if r["speed_from_rpm"] == 6914)
    assert resumed["speed_to_rpm"] == 7620 != paper_value("lc2_exp", "first_mode_whip_resume_to")
    assert paper_value("case3_lmm", "whip_onset") not in sim1  # 4700 vs the table's 4720


# -------------------------------------------------------------------------------------------------
# text_speeds.csv
# -------------------------------------------------------------------------------------------------

def test_text_speeds_units_kinds_ranges_and_unique_keys():
    rows = paper_table("text_speeds")
    cases = {"rig", "rig_linear", "case2_exp", "case2_sim", "case3_lmm", "case3_fem",
             "lc1_sim", "lc2_sim", "lc1_exp", "lc2_exp"}
    assert {r["case_or_condition"] for r in rows} == cases
    keys = Counter((r["case_or_condition"], r["quantity"]) for r in rows)
    assert max(keys.values()) == 1, [k for k, n in keys.items() if n > 1]
    for r in rows:
        assert re.fullmatch(r"[A-Za-z0-9_]+", r["quantity"]), r
        assert r["unit"] in {"rpm", "Hz"}, r
        assert r["kind"] in {"simulation", "experiment", "model"}, r
        if r["unit"] == "rpm":
            assert 0 < r["value"] <= 20000, r
        else:
            # the largest frequency stated is the 2000 Hz sampling rate
            assert 0 < r["value"] <= 2000, r
        if r["case_or_condition"].endswith("_exp") or r["case_or_condition"] == "rig":
            assert r["kind"] == "experiment", r
        if r["case_or_condition"].endswith(("_sim", "_lmm", "_fem")):
            assert r["kind"] == "simulation", r


def test_text_ranges_are_ordered():
    rows = {(r["case_or_condition"], r["quantity"]): r["value"] for r in paper_table("text_speeds")}
    for (case, q), v in rows.items():
        if q.endswith("_from"):
            assert v < rows[case, q.removesuffix("_from") + "_to"], (case, q)


def test_text_spot_values():
    assert paper_value("case2_exp", "first_balance_resonance") == 1769
    assert paper_value("case2_exp", "second_instability_onset") == 8700
    assert paper_value("case2_sim", "second_instability_onset") == 8400
    assert paper_value("case3_fem", "whip_onset") == 4500
    assert paper_value("lc1_sim", "point_C") == 3100
    assert paper_value("lc1_sim", "point_E") == 4500
    assert paper_value("lc2_sim", "second_mode_instability_from") == 12300
    assert paper_value("lc1_exp", "point_D") == 11720
    assert paper_value("lc2_exp", "amplitude_peak_7") == 11840
    assert paper_value("lc2_sim", "first_mode_whip_onset") == 3000  # Sect. 5.3
    assert paper_value("lc2_exp", "first_mode_whip_onset") == 2700  # Sect. 5.3
    assert paper_value("rig", "sampling_frequency") == 2000


def test_speeds_stated_in_both_units_agree():
    """The paper gives some values in rev/min and Hz; they must agree to the printed rounding."""
    pairs = [("case2_exp", "first_balance_resonance", 0.05),  # 29.5 Hz printed to 0.1 Hz
             ("case2_exp", "second_balance_resonance", 0.05),  # 71.8 Hz
             ("rig_linear", "first_natural_frequency_rpm", 0.05),  # 28.6 Hz
             ("rig_linear", "second_natural_frequency_rpm", 0.5)]  # 105 Hz printed to 1 Hz
    for case, q, tol in pairs:
        rpm = paper_value(case, q)
        hz_key = q + "_hz" if not q.endswith("_rpm") else q.removesuffix("_rpm")
        assert abs(rpm / 60 - paper_value(case, hz_key)) <= tol, (case, q)


def test_whirl_at_2730_is_half_speed():
    """Sect. 3.3 calls it half-speed whirl: 22.79 Hz at 2730 rev/min (45.5 Hz) is 0.5009 x."""
    whirl = paper_value("case3_lmm", "whirl_frequency")
    spin_hz = paper_value("case3_lmm", "whirl_frequency_speed") / 60
    # 1 %: the printed values have four significant figures
    assert abs(whirl / spin_hz - 0.5) < 0.005
