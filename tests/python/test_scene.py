"""Scenes built and stepped from Python: closed forms of free fall, a drop on a roof, the wind."""
import _thread
import math
import threading

import numpy as np
import pytest

import windborne

G = 9.81  # the scene's gravity [m/s^2]


def falling_plate_scene(aero, model="none", y0=100.0, record_every=1):
    scene = windborne.SceneDef(aero=aero, ground=False, model=model, record_every=record_every)
    scene.wind = windborne.SceneWind(kind="uniform", uniform_W=(0, 0, 0))
    scene.add_plate(windborne.PlateDef(x_WP=(1.5, y0, -2.0)))
    return windborne.Scene(scene)


def test_free_fall_without_air_follows_the_integrator_and_the_parabola():
    s = falling_plate_scene(aero=False)
    n = 1000
    s.step(n)
    dt = 1e-3
    t = n * dt
    assert s.time == pytest.approx(t, rel=1e-15)
    x, v = s.x_WP[0], s.v_WP[0]
    # Bullet's semi-implicit Euler: v_n = -g n dt, y_n = y0 - g dt^2 n (n + 1) / 2
    assert v[1] == pytest.approx(-G * t, rel=1e-12)
    assert x[1] == pytest.approx(100.0 - G * dt * dt * n * (n + 1) / 2, abs=1e-9)
    # within g t dt / 2 of the continuous y0 - g t^2 / 2
    assert abs(x[1] - (100.0 - G * t * t / 2)) <= G * t * dt / 2 + 1e-9
    # no horizontal motion and no rotation
    assert (x[0], x[2]) == (1.5, -2.0)
    assert (v[0], v[2]) == (0.0, 0.0)
    np.testing.assert_array_equal(s.q_WP[0], [1.0, 0.0, 0.0, 0.0])


def test_free_fall_trajectory_rows_are_the_recorded_states():
    s = falling_plate_scene(aero=False, record_every=10)
    s.step(500)
    traj = s.trajectory(0)
    assert list(traj)[:4] == ["t", "x", "y", "z"]
    assert len(traj["t"]) == 50
    k = np.round(traj["t"] / 1e-3)
    np.testing.assert_allclose(traj["y"], 100.0 - G * 1e-6 * k * (k + 1) / 2, rtol=0, atol=1e-9)
    np.testing.assert_allclose(traj["vy"], -G * 1e-3 * k, rtol=1e-12, atol=1e-15)


def test_plugin_with_model_none_keeps_the_free_fall():
    bare, plugin = falling_plate_scene(aero=False), falling_plate_scene(aero=True, model="none")
    bare.step(800)
    plugin.step(800)
    np.testing.assert_allclose(plugin.x_WP, bare.x_WP, rtol=0, atol=1e-12)
    np.testing.assert_allclose(plugin.v_WP, bare.v_WP, rtol=0, atol=1e-12)
    # no aerodynamic load is recorded
    assert np.all(plugin.trajectory(0)["Fy"] == 0.0)


def test_plate_dropped_on_a_roof_hits_the_building_at_the_free_fall_time():
    scene = windborne.SceneDef(model="none")
    scene.wind = windborne.SceneWind(kind="uniform", uniform_W=(0, 0, 0))
    b = scene.add_building(windborne.BuildingDef(center_W=(0, 5, 0), size=(10, 10, 8)))
    scene.add_plate(windborne.PlateDef(x_WP=(0, 15, 0)))
    s = windborne.Scene(scene)
    s.run_until(2.0)
    hit = s.impact(0)
    assert hit["happened"]
    assert (hit["hit"], hit["building"], hit["plate"]) == ("building", b, -1)
    # the plate's lower face (half the thickness 0.0254 m below the centroid) meets the roof y = 10 m
    drop = 15.0 - 10.0 - 0.0127
    t_fall = math.sqrt(2 * drop / G)
    assert hit["t"] == pytest.approx(t_fall, abs=0.01)
    assert hit["speed"] == pytest.approx(G * hit["t"], abs=0.02)
    # a plate falling flat without spin: E = m v^2 / 2, p = m v
    assert hit["kinetic_energy"] == pytest.approx(0.5 * 3.0 * hit["speed"] ** 2, rel=1e-9)
    assert hit["momentum"] == pytest.approx(3.0 * hit["speed"], rel=1e-12)
    assert s.mass(0) == 3.0


def test_power_law_wind_closed_form():
    scene = windborne.SceneDef()
    scene.wind.power_law.u_ref = 30.0
    s = windborne.Scene(scene)
    # U(y) = u_ref (y / y_ref)^a along +X, a = 0.14, y_ref = 10 m; zero at and below the ground
    u = s.wind_at((5.0, 20.0, 1.0))
    assert u[0] == pytest.approx(30.0 * 2.0 ** 0.14, rel=1e-14)
    assert (u[1], u[2]) == (0.0, 0.0)
    assert s.wind_at((0.0, 0.0, 0.0)) == [0.0, 0.0, 0.0]


def test_log_law_wind_and_ramp_closed_forms():
    scene = windborne.SceneDef(wind=windborne.SceneWind(kind="log_law", ramp=2.0))
    assert scene.wind.kind == "log_law"
    s = windborne.Scene(scene)
    # U(y) = u_ref ln(y / z0) / ln(y_ref / z0), z0 = 0.03 m, d = 0; scaled by min(ramp t / u_ref, 1)
    s.step(1000)
    u = s.wind_at((0.0, 30.0, 0.0))
    assert u[0] == pytest.approx(min(2.0 * s.time / 20.0, 1.0) * 20.0 * math.log(30 / 0.03) / math.log(10 / 0.03), rel=1e-12)


