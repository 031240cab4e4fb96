"""Random states inside a model's tables, set exactly in JSBSim, and the loads JSBSim computes.

What each property holds (JSBSim-Team/jsbsim, src/):
- forces/fb{x,y,z}-aero-lbs: FGAerodynamics::GetForces, the aerodynamic force in body axes
  (x forward, y right, z down), lbf: the axes' functions summed and turned from wind, stability
  or axial/normal axes to body axes (FGAerodynamics::Run), plus the "at CG" functions.
- moments/{l,m,n}-aero-lbsft: FGAerodynamics::GetMoments, about the CG, body axes, lbf ft:
  the moment functions (about AERORP, turned to body axes) + vDXYZcg x F, vDXYZcg the AERORP
  (shifted by AeroRPShift) minus the CG in body axes, ft (FGAerodynamics::Run).
- forces/fb{x,y,z}-prop-lbs, moments/{l,m,n}-prop-lbsft: FGPropulsion::GetForces/GetMoments,
  the sum over thrusters of FGForce::GetBodyForces (thrust turned by the thruster's
  orientation) and vM = vMn + vDXYZ x vFb (vDXYZ = MassBalance->StructuralToBody(location),
  i.e. about the CG), body axes, lbf and lbf ft; a propeller's torque and gyroscopic moment
  are in vMn.
- aero/alphadot-rad_sec: FGAuxiliary::Run, from the previous frame's body accelerations
  vUVWdot; with forces/hold-down = 1, FGAccelerations::CalculateUVWdot sets vUVWdot to zero,
  so alphadot and betadot are exactly 0. Aerodynamics and propulsion do not read hold-down.

How a state is set (FGFDMExec::RunIC: Initialize(IC) runs every model once, then once more,
both at dt = 0): the IC properties (altitude, calibrated airspeed or Mach, alpha, beta, body
rates) and the pilot's commands are set, trim status is set (FGKinemat::Run and the actuators
then reach their command in one frame), and run_ic() is repeated, each time followed by
FGPropulsion::GetSteadyState (the engines' spool and RPM at this throttle and air data, as
FGTrim's evaluations use), until positions and loads no longer change: the loads then belong
to the air data, rates and positions JSBSim reports, with aero/cl-squared (FGAerodynamics::Run
takes it from the previous frame's lift) of this same state.
"""

import math

import numpy as np

from . import units as U
from .model import Model, engine_files, table_ranges

LOAD_PROPS = {
    "aero": ("forces/fbx-aero-lbs", "forces/fby-aero-lbs", "forces/fbz-aero-lbs",
             "moments/l-aero-lbsft", "moments/m-aero-lbsft", "moments/n-aero-lbsft"),
    "prop": ("forces/fbx-prop-lbs", "forces/fby-prop-lbs", "forces/fbz-prop-lbs",
             "moments/l-prop-lbsft", "moments/m-prop-lbsft", "moments/n-prop-lbsft"),
}
COMPONENTS = ("X", "Y", "Z", "L", "M", "N")

# Defaults where the model's tables say nothing (stated in docs/jsbsim-fleet.md).
DEFAULTS = {
    "altitude_ft": (1000.0, 20000.0),  # above any ground effect of the fleet (h_b-mac-ft large)
    "alpha_deg": (-5.0, 15.0),
    "beta_deg": (-8.0, 8.0),
    "kcas": (50.0, 200.0),
    "p_hat": (-0.1, 0.1),  # p b / (2 V)
    "q_hat": (-0.03, 0.03),  # q c / (2 V)
    "r_hat": (-0.1, 0.1),  # r b / (2 V)
}
# Where a piston engine at mixture 1 runs (sampling_ranges).
PISTON_CEILING_FT = 9000.0
PISTON_MACH = 0.9
# The union of the breakpoint ranges of every aerodynamic table reading the variable, capped to
# flight-like values (a 737 table of beta runs to 90 deg; states are drawn where airplanes fly).
CAPS = {"alpha_deg": (-15.0, 30.0), "beta_deg": (-20.0, 20.0), "mach": (0.05, 2.5)}

