"""windborne.sweep(): the flights of wb_sweep for the same options, bit for bit."""
import csv
import json

import numpy as np
import pytest

import windborne


def read_csv_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[k]) for r in rows[1:]]) for k, name in enumerate(rows[0])}


def test_sweep_flights_equal_wb_sweep_flight_files(run_tool, tmp_path):
    out = run_tool("wb_sweep", "--alpha0-list", "60,-30", "--duration", "1.5", "--jobs", "2", "--wind", "25",
                   "--out", tmp_path)
    assert out.returncode == 0, out.stderr

    flights = windborne.sweep(alpha0_list=[60, -30], duration=1.5, jobs=2, wind=25)

    assert [f.summary["inputs"]["alpha0_deg"] for f in flights] == [-30, 60]  # ascending, as wb_sweep
    for f in flights:
        stem = tmp_path / f"flight_a{f.summary['inputs']['alpha0_deg']}"
        with open(f"{stem}_summary.json") as fh:
            summary = json.load(fh)
        assert f.summary["command_line"] == "wb_sweep --alpha0-list 60,-30 --duration 1.5 --jobs 2 --wind 25"
        # the version is each binary's own build (equal when they are built together)
        assert f.summary["version"] == windborne.__version__ and summary["version"]
        for key in ("command_line", "version"):
            summary[key] = f.summary[key]
        assert json.dumps(f.summary) == json.dumps(summary)
        expected = read_csv_columns(f"{stem}_traj.csv")
        assert list(f.trajectory) == list(expected)
        for name, column in expected.items():
            np.testing.assert_array_equal(f.trajectory[name], column, err_msg=name)


def test_sweep_flight_equals_fly_at_the_same_alpha0():
    (swept,) = windborne.sweep(alpha0_list=[45], duration=1.0)
    single = windborne.fly(alpha0=45, duration=1.0)
    for name, column in single.trajectory.items():
        np.testing.assert_array_equal(swept.trajectory[name], column, err_msg=name)
    assert swept.summary["impact"] == single.summary["impact"]


@pytest.mark.parametrize("options, args", [
    (dict(alpha0_list=[31]), ["--alpha0-list", "31"]),
    (dict(alpha0_list="30,30"), ["--alpha0-list", "30,30"]),
    (dict(jobs=0), ["--jobs", "0"]),
])
def test_bad_sweep_option_raises_value_error_with_wb_sweep_message(options, args, run_tool, tmp_path):
    out = run_tool("wb_sweep", *args, "--out", tmp_path / "sweep")
    assert out.returncode == 2
    with pytest.raises(ValueError) as error:
        windborne.sweep(**options)
    assert "wb_sweep: " + str(error.value) == out.stderr.strip()


def test_sweep_refuses_the_swept_and_fixed_options():
    for name in ("alpha0", "yaw", "every"):
        with pytest.raises(ValueError, match=f"^unknown option --{name}:"):
            windborne.sweep(**{name: 1})
