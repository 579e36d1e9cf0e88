"""windborne.fly(): the same flight as wb_flight for the same options, bit for bit.

Each case runs build/bin/wb_flight with the options as a command line and windborne.fly() with
them as keywords, then compares the trajectory CSV with .trajectory (every column exactly) and
the summary JSON with .summary (every key exactly; command_line records the tool's arguments).
"""
import csv
import json
import re

import numpy as np
import pytest

import windborne

CASES = {
    "defaults": {},
    "qs1_vector_option": dict(model="qs1", alpha0=-20.5, wind=15, v0=(1.5, 0, 0), every=7, duration=1.5),
    "qs3d_yawed_spinning": dict(model="qs3d", alpha0=45, yaw=20, omega0=[0.1, 0.2, 1.0], air_density=1.1, height=6),
    "hinge_flag": dict(model="qs2", hinge=True, duration=0.5),
    "no_gravity": dict(gravity=0, duration=0.4, every=50),
}


def tool_arguments(options):
    """The wb_flight arguments of fly()'s keywords (dashes for underscores, vectors as a,b,c)."""
    args = []
    for key, value in options.items():
        name = "--" + key.replace("_", "-")
        if value is True:
            args.append(name)
        elif isinstance(value, (list, tuple)):
            args += [name, ",".join(repr(float(v)) if isinstance(v, float) else str(v) for v in value)]
        else:
            args += [name, repr(value) if isinstance(value, float) else str(value)]
    return args


def read_csv_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[k]) for r in body]) for k, name in enumerate(header)}


@pytest.mark.parametrize("case", CASES)
def test_fly_equals_wb_flight_output(case, run_tool, tmp_path):
    options = CASES[case]
    args = tool_arguments(options)
    out = run_tool("wb_flight", *args, "--out", tmp_path / "traj.csv", "--summary", tmp_path / "summary.json",
                   "--plot", tmp_path / "plot.png")
    assert out.returncode == 0, out.stderr

    flight = windborne.fly(**options)

    expected = read_csv_columns(tmp_path / "traj.csv")
    assert list(flight.trajectory) == list(expected)
    for name, column in expected.items():
        assert flight.trajectory[name].dtype == np.float64
        np.testing.assert_array_equal(flight.trajectory[name], column, err_msg=name)

    with open(tmp_path / "summary.json") as f:
        summary = json.load(f)
    assert flight.summary["command_line"] == " ".join(["wb_flight", *args])
    # the version is each binary's own build (equal when they are built together)
    assert flight.summary["version"] == windborne.__version__ and summary["version"]
    for key in ("command_line", "version"):
        summary[key] = flight.summary[key]
    assert flight.summary == summary
    # same key order and same int/float types as json.load of the file
    assert list(flight.summary) == list(summary)
    assert json.dumps(flight.summary) == json.dumps(summary)


def test_fly_keywords_set_the_options_they_name():
    flight = windborne.fly(air_density=1.0, mass=2.5, alpha0=10.0, duration=0.2)
    inputs = flight.summary["inputs"]
    assert inputs["air_density"] == 1.0
    assert inputs["mass"] == 2.5
    assert inputs["alpha0_deg"] == 10.0
    assert inputs["model"] == "qs2"  # the default of wb_flight
    # the trajectory starts at the release height, at rest
    assert flight.trajectory["y"][0] == inputs["height"]
    assert flight.trajectory["vx"][0] == 0.0


BAD = {
    "negative_mass": (dict(mass=-1), ["--mass", "-1"]),
    "alpha0_out_of_range": (dict(alpha0=200.0), ["--alpha0", "200.0"]),
    "unknown_model": (dict(model="qs9"), ["--model", "qs9"]),
    "short_vector": (dict(v0=(1, 2)), ["--v0", "1,2"]),
    "infinite_wind": (dict(wind=float("inf")), ["--wind", "inf"]),
    "integer_as_fraction": (dict(every=2.5), ["--every", "2.5"]),
    "dt_above_rotation_bound": (dict(dt=0.05), ["--dt", "0.05"]),
    "planar_model_yawed": (dict(model="qs2", yaw=10), ["--model", "qs2", "--yaw", "10"]),
}


@pytest.mark.parametrize("case", BAD)
def test_bad_value_raises_value_error_with_wb_flight_message(case, run_tool, tmp_path):
    options, args = BAD[case]
    out = run_tool("wb_flight", *args, cwd=tmp_path)
    assert out.returncode == 2
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(ValueError) as error:
        windborne.fly(**options)
    assert "wb_flight: " + str(error.value) == out.stderr.strip()


def test_unknown_keyword_raises_value_error_naming_it(run_tool, tmp_path):
    out = run_tool("wb_flight", "--bogus-option", "1", cwd=tmp_path)
    assert out.returncode == 2
    with pytest.raises(ValueError) as error:
        windborne.fly(bogus_option=1)
    message = str(error.value)
    assert message.startswith("unknown option --bogus-option: known options are --model, --coefficients,")
    # the tool lists the same options, then its own outputs, --help and --version
    assert out.stderr.strip() == "wb_flight: " + message + ", --out, --summary, --plot, --pvd, --pvd-every, --help, --version"
    # the tool's own --help is not an option of fly()
    with pytest.raises(ValueError, match=r"^unknown option --help:"):
        windborne.fly(help=True)


def test_flag_takes_only_true_or_false():
    with pytest.raises(ValueError, match=r"^--hinge = 1 is not accepted: must be True or False$"):
        windborne.fly(hinge=1)
    assert windborne.fly(hinge=False, duration=0.1).summary["inputs"]["hinge"] is False


def test_bool_for_a_number_is_refused_by_the_option_parser():
    with pytest.raises(ValueError, match=r"^--mass = 'True' is not a"):
        windborne.fly(mass=True)


def test_value_of_no_accepted_type_raises_value_error():
    with pytest.raises(ValueError, match=r"^--mass = \{\} is not accepted: must be a number"):
        windborne.fly(mass={})


def test_every_wb_flight_option_is_a_documented_keyword(run_tool):
    out = run_tool("wb_flight", "--help")
    assert out.returncode == 0
    options = set(re.findall(r"^\s+--([a-z0-9-]+)", out.stdout, re.M)) - {"help", "version", "out", "summary", "plot", "pvd", "pvd-every"}
    assert {"model", "alpha0", "wind", "air-density", "v0", "hinge"} <= options
    documented = set(re.findall(r"^    ([a-z0-9_]+): ", windborne.fly.__doc__, re.M))
    assert documented == {name.replace("-", "_") for name in options}
    # the defaults the help lines state are the flight's: alpha0 = 30 deg, wind 20 m/s, model qs2
    assert "    alpha0: initial angle of attack [deg], in [-180, 180] (default 30)" in windborne.fly.__doc__
    inputs = windborne.fly(duration=0.01).summary["inputs"]
    assert (inputs["alpha0_deg"], inputs["wind"], inputs["model"]) == (30, 20, "qs2")
