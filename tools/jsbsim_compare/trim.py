"""JSBSim's own trim (FGTrim) over the speed grid, JSBSim's accelerations at a given state, and
the wall time of load + FGTrim + FGLinearization.

FGTrim as fleet.md measured it: a fresh model per point, an initial-condition file at the
altitude and KCAS (gamma 0, heading north, engines `<running>-1`), mixture 1, magnetos 3, then
`simulation/do_simple_trim = 1` (FGTrim::DoTrim in mode tFull). Success leaves the trimmed state
in the model; failure raises jsbsim.TrimFailureError ("Trim Failed").
"""

import os
import tempfile
import time

import jsbsim

from . import units as U
from .model import LoadError, Model, captured_stderr, write_ic_file
from .states import StateSetter

GRID_KCAS = (50, 70, 90, 120, 160, 200, 250, 300, 350)


def _accelerations(f):
    return {"udot": f["accelerations/udot-ft_sec2"] * U.FT,
            "vdot": f["accelerations/vdot-ft_sec2"] * U.FT,
            "wdot": f["accelerations/wdot-ft_sec2"] * U.FT,
            "pdot": f["accelerations/pdot-rad_sec2"],
            "qdot": f["accelerations/qdot-rad_sec2"],
            "rdot": f["accelerations/rdot-rad_sec2"]}


def aileron(m):
    """flightsim's aileron from JSBSim's positions: (right - left) / 2, flightsim's reader
    taking fcs/left-aileron-pos-rad = -aileron and fcs/right-aileron-pos-rad = +aileron
    (differential ailerons, as the c172x's, make the two unequal); where the file gives its own
    unsided fcs/aileron-pos-rad (the F-16's), which flightsim flies as -aileron, minus that."""
    if m.has("fcs/aileron-pos-rad"):
        return -m.get("fcs/aileron-pos-rad")
    return 0.5 * (m.get("fcs/right-aileron-pos-rad", 0.0) - m.get("fcs/left-aileron-pos-rad", 0.0))


def trim_point(aircraft, altitude_ft, kcas, workdir=None, default_missing=False):
    """One FGTrim at (altitude, KCAS), level. Returns (dict: trimmed, values, message, the
    properties defaulted to 0; the model). A model that reads a property nothing defines stops
    as fleet.md measured; with default_missing those properties are created at 0 first."""
    t0 = time.perf_counter()
    m = Model(aircraft, default_missing=default_missing)
    workdir = workdir or tempfile.mkdtemp(prefix="jsbsim_ic_")
    ic = os.path.join(workdir, "ic.xml")
    write_ic_file(ic, altitude_ft, kcas)
    log = []
    out = {"kcas": kcas, "altitude_ft": altitude_ft}
    t1 = None
    try:
        with captured_stderr(log):
            m.fdm.load_ic(ic, False)
        for i in range(m.n_engines):
            m.set(f"fcs/mixture-cmd-norm[{i}]", 1.0)
        m.set("propulsion/magneto_cmd", 3)
        m.run_ic()
        t1 = time.perf_counter()
        with captured_stderr(log):
            m.fdm["simulation/do_simple_trim"] = 1
        out["trimmed"] = True
    except jsbsim.TrimFailureError:
        out["trimmed"] = False
        out["message"] = "Trim Failed"
    except Exception as e:  # a missing property, an engine that cannot start, ...
        out["trimmed"] = False
        out["message"] = " ".join(f"{type(e).__name__}: {e}".split("\n")[0].split())
    out["trim_s"] = time.perf_counter() - (t1 or t0)
    out["load_s"] = m.load_s
    if m.defaulted:
        out["defaulted"] = list(m.defaulted)
    f = m.fdm
    if out["trimmed"]:
        out.update(alpha=f["aero/alpha-rad"], theta=f["attitude/theta-rad"],
                   phi=f["attitude/phi-rad"], beta=f["aero/beta-rad"],
                   elevator=m.get("fcs/elevator-pos-rad", 0.0),
                   aileron=aileron(m),
                   rudder=m.get("fcs/rudder-pos-rad", 0.0),
                   throttle=[m.get(f"fcs/throttle-pos-norm[{i}]", 0.0)
                             for i in range(m.n_engines)],
                   airspeed=f["velocities/vt-fps"] * U.FT, cas=f["velocities/vc-kts"] * U.KT,
                   accelerations=_accelerations(f))
    return out, m


def trim_grid(aircraft, altitude_ft=5000.0, speeds=GRID_KCAS):
    """FGTrim at each speed, as fleet.md measured; a model that stops on a property nothing
    defines is trimmed again with those properties at 0 (point["with_defaults"])."""
    points = []
    for v in speeds:
        try:
            p, _ = trim_point(aircraft, altitude_ft, v)
            if not p["trimmed"] and "does not exist" in p.get("message", ""):
                p["with_defaults"], _ = trim_point(aircraft, altitude_ft, v, default_missing=True)
        except LoadError as e:
            p = {"kcas": v, "altitude_ft": altitude_ft, "trimmed": False, "message": str(e)}
        points.append(p)
    return {"aircraft": aircraft, "jsbsim_version": jsbsim.__version__,
            "altitude_ft": altitude_ft, "points": points,
            "trimmed": sum(1 for p in points if p["trimmed"]),
            "trimmed_with_defaults": sum(1 for p in points if p["trimmed"] or
                                         p.get("with_defaults", {}).get("trimmed"))}


