"""Tests of tools/jsbsim_compare (the JSBSim side of issue 28's comparison).

They live beside the tool, not in python/tests: they test the harness and JSBSim, not the
flightsim module, and need the `jsbsim` package (they are skipped without it), while
python/tests needs the built module. Run: PYTHON -m pytest tools/tests (PYTHON with jsbsim
1.3.3 and pytest).

Tolerances: JSBSim computes in double precision; a quantity JSBSim stores and gives back is
compared to 1e-12 (relative) or the stated absolute value, far above double round-off (1e-16)
and far below any physical effect (a wrong axis, sign or reference point is a difference of
order 1e-2 to 1 of the force scale).
"""

import math
import os
import sys

import pytest

jsbsim = pytest.importorskip("jsbsim")

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from jsbsim_compare import fleet, flightsim_side, report, states, trim  # noqa: E402
from jsbsim_compare import units as U  # noqa: E402
from jsbsim_compare.model import Model  # noqa: E402

ANALYTIC = os.path.join(HERE, "data", "analytic", "analytic.xml")
IN_FT = 1.0 / 12.0


def _zero_state(alt=5000.0, kcas=100.0, alpha_deg=3.0):
    return {"altitude_ft": alt, "kcas": kcas, "alpha_deg": alpha_deg, "beta_deg": 0.0,
            "p_hat": 0.0, "q_hat": 0.0, "r_hat": 0.0, "elevator_cmd": 0.0, "aileron_cmd": 0.0,
            "rudder_cmd": 0.0, "throttle_cmd": 0.5}


@pytest.fixture(scope="module")
def c172x_doc():
    return states.forces("c172x", n=25, seed=7)


@pytest.fixture(scope="module")
def analytic_doc():
    return states.forces(ANALYTIC, n=40, seed=3)


# -- the state JSBSim had is the state asked for ------------------------------------------------

@pytest.mark.parametrize("name", ["c172x", "f16", "737"])
def test_state_is_read_back_as_set(name):
    doc = states.forces(name, n=20, seed=11)
    for rec in doc["states"]:
        q, s = rec["requested"], rec["state"]
        # alpha, beta: FGInitialCondition stores them; 1e-12 rad is round-off of its u, v, w
        assert s["alpha"] == pytest.approx(math.radians(q["alpha_deg"]), abs=1e-12)
        assert s["beta"] == pytest.approx(math.radians(q["beta_deg"]), abs=1e-12)
        # altitude above sea level, m: 1e-6 m (geodetic altitude through ECEF coordinates)
        assert s["altitude"] == pytest.approx(q["altitude_ft"] * U.FT, abs=1e-6)
        if "kcas" in q:  # JSBSim solves CAS -> TAS: 1e-9 relative
            assert s["cas"] == pytest.approx(q["kcas"] * U.KT, rel=1e-9)
        else:
            assert s["mach"] == pytest.approx(q["mach"], rel=1e-12)
        # body rates relative to the air (no wind): exactly the IC's, to round-off
        for k, v in zip(("p", "q", "r"), s["pqr"]):
            assert v == pytest.approx(q[k], abs=1e-12)
        # alphadot, betadot held at exactly 0 by forces/hold-down
        assert s["alphadot"] == 0.0 and s["betadot"] == 0.0
        assert rec["settle"]["change"] <= states.SETTLE_TOL


def test_surface_positions_follow_the_fcs(analytic_doc):
    # analytic.xml's aerosurface_scale channels (JSBSim FGActuator-free, zero-centred):
    # a command c in -1..0 maps to c * |min|, in 0..1 to c * max (FGAeroSurfaceScale::Run)
    for rec in analytic_doc["states"]:
        q, s = rec["requested"], rec["state"]
        de = q["elevator_cmd"] * (0.4 if q["elevator_cmd"] < 0 else 0.3)
        assert s["elevator"] == pytest.approx(de, abs=1e-15)
        assert s["left_aileron"] == pytest.approx(0.3 * q["aileron_cmd"], abs=1e-15)
        assert s["right_aileron"] == pytest.approx(-0.3 * q["aileron_cmd"], abs=1e-15)
        assert s["rudder"] == pytest.approx(0.4 * q["rudder_cmd"], abs=1e-15)
        assert s["throttle"] == [pytest.approx(q["throttle_cmd"], abs=1e-15)]


