"""The flightsim side: its CLI on the same aircraft file, and the comparison with JSBSim.

Interfaces used (flightsim's CLI, JSON on stdout, exit status 0 on success; an error is one
line on stderr):
- `flightsim trim FILE.xml --altitude M --cas M/S --json` (gliders: `--glide`): the document
  `flightsim trim --json` prints today for YAML files (condition, trim: alpha, theta, elevator,
  throttle, ...);
- `flightsim modes FILE.xml --altitude M --cas M/S --json`: longitudinal/lateral modes and
  handling_qualities.verdicts[].level;
- `flightsim loads FILE.xml --states STATES.json --json` (docs/cli/loads.md): STATES.json
  holds, per state of the `forces` document, the air data JSBSim had (its "state": altitude,
  density_altitude, temperature, pressure, density, speed_of_sound, uvw, pqr, alphadot = 0,
  euler) and
  the positions as flightsim's controls (elevator, aileron, rudder, throttle; `states_document`
  says how); the answer is `{"states": [{"aero": {"force": [X, Y, Z], "moment": [L, M, N]},
  "prop": {...}}, ...]}` in N and N m, body axes (x forward, y right, z down), about the CG.
  flightsim's strict reader takes exactly those keys (not the whole forces document, whose
  200 records of some 200 values each are past its cap of 20,000 values).

The loads must be evaluated at JSBSim's air data (density, pressure, temperature, speed of
sound: the state's fields), not at an ISA altitude: JSBSim's standard atmosphere
(FGStandardAtmosphere: geometric to geopotential altitude, R = 1716.56 ft lbf/(slug R)) and
flightsim's (include/flightsim/atmosphere.hpp) part by more than the 1e-6 the comparison asks
for; `atmosphere_gap` measures by how much on the states drawn.
"""

import json
import math
import os
import subprocess
import tempfile

from .model import aero_properties
from .states import COMPONENTS, settled