def wake_scene(building_wake):
    scene = windborne.SceneDef(model="qs2")
    scene.add_building(windborne.BuildingDef(center_W=(0.0, 3.0, 0.0), size=(6.0, 6.0, 6.0)))
    scene.wind.power_law.u_ref = 15.0
    scene.wind.building_wake = building_wake
    scene.wind.wake_cells_per_height = 4.0
    scene.wind.wake_spin_up = 10.0
    scene.wind.wake_average = 20.0
    return windborne.Scene(scene)


def test_building_wake_slows_the_wind_behind_the_building_and_outside_its_box_is_the_profile():
    wake, bare = wake_scene(True), wake_scene(False)
    # one building height behind the lee wall, at half its height, on the centre plane
    behind = (9.0, 3.0, 0.0)
    assert wake.wind_at(behind)[0] < 0.5 * bare.wind_at(behind)[0]
    # beside the solved box (more than 3 H beyond the side walls): the bare profile, exactly
    beside = (9.0, 3.0, 40.0)
    assert wake.wind_at(beside) == bare.wind_at(beside)


def test_building_wake_settings_are_checked_when_the_scene_is_built():
    with pytest.raises(ValueError, match=r"^wind.building_wake = true needs a building"):
        windborne.Scene(windborne.SceneDef(wind=windborne.SceneWind(building_wake=True)))
    d = windborne.SceneDef(wind=windborne.SceneWind(building_wake=True, wake_cells_per_height=2.0))
    d.add_building(windborne.BuildingDef(center_W=(0.0, 3.0, 0.0), size=(6.0, 6.0, 6.0)))
    with pytest.raises(ValueError, match=r"^wind.wake_cells_per_height = 2"):
        windborne.Scene(d)


def test_plate_in_wind_is_carried_downwind():
    scene = windborne.SceneDef(model="qs3d")
    scene.add_plate(windborne.PlateDef(x_WP=(0, 12, 0), q_WP=(math.cos(0.25), 0, 0, math.sin(0.25))))
    s = windborne.Scene(scene)
    s.run_until(1.0)
    traj = s.trajectory(0)
    assert traj["Fx"][0] > 0  # the first load is downwind
    assert s.x_WP[0][0] > 0.5
    assert np.all(np.isfinite(s.x_WP))


def test_bad_definitions_raise_value_error_naming_the_field():
    with pytest.raises(ValueError, match=r"^dt = 0.5"):
        windborne.Scene(windborne.SceneDef(dt=0.5))
    with pytest.raises(ValueError, match="plates\\[0\\]"):
        d = windborne.SceneDef()
        d.add_plate(windborne.PlateDef(mass=-1.0))
        windborne.Scene(d)
    with pytest.raises(ValueError, match=r"^PlateDef has no field 'bogus'$"):
        windborne.PlateDef(bogus=1)
    with pytest.raises(ValueError, match=r"^wind.kind = 'gusty' is not accepted: must be one of uniform, power_law, log_law$"):
        windborne.SceneWind(kind="gusty")
    s = windborne.Scene(windborne.SceneDef())
    with pytest.raises(ValueError, match=r"^plate = 0 is out of range"):
        s.impact(0)


def test_ctrl_c_stops_a_long_step_between_whole_steps():
    s = falling_plate_scene(aero=False, y0=1e9, record_every=0)
    n = 10**8
    timer = threading.Timer(0.2, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            s.step(n)
    finally:
        timer.cancel()
    # stopped early, at a whole step: the state is the integrator's after s.steps steps
    k = s.steps
    assert 0 < k < n
    assert s.time == k * 1e-3
    assert s.v_WP[0][1] == pytest.approx(-G * 1e-3 * k, rel=1e-9)


def test_orientation_is_the_release_orientation_of_fly():
    for alpha0, yaw in ((30, 0), (-45, 20)):
        q = windborne.orientation(alpha0, yaw)
        assert sum(c * c for c in q) == pytest.approx(1.0, abs=1e-15)
        first = windborne.fly(model="qs3d", alpha0=alpha0, yaw=yaw, duration=0.01).trajectory
        np.testing.assert_allclose(q, [first[k][0] for k in ("qw", "qx", "qy", "qz")], rtol=0, atol=1e-15)
    # theta0 = -alpha0 about +Z: q = (cos(alpha0/2), 0, 0, -sin(alpha0/2))
    np.testing.assert_allclose(windborne.orientation(30), [math.cos(math.pi / 12), 0, 0, -math.sin(math.pi / 12)],
                               rtol=0, atol=1e-16)


def test_scene_of_the_flight_reproduces_fly_bit_for_bit():
    # wb_flight's world: ground, uniform wind U e_x, one planar plate 10 m up pitched by alpha0
    scene = windborne.SceneDef(model="qs2")
    scene.wind = windborne.SceneWind(kind="uniform", uniform_W=(20, 0, 0))
    scene.add_plate(windborne.PlateDef(x_WP=(0, 10, 0), q_WP=windborne.orientation(30), planar=True))
    s = windborne.Scene(scene)
    s.step(1000)
    flight = windborne.fly(duration=1.0).trajectory
    traj = s.trajectory(0)
    assert list(traj) == list(flight)
    # the scene's clock is steps dt, the flight's the plugin's sum of dt
    np.testing.assert_allclose(traj.pop("t"), flight["t"][:1000], rtol=0, atol=1e-12)
    for name, column in traj.items():
        np.testing.assert_array_equal(column, flight[name][:1000], err_msg=name)
