"""The flat-plate coefficients through the module: closed forms and symmetries."""
import math

import numpy as np
import pytest

import windborne

ALPHA = np.linspace(-math.pi, math.pi, 721)


def test_normal_force_is_zero_edge_on_and_cn90_broadside():
    assert windborne.normal_force_coefficient(0.0) == 0.0
    # C_N90 0.505 / (0.222 + 0.283) = C_N90 at alpha = 90 deg (Hoerner's fit)
    assert windborne.normal_force_coefficient(math.pi / 2) == pytest.approx(windborne.CN90_DEFAULT, rel=1e-15)
    assert windborne.normal_force_coefficient(math.pi / 2, cn90=1.98) == pytest.approx(1.98, rel=1e-15)


def test_normal_force_is_even_and_symmetric_about_broadside():
    cn = windborne.normal_force_coefficient(ALPHA)
    assert cn.shape == ALPHA.shape
    np.testing.assert_allclose(cn, windborne.normal_force_coefficient(-ALPHA), rtol=0, atol=1e-15)
    np.testing.assert_allclose(cn, windborne.normal_force_coefficient(math.pi - ALPHA), rtol=0, atol=1e-14)


def test_static_drag_even_lift_and_moment_odd():
    c, m = windborne.static_coefficients(ALPHA), windborne.static_coefficients(-ALPHA)
    np.testing.assert_allclose(c["CD"], m["CD"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(c["CL"], -m["CL"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(c["CM"], -m["CM"], rtol=0, atol=1e-15)


def test_static_drag_and_lift_are_the_projections_of_the_normal_force():
    c = windborne.static_coefficients(ALPHA)
    np.testing.assert_allclose(c["CD"], c["CN"] * np.abs(np.sin(ALPHA)), rtol=0, atol=1e-15)
    # C_D^2 + C_L^2 = C_N^2: the normal force has no component along the plate
    np.testing.assert_allclose(c["CD"] ** 2 + c["CL"] ** 2, c["CN"] ** 2, rtol=0, atol=1e-14)


def test_centre_of_pressure_closed_form():
    # e/L = 0.75 |cos a| / (4 + pi |sin a|): 3/16 edge-on, 0 broadside
    assert windborne.centre_of_pressure(0.0) == pytest.approx(0.1875, rel=1e-15)
    assert windborne.centre_of_pressure(math.pi / 2) == pytest.approx(0.0, abs=1e-16)
    e = windborne.centre_of_pressure(ALPHA)
    np.testing.assert_allclose(e, 0.75 * np.abs(np.cos(ALPHA)) / (4 + math.pi * np.abs(np.sin(ALPHA))), rtol=1e-14)


def test_mean_static_drag_is_the_cycle_mean_of_cd():
    # 0.6314 for C_N90 = 1.17 (qs-models specification, section 3)
    assert windborne.mean_static_drag() == pytest.approx(0.6314, abs=5e-5)
    a = np.linspace(0, 2 * math.pi, 20001)
    cd = windborne.static_coefficients(a)["CD"]
    assert np.trapz(cd, a) / (2 * math.pi) == pytest.approx(windborne.mean_static_drag(), abs=1e-7)


def test_rotating_estimate_closed_forms():
    est = windborne.RotatingCoefficients()
    assert est.is_estimate
    w = np.array([0.0, 0.75, 100.0])
    v = est.at(w)
    # Cbar_D = 0.63 + 0.60 (1 - exp(-w/0.6)), Cbar_L = 0.90 (1 - exp(-w/0.4)), Cbar_M = 0.04 (1 - (w/0.75)^2)
    np.testing.assert_allclose(v["CD_mean"], 0.63 + 0.60 * (1 - np.exp(-w / 0.6)), rtol=1e-14)
    np.testing.assert_allclose(v["CL_mean"], 0.90 * (1 - np.exp(-w / 0.4)), rtol=1e-14)
    assert v["CM_mean"][0] == pytest.approx(0.04, rel=1e-14)
    assert v["CM_mean"][1] == pytest.approx(0.0, abs=1e-15)
    np.testing.assert_allclose(v["CD_rms"], np.sqrt(v["CD_mean"] ** 2 + 0.41 ** 2), rtol=1e-14)
    # the sign of omega* is ignored
    np.testing.assert_array_equal(est.at(-w)["CL_mean"], v["CL_mean"])


def test_rotating_table_interpolates_linearly(tmp_path):
    path = tmp_path / "table.csv"
    path.write_text("omega_star,CD_mean,CL_mean,CM_mean,CD_rms,CL_rms,CM_rms\n"
                    "0,1.0,0.0,0.1,1.2,0.5,0.2\n"
                    "1,2.0,1.0,0.0,2.2,1.5,0.1\n")
    table = windborne.RotatingCoefficients.from_csv(str(path))
    assert not table.is_estimate
    v = table.at([0.25, 5.0])
    np.testing.assert_allclose(v["CD_mean"], [1.25, 2.0], rtol=1e-15)  # constant beyond the end
    np.testing.assert_allclose(v["CM_rms"], [0.175, 0.1], rtol=1e-14)


def test_bad_rotating_table_raises_value_error_naming_the_file(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("omega_star,CD_mean\n0,1\n")
    with pytest.raises(ValueError, match="bad.csv"):
        windborne.RotatingCoefficients.from_csv(str(path))