def timing(aircraft, altitude_ft=5000.0, kcas=120.0, repeat=5):
    """Wall time (median of `repeat`) of JSBSim's load, FGTrim and FGLinearization, in process
    (the Python package's interpreter start-up and import excluded; give bench/peers.py both)."""
    rows = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        p, m = trim_point(aircraft, altitude_ft, kcas)
        t1 = time.perf_counter()
        lin_s = None
        if p["trimmed"]:
            t2 = time.perf_counter()
            with captured_stderr([]):
                lin = jsbsim.FGLinearization(m.fdm)
                _ = lin.system_matrix
            lin_s = time.perf_counter() - t2
        rows.append({"load_s": p["load_s"], "trim_s": p["trim_s"], "whole_s": t1 - t0,
                     "linearization_s": lin_s, "trimmed": p["trimmed"]})

    def med(k):
        v = sorted(r[k] for r in rows if r[k] is not None)
        return v[len(v) // 2] if v else None

    return {"aircraft": aircraft, "kcas": kcas, "altitude_ft": altitude_ft, "repeat": repeat,
            "median": {k: med(k) for k in ("load_s", "trim_s", "linearization_s", "whole_s")},
            "runs": rows}


# --------------------------------------------------------------------------------------------
# JSBSim's own accelerations at a state (e.g. flightsim's trim): the equilibrium check.

def _solve_command(m, cmd_prop, position, target, settle, lo=-1.0, hi=1.0):
    """The command in [lo, hi] whose position (after the FCS) is `target`, by bisection on the
    FCS's monotone map (aerosurface_scale and kinematic are piecewise linear and monotone);
    the achieved position is returned with it (it is the target where the travel allows)."""
    def pos(c):
        m.set(cmd_prop, c)
        settle()
        return position()

    plo, phi = pos(lo), pos(hi)
    sign = 1.0 if phi >= plo else -1.0
    if sign * target <= sign * plo:
        return lo, plo
    if sign * target >= sign * phi:
        return hi, phi
    for _ in range(60):  # 2^-60 of the travel: below round-off of the position
        mid = 0.5 * (lo + hi)
        pm = pos(mid)
        if sign * (pm - target) < 0:
            lo = mid
        else:
            hi = mid
    c = 0.5 * (lo + hi)
    return c, pos(c)


def accelerations(aircraft, state):
    """JSBSim's body accelerations at `state` (SI, rad; keys as `flightsim trim --json`'s
    condition and trim: altitude, speed, alpha, beta, theta, phi, elevator, aileron, rudder,
    throttle, p/q/r optional). Surfaces are matched by solving for their commands; alphadot is
    JSBSim's own (hold-down off; run_ic repeated until it is a fixed point of the accelerations
    it gives, i.e. consistent with the state)."""
    m = Model(aircraft)
    setter = StateSetter(m, hold_alphadot=False)
    setter.set_ic(state["altitude"] / U.FT, vt_fps=state["speed"] / U.FT,
                  alpha=state.get("alpha", 0.0), beta=state.get("beta", 0.0),
                  theta=state.get("theta", 0.0), phi=state.get("phi", 0.0),
                  p=state.get("p", 0.0), q=state.get("q", 0.0), r=state.get("r", 0.0))
    setter.set_commands(throttle=state.get("throttle", 0.0))
    settle = setter.settle
    achieved = {}
    for name, cmd, position in (
            ("elevator", "fcs/elevator-cmd-norm", lambda: m.get("fcs/elevator-pos-rad", 0.0)),
            ("rudder", "fcs/rudder-cmd-norm", lambda: m.get("fcs/rudder-pos-rad", 0.0)),
            ("aileron", "fcs/aileron-cmd-norm", lambda: aileron(m))):
        if m.has(cmd) and name in state:
            c, p = _solve_command(m, cmd, position, state[name], settle)
            achieved[name] = {"command": c, "position": p, "target": state[name]}
    # flightsim's throttle is the position; a file's FCS may scale the command (the F-16's
    # pure_gain of 2): the command that gives it, where the position is not the command
    for i in range(m.n_engines):
        pos = f"fcs/throttle-pos-norm[{i}]"
        if "throttle" in state and abs(m.get(pos, 0.0) - state["throttle"]) > 1e-12:
            _solve_command(m, f"fcs/throttle-cmd-norm[{i}]", lambda pos=pos: m.get(pos, 0.0),
                           state["throttle"], settle, lo=0.0, hi=1.0)
    achieved["throttle"] = [m.get(f"fcs/throttle-pos-norm[{i}]", 0.0) for i in range(m.n_engines)]
    passes, change, moving = settle()
    st, loads = setter.read()
    f = m.fdm
    return {"aircraft": m.name, "state": st, "surfaces": achieved,
            "theta": f["attitude/theta-rad"], "phi": f["attitude/phi-rad"],
            "accelerations": _accelerations(f), "settle": {"passes": passes, "change": change, "moving": moving},
            "note": "WGS84 rotating Earth, JSBSim's gravity at the altitude (flat-Earth models "
                    "differ by about 1e-3 m/s^2 from Earth rate and gravity terms)"}