def run(binary, *args, timeout=120):
    """(document or None, message) of one flightsim command with --json."""
    if not binary or not os.path.exists(binary):
        return None, f"not run: no flightsim binary ({binary})"
    try:
        p = subprocess.run([binary, *map(str, args), "--json"], capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, f"flightsim {args[0]}: timed out after {timeout} s"
    except OSError as e:  # not executable, being rebuilt, ...
        return None, f"not run: flightsim binary {binary}: {e.strerror}"
    if p.returncode != 0:
        msg = (p.stderr.strip() or p.stdout.strip()).splitlines()
        return None, msg[-1] if msg else f"exit status {p.returncode}"
    try:
        return json.loads(p.stdout), ""
    except json.JSONDecodeError as e:
        return None, f"flightsim {args[0]}: output is not JSON ({e})"


def trim(binary, xml, altitude_m, cas_mps, glider=False):
    args = ["trim", xml, "--altitude", repr(altitude_m), "--cas", repr(cas_mps)]
    if glider:
        args.append("--glide")
    doc, msg = run(binary, *args)
    if doc is None:
        return {"trimmed": False, "message": msg}
    t = doc.get("trim", {})
    return {"trimmed": True, "alpha": t.get("alpha"), "theta": t.get("theta"),
            "elevator": t.get("elevator"), "aileron": t.get("aileron"),
            "rudder": t.get("rudder"), "beta": t.get("beta"), "phi": t.get("phi"),
            "throttle": t.get("throttle"), "gamma": doc.get("condition", {}).get("gamma"),
            "speed": doc.get("condition", {}).get("speed"),
            "residual": t.get("residual")}


def modes(binary, xml, altitude_m, cas_mps, glider=False, flying_class=None):
    """flightsim's modes; with a MIL-F-8785C class, their Levels in Category B (cruise)."""
    args = ["modes", xml, "--altitude", repr(altitude_m), "--cas", repr(cas_mps)]
    if glider:
        args.append("--glide")
    if flying_class:
        args += ["--class", flying_class, "--category", "B"]
    doc, msg = run(binary, *args)
    if doc is None:
        return {"ok": False, "message": msg}
    names = [m["name"] for blk in ("longitudinal", "lateral")
             for m in doc.get(blk, {}).get("modes", [])]
    levels = [v.get("level") for v in doc.get("handling_qualities", {}).get("verdicts", [])]
    levels = [lv for lv in levels if lv is not None]
    return {"ok": True, "modes": names, "worst_level": max(levels) if levels else None,
            "class": flying_class, "coupling": doc.get("coupling", 0.0),
            "verdicts": doc.get("handling_qualities", {}).get("verdicts", [])}


AIR_KEYS = ("altitude", "density_altitude", "temperature", "pressure", "density",
            "speed_of_sound", "uvw", "pqr", "alphadot", "euler")


def aileron_source(xml):
    """Which of JSBSim's aileron positions give flightsim's one aileron (its reader: left =
    -aileron, right = +aileron): the one the aerodynamics reads when it reads only one
    ("left": aileron = -left; "right": aileron = right); "both" where it reads both: (right -
    left) / 2, exact only where the two are antisymmetric; "difference" where it reads neither
    but a property the FCS makes of them (the c172x's fcs/effective-aileron-pos = (left -
    right) / 2): (right - left) / 2 again, exact where the FCS reads only their difference, so
    such a state is compared whatever its positions (a wrong guess shows as a mismatch);
    "unsided" where it reads the file's own fcs/aileron-pos-rad (the F-16's, which flightsim flies
    as -aileron, the left aileron's sign: docs/jsbsim.md): aileron = -that position."""
    props = aero_properties(xml)
    if "fcs/aileron-pos-rad" in props:
        return "unsided"
    left = any(p.startswith(("fcs/left-aileron-pos", "fcs/mag-left-aileron")) for p in props)
    right = any(p.startswith(("fcs/right-aileron-pos", "fcs/mag-right-aileron")) for p in props)
    if left and not right:
        return "left"
    if right and not left:
        return "right"
    return "both" if left else "difference"


def controls(state, source):
    """flightsim's controls at a JSBSim state, and why they do not set JSBSim's state (None
    where they do): flightsim has one antisymmetric aileron, one throttle 0..1 for every engine,
    the mixture at 1 and no loads of a stopped piston engine (NoSolutionError: FGPiston stops
    below 80 % of its idle rpm, and flightsim says so rather than give a windmilling thrust)."""
    if source == "unsided":
        aileron = -state["unsided_aileron"]
    elif source == "left":
        aileron = -state["left_aileron"]
    elif source == "right":
        aileron = state["right_aileron"]
    else:
        aileron = state["aileron"]
    thr = state["throttle"] or [0.0]
    why = None
    if source == "both" and abs(state["left_aileron"] + state["right_aileron"]) > 1e-12:
        why = "ailerons not antisymmetric"
    elif max(thr) - min(thr) > 1e-12:
        why = "engines at different throttles"
    elif max(thr) > 1.0:
        why = "throttle position beyond flightsim's 0..1 (the file's FCS scales it)"
    elif any(abs(x - 1.0) > 1e-12 for x in state.get("mixture") or []):
        why = "mixture position not 1 (the file's FCS leans it)"
    elif not all(state.get("engine_running") or [True]):
        why = "an engine stopped in JSBSim"
    elif any(rpm == 0.0 for rpm in state.get("engine_rpm") or []):
        # a turboprop JSBSim leaves at rest (the fokker50's, the L410's: 0 rpm, feathered,
        # no thrust) while it counts as running; flightsim's engine is at its steady state
        why = "a propeller at 0 rpm in JSBSim"
    elif state["mach"] >= 1.0 and any(r is not None for r in state.get("engine_rpm") or []):
        why = "Mach 1 or more with a piston engine (flightsim refuses: beyond its inlet model)"
    return {"elevator": state["elevator"], "aileron": aileron, "rudder": state["rudder"],
            "throttle": thr[0]}, why


def comparable(forces_doc, source):
    """The indices of the states compared (settled in JSBSim, set by flightsim's controls:
    `controls`), and the count of the others by reason."""
    used, left_out = [], {}
    for i, rec in enumerate(forces_doc["states"]):
        if not settled(rec):
            continue
        why = controls(rec["state"], source)[1]
        if why:
            left_out[why] = left_out.get(why, 0) + 1
            continue
        used.append(i)
    return used, left_out


def states_document(forces_doc, source, used):
    """The states file of `flightsim loads` for the states `used` of a forces document."""
    out = []
    for i in used:
        s = forces_doc["states"][i]["state"]
        st = {}
        for k in AIR_KEYS:
            if k == "density_altitude" and k not in s:
                # results recorded before the harness read atmosphere/density-altitude: JSBSim's
                # standard day gives the altitude itself (measured: 2e-11 ft apart at 12,345 ft)
                st[k] = s["altitude"]
            elif k == "euler" and k not in s:
                # results recorded before the harness read the attitude: only the models that
                # read attitude/ properties (Boeing314, L410) need it, and theirs are recorded anew
                continue
            else:
                st[k] = s[k]
        st.update(controls(s, source)[0])
        out.append(st)
    return {"states": out}


def loads(binary, xml, forces_doc):
    """flightsim's loads at the comparable states of a `forces` document (`comparable`; see the
    module's docstring), in their order; (None, flightsim's message) where it refuses, and
    ([], "") where no state is comparable."""
    used, _ = comparable(forces_doc, aileron_source(xml))
    if not used:
        return [], ""
    doc_in = states_document(forces_doc, aileron_source(xml), used)
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(doc_in, f)
        path = f.name
    try:
        doc, msg = run(binary, "loads", xml, "--states", path)
    finally:
        os.unlink(path)
    if doc is None:
        return None, msg
    return doc.get("states"), ""


def compare(forces_doc, fs_states, source):
    """The largest difference of each component over the comparable states (`comparable`: those
    whose JSBSim loads settled and whose state flightsim's controls set; `fs_states` are
    flightsim's loads at them, in order), relative to the state's force scale (qbar S for X, Y,
    Z; qbar S b for L, N; qbar S c for M), aero and prop separately; the others are counted by
    reason."""
    used, left_out = comparable(forces_doc, source)
    assert len(used) == len(fs_states), (len(used), len(fs_states))
    out = {}
    for part in ("aero", "prop"):
        worst = {c: 0.0 for c in COMPONENTS}
        where = {c: None for c in COMPONENTS}
        for i, fs in zip(used, fs_states):
            js = forces_doc["states"][i]["jsbsim"]
            sc = js["scale"]
            scales = [sc["force"]] * 3 + [sc["moment_lateral"], sc["moment_pitch"],
                                          sc["moment_lateral"]]
            a = js[part]["force"] + js[part]["moment"]
            b = fs[part]["force"] + fs[part]["moment"]
            for c, x, y, s in zip(COMPONENTS, a, b, scales):
                d = abs(x - y) / s
                if d > worst[c]:
                    worst[c], where[c] = d, i
        out[part] = {"max_relative": worst, "state": where}
    out["max_relative"] = max(max(out[p]["max_relative"].values()) for p in ("aero", "prop"))
    out["states"] = len(used)
    out["aileron_source"] = source
    out["left_out"] = left_out
    return out


# flightsim's ISA (include/flightsim/atmosphere.hpp, troposphere), to measure the gap only
_R, _T0, _P0, _LAPSE, _G0 = 287.05287, 288.15, 101325.0, 0.0065, 9.80665
_EARTH_RADIUS = 20855531.5 * 0.3048  # FGStandardAtmosphere's, for geometric -> geopotential


def _isa(h):
    T = _T0 - _LAPSE * h
    p = _P0 * (T / _T0) ** (_G0 / (_LAPSE * _R))
    return p / (_R * T), math.sqrt(1.4 * _R * T)


def atmosphere_gap(forces_docs):
    """Largest relative difference of density and speed of sound between JSBSim's atmosphere at
    the states and flightsim's ISA at the same altitude taken as geopotential, or converted to
    geopotential as JSBSim converts it (states below the tropopause)."""
    gap = {"as_geopotential": [0.0, 0.0], "converted": [0.0, 0.0]}
    for doc in forces_docs:
        for rec in doc["states"]:
            s = rec["state"]
            h = s["altitude"]
            if h > 11000.0:
                continue
            for key, hh in (("as_geopotential", h), ("converted", h * _EARTH_RADIUS / (_EARTH_RADIUS + h))):
                rho, a = _isa(hh)
                g = gap[key]
                g[0] = max(g[0], abs(rho / s["density"] - 1.0))
                g[1] = max(g[1], abs(a / s["speed_of_sound"] - 1.0))
    return gap