# -- loads are reproducible: no history leaks into a state ---------------------------------------

def test_loads_do_not_depend_on_the_previous_state(c172x_doc):
    zero = _zero_state()
    fresh = states.StateSetter(Model("c172x"))
    a = fresh.at(zero)
    used = states.StateSetter(Model("c172x"))
    for r in states.draw(states.sampling_ranges(used.m.xml), 10, 5):
        used.at(r)  # other states first: cl-squared, engine RPM, FCS filters all moved
    b = used.at(zero)
    sc = a["jsbsim"]["scale"]
    scales = [sc["force"]] * 3 + [sc["moment_lateral"], sc["moment_pitch"], sc["moment_lateral"]]
    # aerodynamics: the same fixed point from either start, to 1e-12 of the scale (measured
    # 2e-14: round-off of the iteration)
    for x, y, s in zip(a["jsbsim"]["aero"]["force"] + a["jsbsim"]["aero"]["moment"],
                       b["jsbsim"]["aero"]["force"] + b["jsbsim"]["aero"]["moment"], scales):
        assert abs(x - y) <= 1e-12 * s
    # propulsion: the piston engine's thermal states (cylinder-head and oil temperature, which
    # FGPiston integrates and FGPropulsion::GetSteadyState does not reset) keep some history:
    # measured 2.6e-8 of qbar S b on the propeller's yaw moment; 1e-7 bounds it, 10 times
    # below the 1e-6 bar
    for x, y, s in zip(a["jsbsim"]["prop"]["force"] + a["jsbsim"]["prop"]["moment"],
                       b["jsbsim"]["prop"]["force"] + b["jsbsim"]["prop"]["moment"], scales):
        assert abs(x - y) <= 1e-7 * s
    assert a["state"]["elevator"] == b["state"]["elevator"]


def test_same_seed_same_states():
    a = states.forces("c172x", n=5, seed=42)
    b = states.forces("c172x", n=5, seed=42)
    assert [r["requested"] for r in a["states"]] == [r["requested"] for r in b["states"]]
    assert [r["jsbsim"] for r in a["states"]] == [r["jsbsim"] for r in b["states"]]


# -- the loads are the body-axis loads about the CG: an analytic build-up agrees ----------------

def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _structural_to_body_ft(p_in, cg_in):
    """JSBSim's structural frame (x aft, y right, z up, inches) to body axes about the CG, ft
    (FGMassBalance::StructuralToBody)."""
    return [-(p_in[0] - cg_in[0]) * IN_FT, (p_in[1] - cg_in[1]) * IN_FT,
            -(p_in[2] - cg_in[2]) * IN_FT]


CG_IN = (41.0, 0.0, 36.5)  # analytic.xml: the CG, and the fuel tank at the CG
AERORP_IN = (43.2, 0.0, 59.4)
ENGINE_IN = (10.0, 6.0, 30.0)


def _analytic_aero(s, ref):
    """analytic.xml's coefficients, by hand: lift, drag, side in wind axes (JSBSim: F_w =
    (-D, Y, -L), F_b = Tw2b F_w, FGAuxiliary's Tw2b), moments about AERORP in body axes, moved
    to the CG with (AERORP - CG) x F."""
    qS = s["qbar"] * ref["wing_area"]
    b, c, V = ref["span"], ref["chord"], s["airspeed"]
    a, be = s["alpha"], s["beta"]
    p, q, r = s["pqr"]
    CL = 0.3 + 5.1 * a + 3.9 * c / (2 * V) * q + 0.43 * s["elevator"]
    CD = 0.03 + 0.054 * CL**2  # aero/cl-squared: the lift coefficient of this same state
    CY = -0.31 * be + 0.19 * s["rudder"]
    Fw = [-qS * CD, qS * CY, -qS * CL]
    ca, sa, cb, sb = math.cos(a), math.sin(a), math.cos(be), math.sin(be)
    Tw2b = [[ca * cb, -ca * sb, -sa], [sb, cb, 0.0], [sa * cb, -sa * sb, ca]]
    F = [sum(Tw2b[i][j] * Fw[j] for j in range(3)) for i in range(3)]
    Cl = -0.089 * be - 0.47 * b / (2 * V) * p + 0.178 * s["left_aileron"]
    Cm = -0.015 - 0.89 * a - 12.4 * c / (2 * V) * q - 5.2 * c / (2 * V) * s["alphadot"] \
        - 1.28 * s["elevator"]
    Cn = 0.065 * be - 0.099 * b / (2 * V) * r - 0.0657 * s["rudder"]
    Mrp = [qS * b * Cl, qS * c * Cm, qS * b * Cn]
    rft = _structural_to_body_ft(AERORP_IN, CG_IN)
    M = [m + x for m, x in zip(Mrp, _cross([v * U.FT for v in rft], F))]
    return F, M


