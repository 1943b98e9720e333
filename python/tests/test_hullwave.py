# SPDX-License-Identifier: MIT
"""The Python bindings against closed forms and against the C++ program's own results.

Run by the README's test command (ctest runs `python3 -m pytest python/tests` with the build's
package on PYTHONPATH and HULLWAVE_CLI pointing at the `hullwave` program).
"""
import csv
import json
import os
import subprocess

import numpy as np
import pytest

import hullwave

SOURCE = os.environ.get("HULLWAVE_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("HULLWAVE_CLI", "hullwave")
BARGE = os.path.join(SOURCE, "meshes", "box_barge.stl")
CAPSIZE_72 = os.path.join(SOURCE, "demos", "capsize", "roll_72deg_rule.yaml")


def test_version_is_the_programs():
    out = subprocess.run([CLI, "--version"], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "hullwave " + hullwave.__version__


def test_box_barge_hydrostatics_match_the_closed_form():
    # meshes/box_barge.stl: L 30 m, B 10 m, depth 4 m. At T = 2 m: V = L B T, KB = T / 2,
    # BMt = B^2 / (12 T). The mesh is exact for a box, so only round-off separates them (1e-9).
    hull = hullwave.import_hull(BARGE)
    h = hullwave.hydrostatics(hull, draft=2.0, kg=2.0)
    assert h["volume_m3"] == pytest.approx(600.0, rel=1e-9)
    assert h["displacement_kg"] == pytest.approx(1025.0 * 600.0, rel=1e-9)
    assert h["KB_m"] == pytest.approx(1.0, rel=1e-9)
    assert h["BMt_m"] == pytest.approx(100.0 / 24.0, rel=1e-9)
    assert h["GMt_m"] == pytest.approx(1.0 + 100.0 / 24.0 - 2.0, rel=1e-9)
    assert h["waterplane_area_m2"] == pytest.approx(300.0, rel=1e-9)


def test_box_barge_gz_follows_the_wall_sided_formula_and_the_imo_criteria_are_reported():
    # Wall-sided formula, exact for a box until the deck edge or the bilge reaches the water
    # (tan(phi) < 2 f / B = 0.4 here): GZ = sin(phi) (GM + BM tan^2(phi) / 2).
    hull = hullwave.import_hull(BARGE)
    mass = 1025.0 * 600.0
    heels = np.arange(0.0, 61.0, 1.0)
    c = hullwave.gz_curve(hull, mass, [0.0, 0.0, 2.0], heels)
    gm, bm = 1.0 + 100.0 / 24.0 - 2.0, 100.0 / 24.0
    phi = np.radians(heels)
    wall = np.tan(phi) < 0.39
    expected = np.sin(phi) * (gm + bm * np.tan(phi) ** 2 / 2.0)
    np.testing.assert_allclose(c["gz_m"][wall], expected[wall], atol=1e-7)
    assert c["GM0_m"] == pytest.approx(gm, rel=1e-7)
    keys = {k["key"] for k in c["imo_2008_is"]}
    assert "area_0_30_m_rad" in keys and len(keys) >= 5


def test_a_missing_hull_file_is_refused_with_its_name():
    with pytest.raises(hullwave.HullwaveError, match="no_such_hull.stl"):
        hullwave.import_hull("no_such_hull.stl")


def test_jonswap_significant_height_is_four_root_m0():
    # Hs = 4 sqrt(m0) (DNV-RP-C205 3.5.5); the JONSWAP form is normalised to it. Trapezoid over
    # 0.05..6 rad/s in 1e-4 steps: the tail beyond 6 rad/s holds < 1e-4 of m0 at Tp 10 s.
    w = np.arange(0.05, 6.0, 1e-4)
    s = hullwave.spectrum_density("jonswap", w, hs=4.0, tp=10.0)
    m0 = np.trapz(s, w)
    assert 4.0 * np.sqrt(m0) == pytest.approx(4.0, rel=5e-3)
    assert w[np.argmax(s)] == pytest.approx(2 * np.pi / 10.0, rel=2e-3)


def test_regular_wave_elevation_is_its_cosine():
    # One regular wave of height H: eta = H/2 cos(k x - w t + eps); over a period at one point its
    # extremes are +-H/2 (to the sampling: 2000 samples give cos error < 1.3e-6 of the amplitude).
    wave = hullwave.WaveField(spectrum="regular", hs=2.0, tp=8.0)
    t = np.linspace(0.0, 8.0, 2001)
    eta = np.array([wave.elevation(np.array([0.0]), np.array([0.0]), ti)[0] for ti in t])
    assert eta.max() == pytest.approx(1.0, abs=2e-6)
    assert eta.min() == pytest.approx(-1.0, abs=2e-6)
    with pytest.raises(hullwave.HullwaveError):
        wave.elevation(np.zeros(2), np.zeros(3), 0.0)


def test_run_scenario_gives_the_programs_summary_bit_for_bit(tmp_path):
    subprocess.run([CLI, "run", CAPSIZE_72, "--out", str(tmp_path / "cli"), "--plots", "none", "--quiet"],
                   check=True, capture_output=True)
    with open(tmp_path / "cli" / "summary.json") as f:
        cli = json.load(f)
    py = hullwave.run_scenario(CAPSIZE_72, str(tmp_path / "py"))
    # JSON prints doubles to round-trip precision, so equality here is equality of the bits.
    for dof in ("surge", "sway", "heave", "roll", "pitch", "yaw"):
        for stat in ("min", "max", "mean", "std"):
            assert py[dof][stat] == cli[dof][stat], (dof, stat)
    assert py["capsized"] is True and cli["capsized"] is True
    assert py["events"][-1]["time_s"] == cli["events"][-1]["time_s"]


def test_a_stepped_simulation_retraces_the_programs_time_series(tmp_path):
    subprocess.run([CLI, "run", CAPSIZE_72, "--out", str(tmp_path), "--plots", "none", "--quiet"],
                   check=True, capture_output=True)
    with open(tmp_path / "timeseries.csv") as f:
        rows = {round(float(r["t_s"]), 6): r for r in csv.DictReader(f)}
    sim = hullwave.Simulation(CAPSIZE_72)
    compared = 0
    while True:
        obs, capsized, done = sim.step()
        t = round(obs[0], 6)
        if t in rows:
            r = rows[t]
            # timeseries.csv prints 9 significant digits: agreement to that is the same run.
            assert np.degrees(obs[4]) == pytest.approx(float(r["roll_deg"]), rel=1e-8, abs=1e-9)
            assert obs[3] == pytest.approx(float(r["z_m"]), rel=1e-8, abs=1e-9)
            compared += 1
        if done or t > 20.0:
            break
    assert compared > 100


def test_the_batch_is_independent_of_threads_and_equals_single_runs():
    batch1 = hullwave.SimulationBatch(CAPSIZE_72, 3, threads=1)
    batch2 = hullwave.SimulationBatch(CAPSIZE_72, 3, threads=2)
    seeds = [1, 2, 3]
    batch1.reset(seeds)
    batch2.reset(seeds)
    actions = np.array([[0.0, 0.0, 0.0], [1e4, 0.0, 0.0], [0.0, 5e3, 1e5]])
    for _ in range(50):
        o1, c1, d1 = batch1.step(actions)
        o2, c2, d2 = batch2.step(actions)
    assert np.array_equal(o1, o2)
    single = hullwave.Simulation(CAPSIZE_72)
    single.reset(2)
    for _ in range(50):
        o, _, _ = single.step([1e4, 0.0, 0.0])
    assert np.array_equal(o, o1[1])
    # A surge force on the second ship moves it forward relative to the first (same sea: regular).
    assert o1[1][1] > o1[0][1]


def test_the_environment_has_gymnasiums_shapes_and_ends_on_capsize():
    env = hullwave.envs.CapsizeAvoidanceEnv(CAPSIZE_72, steps_per_action=10)
    obs, info = env.reset(seed=7)
    assert obs.shape == env.observation_space.shape == (len(hullwave.OBSERVATION_FIELDS),)
    assert env.action_space.shape == (3,)
    assert env.action_space.contains(env.action_space.sample())
    terminated = truncated = False
    steps = 0
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = env.step(np.zeros(3))
        steps += 1
    # The demo capsizes at 14.9 s without help (README), long before its 40 s end.
    assert terminated and not truncated
    assert 10.0 < info["time_s"] < 20.0


def test_step_into_a_preallocated_observation_gives_the_same_bits():
    # step(out=buffer) fills the caller's array in place and returns it; the run is the one that
    # step() without it gives (same scenario, same actions: equal to the last bit).
    fresh, reused = hullwave.Simulation(CAPSIZE_72), hullwave.Simulation(CAPSIZE_72)
    out = np.empty(len(hullwave.OBSERVATION_FIELDS))
    action = np.array([1e4, -2e3, 5e4])
    for i in range(40):
        a = action if i % 2 else action.tolist()  # a numpy array or a list
        o1, c1, d1 = fresh.step(a, 2)
        o2, c2, d2 = reused.step(a, steps=2, out=out)
        assert o2 is out
        assert np.array_equal(o1, out) and (c1, d1) == (c2, d2)
    assert fresh.step()[0] is not fresh.step()[0]  # without out, every observation is a new array


def test_step_refuses_bad_arguments_by_name():
    sim = hullwave.Simulation(CAPSIZE_72)
    t0 = sim.time
    with pytest.raises(hullwave.HullwaveError, match="action .*expected 3 values, got 2"):
        sim.step([1.0, 2.0])
    with pytest.raises(hullwave.HullwaveError, match="action .*finite"):
        sim.step(np.array([np.nan, 0.0, 0.0]))
    with pytest.raises(hullwave.HullwaveError, match="steps: 0"):
        sim.step(steps=0)
    for bad in (np.empty(12), np.empty(13, dtype=np.float32), np.empty(26)[::2]):
        with pytest.raises(hullwave.HullwaveError, match="out: expected a writable"):
            sim.step(out=bad)
    frozen = np.empty(13)
    frozen.flags.writeable = False
    with pytest.raises(hullwave.HullwaveError, match="out: expected a writable"):
        sim.step(out=frozen)
    with pytest.raises(TypeError, match="unexpected keyword argument 'force'"):
        sim.step(force=[0, 0, 0])
    with pytest.raises(TypeError, match="multiple values for argument 'action'"):
        sim.step(None, action=None)
    with pytest.raises(TypeError):
        sim.step(steps=1.5)
    assert sim.time == t0  # a refused call does not step


def test_run_scenario_returns_the_time_series_as_arrays(tmp_path):
    # The arrays are the columns of the timeseries.csv the run wrote, row for row.
    r = hullwave.run_scenario(CAPSIZE_72, str(tmp_path))
    ts = r["timeseries"]
    with open(tmp_path / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(ts["t_s"]) == len(rows) == r["rows"]
    assert ts["t_s"].dtype == np.float64 and np.all(np.diff(ts["t_s"]) > 0)
    assert ts["roll_deg"][-1] == float(rows[-1]["roll_deg"])
    # The demo capsizes (README): its state column ends capsized, and the roll is past 72 deg there.
    assert ts["state"][0] == "upright" and ts["state"][-1] == "capsized"
    assert abs(ts["roll_deg"][-1]) > 72.0


def test_read_timeseries_names_a_short_row(tmp_path):
    p = tmp_path / "timeseries.csv"
    p.write_text("t_s,roll_deg\n0,1\n0.1\n")
    with pytest.raises(ValueError, match="line 3 has 1 fields, the header 2"):
        hullwave.read_timeseries(str(p))