# The loads are converged when two successive passes agree to this fraction of the force scale
# (the iteration is a fixed point of the same arithmetic: it stops at round-off, ~1e-15).
SETTLE_TOL = 1e-13
SETTLE_MAX = 30


def settled(rec):
    """Whether a state's loads and positions reached their fixed point (StateSetter.settle).
    Some never do: governed propellers (B17, c310, DHC6, L410, pc7, ...), whose RPM keeps
    moving in FGPropulsion::GetSteadyState's 0.5 s steps; flight-control integrators (f22's
    rate-command FCS), which wind at every frame; a time-driven wing (Pterosaur). Such a
    state's loads are not a function of the state, and are left out of the comparison."""
    return rec["settle"]["passes"] < SETTLE_MAX or rec["settle"]["change"] <= SETTLE_TOL


def sampling_ranges(xml_path):
    """The ranges the states are drawn in, and where each comes from."""
    tr = table_ranges(xml_path)
    out = {}

    deg = 180.0 / math.pi
    for key, props in (("alpha_deg", ("aero/alpha-rad", "aero/alpha-wing-rad", "aero/alpha-deg")),
                       ("beta_deg", ("aero/beta-rad", "aero/beta-deg", "aero/mag-beta-rad",
                                     "aero/mag-beta-deg"))):
        found = []
        for p in props:
            if p in tr:
                s = 1.0 if p.endswith("-deg") else deg
                lo, hi = tr[p][0] * s, tr[p][1] * s
                if "mag-" in p:  # a table of |beta| covers -hi..hi
                    lo = -hi
                found.append((lo, hi, p))
        cap = CAPS[key]
        lo = max(min([f[0] for f in found], default=cap[0]), cap[0])
        hi = min(max([f[1] for f in found], default=cap[1]), cap[1])
        if found and hi > lo:
            out[key] = {"range": [lo, hi], "from": "tables of " + ", ".join(f[2] for f in found)
                        + f" (capped to {cap[0]:g}..{cap[1]:g})"}
        else:
            out[key] = {"range": list(DEFAULTS[key]), "from": "default"}
    if "velocities/mach" in tr:
        cap = CAPS["mach"]
        lo, hi = tr["velocities/mach"]
        lo, hi = max(lo, cap[0]), min(hi, cap[1])
        if hi > lo:
            out["mach"] = {"range": [lo, hi], "from": "tables of velocities/mach"
                           f" (capped to {cap[0]:g}..{cap[1]:g})"}
    if "mach" not in out:
        out["kcas"] = {"range": list(DEFAULTS["kcas"]), "from": "default"}
    out["altitude_ft"] = {"range": list(DEFAULTS["altitude_ft"]), "from": "default"}
    if any(kind == "piston_engine" for kind, _ in engine_files(xml_path)):
        # at mixture 1 a piston engine is richer than FGPiston's MIXTURE table above about
        # 9,500 ft and stops (docs/jsbsim.md); its inlet model ends below Mach 1 (flightsim's)
        out["altitude_ft"] = {"range": [DEFAULTS["altitude_ft"][0], PISTON_CEILING_FT],
                              "from": f"default, capped at {PISTON_CEILING_FT:g} ft for a "
                              "piston engine at mixture 1"}
        if "mach" in out and out["mach"]["range"][1] > PISTON_MACH:
            out["mach"]["range"][1] = PISTON_MACH
            out["mach"]["from"] += f", capped at {PISTON_MACH:g} for a piston engine"
    for k in ("p_hat", "q_hat", "r_hat"):
        out[k] = {"range": list(DEFAULTS[k]), "from": "default"}
    for k in ("elevator_cmd", "aileron_cmd", "rudder_cmd"):
        out[k] = {"range": [-1.0, 1.0], "from": "the FCS's whole command travel (positions "
                  "follow from the file's own channels and their limits)"}
    out["throttle_cmd"] = {"range": [0.0, 1.0], "from": "the whole throttle travel"}
    return out


