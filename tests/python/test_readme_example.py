"""The Python example of README.md, run as written, with assertions on what it must produce."""
import re

import numpy as np

import windborne


def readme_python_example(source_dir):
    text = (source_dir / "README.md").read_text()
    section = text.split("## Using windborne from Python", 1)[1]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_readme_python_example_flies_lands_and_hits(source_dir, capsys):
    code = readme_python_example(source_dir)
    assert len(code.strip().splitlines()) <= 12
    names = {}
    exec(compile(code, "README.md", "exec"), names)
    flight, world = names["flight"], names["world"]
    # the reference plate lands downwind of its release, as wb_flight's defaults do
    assert flight.summary["landed"] is True
    assert flight.summary["impact"]["x"] > 0
    assert names["x"].shape == names["y"].shape == flight.trajectory["t"].shape
    assert flight.summary == windborne.fly().summary | {"command_line": flight.summary["command_line"]}
    # the scene ran 3 s; its plate, released 12 m up at x = 0, was carried downwind onto the
    # upwind wall (x = 25 m) of the building
    assert abs(world.time - 3.0) < 1e-9
    hit = world.impact(0)
    assert (hit["happened"], hit["hit"], hit["building"]) == (True, "building", 0)
    assert 24.0 < hit["x_WP"][0] < 25.0
    assert 0.0 < hit["t"] < 3.0
    printed = capsys.readouterr().out.splitlines()
    assert printed[0].startswith(flight.summary["flight_mode"] + " ")
    assert printed[1].startswith("building ")