def test_aero_loads_equal_the_analytic_build_up(analytic_doc):
    ref = analytic_doc["reference"]
    for rec in analytic_doc["states"]:
        s, js = rec["state"], rec["jsbsim"]
        F, M = _analytic_aero(s, ref)
        sc = js["scale"]
        for x, y in zip(F, js["aero"]["force"]):
            assert abs(x - y) <= 1e-12 * sc["force"]
        for x, y, k in zip(M, js["aero"]["moment"], ("moment_lateral", "moment_pitch",
                                                     "moment_lateral")):
            assert abs(x - y) <= 1e-12 * sc[k]


def test_prop_loads_are_the_thrust_along_the_thruster_about_the_cg():
    st = states.StateSetter(Model(ANALYTIC))
    assert st.f["inertia/cg-x-in"] == pytest.approx(CG_IN[0], abs=1e-12)
    assert st.f["inertia/cg-z-in"] == pytest.approx(CG_IN[2], abs=1e-12)
    for thr in (0.2, 0.9):
        s = dict(_zero_state(), throttle_cmd=thr)
        rec = st.at(s)
        T = st.f["propulsion/engine[0]/thrust-lbs"] * U.LBF
        assert T > 100.0  # a running J85: some hundreds of lbf at part throttle
        cp, sp = math.cos(math.radians(5)), math.sin(math.radians(5))
        cy, sy = math.cos(math.radians(2)), math.sin(math.radians(2))
        F = [T * cp * cy, T * cp * sy, -T * sp]  # FGForce::UpdateCustomTransformMatrix
        r = [v * U.FT for v in _structural_to_body_ft(ENGINE_IN, CG_IN)]
        M = _cross(r, F)
        for x, y in zip(F, rec["jsbsim"]["prop"]["force"]):
            assert y == pytest.approx(x, rel=1e-12, abs=1e-9)
        for x, y in zip(M, rec["jsbsim"]["prop"]["moment"]):
            assert y == pytest.approx(x, rel=1e-12, abs=1e-9)


# -- trims and accelerations --------------------------------------------------------------------

def test_jsbsim_trim_and_its_accelerations_at_that_state():
    # fleet.md: FGTrim trims the c172x at 90 KCAS, 5000 ft
    p, _ = trim.trim_point("c172x", 5000.0, 90.0)
    assert p["trimmed"]
    st = {"altitude": 5000.0 * U.FT, "speed": p["airspeed"], "throttle": p["throttle"][0]}
    st.update({k: p[k] for k in ("alpha", "beta", "theta", "phi", "elevator", "aileron", "rudder")})
    acc = trim.accelerations("c172x", st)
    for k in ("elevator", "aileron", "rudder"):  # the bisection finds the command for 1e-15 rad
        assert acc["surfaces"][k]["position"] == pytest.approx(st[k], abs=1e-14)
    # the same state gives the same accelerations FGTrim ended with: 1e-8 m/s^2 and rad/s^2
    # (both are JSBSim's own; the alphadot fixed point differs from FGTrim's last frame only by
    # round-off of the iteration)
    for k, v in p["accelerations"].items():
        assert acc["accelerations"][k] == pytest.approx(v, abs=1e-8)
    # FGTrim's own tolerance: 1e-3 ft/s^2 on udot, wdot (FGTrim::SetMode, tFull)
    assert abs(p["accelerations"]["udot"]) < 1e-3 * U.FT
    assert abs(p["accelerations"]["wdot"]) < 1e-3 * U.FT


# -- fleet, comparison, report -------------------------------------------------------------------