def draw(ranges, n, seed):
    """n requested states, uniform in each range (numpy's PCG64 from the seed)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        s = {}
        for k, v in ranges.items():
            lo, hi = v["range"]
            s[k] = float(rng.uniform(lo, hi))
        out.append(s)
    return out


class StateSetter:
    """Sets states in one loaded model and reads what JSBSim computes at them."""

    def __init__(self, model: Model, hold_alphadot=True):
        self.m = model
        self.f = model.fdm
        model.start_engines()
        # alphadot and betadot held at exactly 0 (see the module's docstring)
        self.f["forces/hold-down"] = 1 if hold_alphadot else 0
        # positions reach their commands in one frame (FGKinemat::Run, FGActuator::Run)
        self.f.set_trim_status(True)
        self.S = self.f["metrics/Sw-sqft"]
        self.b = self.f["metrics/bw-ft"]
        self.c = self.f["metrics/cbarw-ft"]

    def set_ic(self, altitude_ft, kcas=None, mach=None, vt_fps=None, alpha=0.0, beta=0.0,
               p=0.0, q=0.0, r=0.0, theta=None, phi=0.0):
        f = self.f
        f["ic/lat-geod-deg"] = 0.0
        f["ic/long-gc-deg"] = 0.0
        f["ic/psi-true-rad"] = 0.0
        f["ic/h-sl-ft"] = altitude_ft
        if mach is not None:
            f["ic/mach"] = mach
        elif kcas is not None:
            f["ic/vc-kts"] = kcas
        else:
            f["ic/vt-fps"] = vt_fps
        f["ic/alpha-rad"] = alpha
        f["ic/beta-rad"] = beta
        f["ic/phi-rad"] = phi
        if theta is not None:
            f["ic/theta-rad"] = theta
        else:
            f["ic/gamma-rad"] = 0.0
        f["ic/p-rad_sec"] = p
        f["ic/q-rad_sec"] = q
        f["ic/r-rad_sec"] = r

    def set_commands(self, elevator=0.0, aileron=0.0, rudder=0.0, throttle=0.0):
        m = self.m
        m.set("fcs/elevator-cmd-norm", elevator)
        m.set("fcs/aileron-cmd-norm", aileron)
        m.set("fcs/rudder-cmd-norm", rudder)
        for p in ("fcs/pitch-trim-cmd-norm", "fcs/roll-trim-cmd-norm", "fcs/yaw-trim-cmd-norm",
                  "fcs/flap-cmd-norm", "fcs/speedbrake-cmd-norm", "fcs/spoiler-cmd-norm"):
            m.set(p, 0.0)
        m.set("gear/gear-cmd-norm", 0.0)  # retractable gear up (flightsim's default)
        for i in range(m.n_engines):
            m.set(f"fcs/throttle-cmd-norm[{i}]", throttle)
            m.set(f"fcs/mixture-cmd-norm[{i}]", 1.0)
            # a governed propeller's lever at its maximum rpm, as flightsim's
            # (Propeller::advance 1; JSBSim's default 0 governs to the minimum rpm)
            m.set(f"fcs/advance-cmd-norm[{i}]", 1.0)

    def settle(self):
        """run_ic() + steady engines until the loads and positions are a fixed point; returns
        (passes, last change of the loads relative to the force scale, what still moved:
        "aero", "prop" or "positions" (rad), the largest part)."""
        last = None
        change, moving = math.inf, None
        for k in range(1, SETTLE_MAX + 1):
            self.m.run_ic()
            if self.m.n_engines:
                self.f.get_propulsion().get_steady_state()
                self.m.run_ic()  # the aerodynamics again, with the steady engines (propwash)
            cur = (self.loads_raw(), self.positions_raw())
            scale = max(abs(self.f["aero/qbar-psf"]) * self.S, 1.0)
            if last is not None:
                d = {"aero": max(abs(a - b) for a, b in zip(cur[0][:6], last[0][:6])) / scale,
                     "prop": max(abs(a - b) for a, b in zip(cur[0][6:], last[0][6:])) / scale,
                     "positions": max([abs(a - b) for a, b in zip(cur[1], last[1])] or [0.0])}
                change = max(d["aero"], d["prop"])
                if change <= SETTLE_TOL and d["positions"] <= SETTLE_TOL:
                    return k, change, None
                moving = max(d, key=d.get)
            last = cur
        return SETTLE_MAX, change, moving

    def loads_raw(self):
        # a model without engines has no propulsion properties (FGPropulsion::bind): zero loads
        return [self.m.get(p, 0.0) for p in LOAD_PROPS["aero"] + LOAD_PROPS["prop"]]

    def positions_raw(self):
        m = self.m
        out = [m.get(p, 0.0) for p in ("fcs/elevator-pos-rad", "fcs/left-aileron-pos-rad",
                                        "fcs/right-aileron-pos-rad", "fcs/rudder-pos-rad")]
        out += [m.get(f"fcs/throttle-pos-norm[{i}]", 0.0) for i in range(m.n_engines)]
        return out

    def read(self):
        """The state JSBSim actually had (SI, rad) and its loads (SI, body axes, about the CG)."""
        f, m = self.f, self.m
        qbar = f["aero/qbar-psf"] * U.PSF
        S = self.S * U.FT**2
        b = self.b * U.FT
        c = self.c * U.FT
        st = {
            "altitude": f["position/h-sl-ft"] * U.FT,
            "altitude_agl": f["position/h-agl-ft"] * U.FT,
            "density": f["atmosphere/rho-slugs_ft3"] * U.SLUGFT3,
            "pressure": f["atmosphere/P-psf"] * U.PSF,
            "temperature": f["atmosphere/T-R"] * U.RANKINE,
            "density_altitude": f["atmosphere/density-altitude"] * U.FT,
            "speed_of_sound": f["atmosphere/a-fps"] * U.FT,
            "airspeed": f["velocities/vt-fps"] * U.FT,
            "cas": f["velocities/vc-kts"] * U.KT,
            "mach": f["velocities/mach"],
            "qbar": qbar,
            "uvw": [f["velocities/u-aero-fps"] * U.FT, f["velocities/v-aero-fps"] * U.FT,
                    f["velocities/w-aero-fps"] * U.FT],
            "euler": [f["attitude/phi-rad"], f["attitude/theta-rad"], f["attitude/psi-rad"]],
            "alpha": f["aero/alpha-rad"],
            "beta": f["aero/beta-rad"],
            "alphadot": f["aero/alphadot-rad_sec"],
            "betadot": f["aero/betadot-rad_sec"],
            "pqr": [f["velocities/p-aero-rad_sec"], f["velocities/q-aero-rad_sec"],
                    f["velocities/r-aero-rad_sec"]],
            "elevator": m.get("fcs/elevator-pos-rad", 0.0),
            "left_aileron": m.get("fcs/left-aileron-pos-rad", 0.0),
            "right_aileron": m.get("fcs/right-aileron-pos-rad", 0.0),
            # the aileron position with no side that some files give (the F-16's)
            "unsided_aileron": m.get("fcs/aileron-pos-rad", None),
            "rudder": m.get("fcs/rudder-pos-rad", 0.0),
            "throttle": [m.get(f"fcs/throttle-pos-norm[{i}]", 0.0) for i in range(m.n_engines)],
            # a file's FCS may lean it (c172x, c310: automatic mixture control of P-psf)
            "mixture": [m.get(f"fcs/mixture-pos-norm[{i}]", 1.0) for i in range(m.n_engines)],
            "flaps_deg": m.get("fcs/flap-pos-deg", 0.0),
            "gear": m.get("gear/gear-pos-norm", None),
            "speedbrake": m.get("fcs/speedbrake-pos-norm", None),
            "spoiler": m.get("fcs/spoiler-pos-norm", None),
            "cl_squared": m.get("aero/cl-squared", None),
            # each engine's steady state, for a comparison engine by engine
            "engine_rpm": [m.get(f"propulsion/engine[{i}]/engine-rpm", None)
                           for i in range(m.n_engines)],
            "thrust": [m.get(f"propulsion/engine[{i}]/thrust-lbs", 0.0) * U.LBF
                       for i in range(m.n_engines)],
            "engine_running": [bool(m.get(f"propulsion/engine[{i}]/set-running", 0.0))
                               for i in range(m.n_engines)],
            "fuel_mass": m.get("propulsion/total-fuel-lbs", 0.0) * U.LB,
            "cg_structural": [f["inertia/cg-x-in"] * U.IN, f["inertia/cg-y-in"] * U.IN,
                              f["inertia/cg-z-in"] * U.IN],
        }
        # flightsim's aileron (docs/jsbsim.md): left = -aileron, right = +aileron
        st["aileron"] = 0.5 * (st["right_aileron"] - st["left_aileron"])
        raw = self.loads_raw()
        loads = {
            "aero": {"force": [v * U.LBF for v in raw[0:3]],
                     "moment": [v * U.LBFFT for v in raw[3:6]]},
            "prop": {"force": [v * U.LBF for v in raw[6:9]],
                     "moment": [v * U.LBFFT for v in raw[9:12]]},
            "scale": {"force": qbar * S, "moment_lateral": qbar * S * b,
                      "moment_pitch": qbar * S * c},
        }
        return st, loads

    def at(self, requested):
        """Sets one drawn state; returns the record of what JSBSim had and gave."""
        r = requested
        alt = r["altitude_ft"]
        alpha = math.radians(r["alpha_deg"])
        beta = math.radians(r["beta_deg"])
        # the rates are drawn nondimensional: they need the true airspeed JSBSim will have
        self.set_ic(alt, kcas=r.get("kcas"), mach=r.get("mach"), alpha=alpha, beta=beta)
        self.set_commands(r["elevator_cmd"], r["aileron_cmd"], r["rudder_cmd"], r["throttle_cmd"])
        self.m.run_ic()
        if self.m.n_engines:
            # every state starts its engines afresh (FGPropulsion::InitRunning(-1), which sets
            # throttle and mixture to 1: the commands again after it); else an engine a
            # previous state stopped (a piston engine above its mixture's ceiling) stays stopped
            # at every later state
            self.f["propulsion/set-running"] = -1
            self.set_commands(r["elevator_cmd"], r["aileron_cmd"], r["rudder_cmd"],
                              r["throttle_cmd"])
            self.m.run_ic()
        vt = self.f["velocities/vt-fps"]
        p = r["p_hat"] * 2 * vt / self.b
        q = r["q_hat"] * 2 * vt / self.c
        rr = r["r_hat"] * 2 * vt / self.b
        self.f["ic/p-rad_sec"] = p
        self.f["ic/q-rad_sec"] = q
        self.f["ic/r-rad_sec"] = rr
        passes, change, moving = self.settle()
        st, loads = self.read()
        return {"requested": dict(r, p=p, q=q, r=rr), "state": st, "jsbsim": loads,
                "settle": {"passes": passes, "change": change, "moving": moving}}


def forces(aircraft, n=200, seed=1, altitude_ft=None):
    """The forces subcommand's document for one aircraft (every state at `altitude_ft` if
    given, else drawn in sampling_ranges')."""
    m = Model(aircraft)
    ranges = sampling_ranges(m.xml)
    if altitude_ft is not None:
        ranges["altitude_ft"] = {"range": [altitude_ft, altitude_ft], "from": "given"}
    setter = StateSetter(m)
    records = [setter.at(s) for s in draw(ranges, n, seed)]
    return {
        "aircraft": m.name, "file": m.xml, "jsbsim_version": _version(), "seed": seed,
        "ranges": ranges,
        "reference": {"wing_area": setter.S * U.FT**2, "span": setter.b * U.FT,
                      "chord": setter.c * U.FT},
        "axes": "body: x forward, y right, z down; moments about the CG; SI (N, N m)",
        "alphadot": "held at 0 (forces/hold-down = 1): give flightsim alphadot = betadot = 0",
        "n_engines": m.n_engines,
        "defaulted": {"properties": list(m.defaulted), "value": 0.0,
                      "why": "read by the model, defined by nothing in JSBSim (FlightGear's)"},
        "states": records,
    }


def _version():
    import jsbsim
    return jsbsim.__version__