def test_fleet_classification():
    d = fleet.fleet()
    by = {r["name"]: r["class"] for r in d["aircraft"]}
    # jsbsim-fleet.md's counts: 42 powered fixed-wing airplanes, 5 gliders
    assert d["counts"]["airplane"] == 42
    assert sorted(n for n, c in by.items() if c == "glider") == \
        ["SGS", "Shuttle", "minisgs", "sgs126", "sgs233"]
    assert by["X15"] == by["x24b"] == "rocket_plane"
    assert by["ah1s"] == "rotorcraft" and by["F450"] == "multirotor"
    assert by["weather-balloon"] == "lighter_than_air" and by["blank"] == "empty"
    # every folder but `blank` loads; six need a FlightGear property at run_ic (fleet.md: L17,
    # Pterosaur, dr1, f104, fokker100, fokker50), and the message names it
    rec = {r["name"]: r for r in d["aircraft"]}
    assert d["load_in_jsbsim"] == d["folders"] - 1
    failing = sorted(n for n, r in rec.items() if r.get("loads_in_jsbsim")
                     and not r["runs_ic_in_jsbsim"])
    assert failing == ["L17", "Pterosaur", "dr1", "f104", "fokker100", "fokker50"]
    assert "/sim/model/pushback/position-norm" in rec["dr1"]["load_message"]


def test_compare_reports_the_largest_scaled_difference(analytic_doc):
    fs = []
    for rec in analytic_doc["states"]:
        js = rec["jsbsim"]
        fs.append({part: {"force": list(js[part]["force"]), "moment": list(js[part]["moment"])}
                   for part in ("aero", "prop")})
    i = 7
    fs[i]["aero"]["moment"][1] += 3e-6 * analytic_doc["states"][i]["jsbsim"]["scale"]["moment_pitch"]
    c = flightsim_side.compare(analytic_doc, fs, "both")
    assert c["aero"]["max_relative"]["M"] == pytest.approx(3e-6, rel=1e-6)
    assert c["aero"]["state"]["M"] == i
    assert c["aero"]["max_relative"]["X"] == 0.0 and c["prop"]["max_relative"]["N"] == 0.0


def test_flightsim_missing_is_not_run_never_a_value(tmp_path, analytic_doc):
    missing = str(tmp_path / "no-flightsim")
    t = flightsim_side.trim(missing, ANALYTIC, 1524.0, 50.0)
    assert t == {"trimmed": False, "message": f"not run: no flightsim binary ({missing})"}
    loads, msg = flightsim_side.loads(missing, ANALYTIC, analytic_doc)
    assert loads is None and msg.startswith("not run")
    rows = [{"name": "analytic", "class": "airplane", "loads": True, "states": 3, "settled": 3,
             "forces": {"not_run": msg},
             "trim": {"trimmed": 1, "altitude_ft": 5000.0, "points": [
                 {"kcas": 90, "altitude_ft": 5000.0, "trimmed": True, "alpha": 0.02,
                  "theta": 0.02, "elevator": 0.07, "throttle": [0.7], "flightsim": t}]},
             "modes": {"ok": False, "message": msg}}]
    page = report.render(rows, {"folders": 1, "counts": {"airplane": 1}}, {
        "jsbsim": jsbsim.__version__, "flightsim": missing})
    line = next(ln for ln in page.splitlines() if ln.startswith("| analytic | airplane"))
    cells = [c.strip() for c in line.split("|")[1:-1]]
    assert cells[4] == "not run" and cells[6] == "not run" and cells[7] == "not run"
    side = next(ln for ln in page.splitlines() if ln.startswith("| analytic | 90"))
    cells = [c.strip() for c in side.split("|")[1:-1]]
    assert cells[2] == "1.146" and cells[3] == ""  # JSBSim's alpha in degrees; flightsim's empty


def test_accelerations_command_reads_flightsim_trim_json(tmp_path):
    import json
    from jsbsim_compare import cli
    p, _ = trim.trim_point("c172x", 5000.0, 90.0)
    # the document `flightsim trim --json` prints (condition + trim), with JSBSim's trim in it
    doc = {"condition": {"altitude": 5000.0 * U.FT, "speed": p["airspeed"], "gamma": 0.0},
           "trim": {k: p[k] for k in ("alpha", "beta", "theta", "phi", "elevator", "aileron",
                                      "rudder")}}
    doc["trim"]["throttle"] = p["throttle"][0]
    src, out = tmp_path / "trim.json", tmp_path / "acc.json"
    src.write_text(json.dumps(doc))
    assert cli.main(["accelerations", "c172x", "--state", str(src), "--json", str(out)]) == 0
    acc = json.loads(out.read_text())["accelerations"]
    for k, v in p["accelerations"].items():  # as test_jsbsim_trim_and_its_accelerations_...
        assert acc[k] == pytest.approx(v, abs=1e-8)


# -- flightsim's loads equal JSBSim's at JSBSim's states (issue 28, Deliver 3 and 4) ------------

ROOT = os.path.dirname(os.path.dirname(HERE))
FLIGHTSIM = os.environ.get("FLIGHTSIM_EXE") or os.path.join(ROOT, "build", "bin", "flightsim")
# flightsim evaluates JSBSim's own functions in double precision at JSBSim's air data, with
# JSBSim's unit factors: what is left is round-off of a few hundred operations and of the 12
# digits `flightsim loads --json` prints (measured over the fleet's 200-state runs: at most
# 1e-11 of the force scale). 1e-9 is far below any modelling error (a wrong unit factor, axis
# sign, reference point, CG or a property defaulted differently is 1e-4 to 1 of the scale) and
# 1000 times tighter than the 1e-6. Piston airplanes are not here: their thrust is
# JSBSim's iterated propeller rpm (FGPropulsion::GetSteadyState), met only to about 1e-6.
LOADS_TOL = 1e-9


# (aircraft, altitude_ft, parts compared): the c172x at -500 ft, where its automatic mixture
# control (mixture = P / 2117 psf, its table clamped at 1) gives flightsim's mixture 1 (above
# sea level it leans the engine, which flightsim's controls cannot: such states are left out,
# counted), its aerodynamics only: its propeller's thrust is not JSBSim's yet
# (docs/jsbsim-fleet.md). No turboprop (DHC6, pc7, L410, fokker50, pogo-jsbsim) is here: JSBSim's
# loads at these states are not the turboprop's steady state. At dt = 0 (run_ic)
# FGTurboProp::Calculate is in its tpTrim phase, whose power is 0 (no engine torque in the roll
# moment), and FGPropulsion::GetSteadyState's 0.5 s steps let the IELU torque limiter hold the
# engine down while the propeller is slow, so the propeller stays at a low, history-dependent rpm
# (the pc7 at 5000 ft, Mach 0.2, throttle 0.8: 1862 rpm, -380 lbf, IELU on; run forward in time
# it governs at 2200 rpm, 520 lbf). Measured with the aerodynamics left out (50 states, seed 1):
# the pc7's prop X up to 5e-2 of the force scale. flightsim's turboprop equals JSBSim's
# time-marched steady state to the printed digits instead (ctest
# JsbsimTurboprop.SteadyStatesEqualJsbsimsOwn); the turboprops' aerodynamics also read
# properties flightsim does not supply yet.
@pytest.mark.parametrize("name, altitude_ft, parts", [
    ("c172x", -500.0, ("aero",)), ("737", None, ("aero", "prop")),
    ("XB-70", None, ("aero", "prop")), ("sgs233", None, ("aero",)), ("SGS", None, ("aero",)),
    ("F80C", None, ("aero", "prop")), ("A4", None, ("aero", "prop")),
    ("787-8", None, ("aero", "prop"))])
def test_flightsim_loads_equal_jsbsims(name, altitude_ft, parts):
    if not os.path.exists(FLIGHTSIM):
        pytest.skip(f"no flightsim binary at {FLIGHTSIM} (ctest sets FLIGHTSIM_EXE)")
    doc = states.forces(name, n=12, seed=5, altitude_ft=altitude_ft)
    fs, msg = flightsim_side.loads(FLIGHTSIM, doc["file"], doc)
    assert fs is not None, msg
    c = flightsim_side.compare(doc, fs, flightsim_side.aileron_source(doc["file"]))
    assert c["states"] >= 6, c  # most of the 12 are compared (the rest counted in left_out)
    worst = {p: max(c[p]["max_relative"].values()) for p in parts}
    assert all(w <= LOADS_TOL for w in worst.values()), (worst, c)
