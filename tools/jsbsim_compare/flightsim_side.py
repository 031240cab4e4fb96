"""The flightsim side: its CLI on the same aircraft file, and the comparison with JSBSim.

Interfaces used (flightsim's CLI, JSON on stdout, exit status 0 on success; an error is one
line on stderr):
- `flightsim trim FILE.xml --altitude M --cas M/S --json` (gliders: `--glide`): the document
  `flightsim trim --json` prints today for YAML files (condition, trim: alpha, theta, elevator,
  throttle, ...);
- `flightsim modes FILE.xml --altitude M --cas M/S --json`: longitudinal/lateral modes and
  handling_qualities.verdicts[].level;
- loads at given states, the facade call jsbsim-fdm is adding, expected on the CLI as
  `flightsim loads FILE.xml --states STATES.json --json`, STATES.json being the `forces`
  subcommand's document (each state's "state": air data JSBSim had, SI and rad, alphadot = 0,
  surface positions, throttle per engine), answering
  `{"states": [{"aero": {"force": [X, Y, Z], "moment": [L, M, N]}, "prop": {...}}, ...]}` in N
  and N m, body axes (x forward, y right, z down), about the CG. Until that exists the
  comparison is "not run", with flightsim's own message.
"""

import json
import os
import subprocess
import tempfile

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


def modes(binary, xml, altitude_m, cas_mps, glider=False):
    args = ["modes", xml, "--altitude", repr(altitude_m), "--cas", repr(cas_mps)]
    if glider:
        args.append("--glide")
    doc, msg = run(binary, *args)
    if doc is None:
        return {"ok": False, "message": msg}
    names = [m["name"] for blk in ("longitudinal", "lateral")
             for m in doc.get(blk, {}).get("modes", [])]
    levels = [v.get("level") for v in doc.get("handling_qualities", {}).get("verdicts", [])]
    levels = [lv for lv in levels if lv is not None]
    return {"ok": True, "modes": names, "worst_level": max(levels) if levels else None,
            "verdicts": doc.get("handling_qualities", {}).get("verdicts", [])}


def loads(binary, xml, forces_doc):
    """flightsim's loads at the states of a `forces` document (see the module's docstring)."""
    with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
        json.dump(forces_doc, f)
        path = f.name
    try:
        doc, msg = run(binary, "loads", xml, "--states", path)
    finally:
        os.unlink(path)
    if doc is None:
        return None, msg
    return doc.get("states"), ""


def compare(forces_doc, fs_states):
    """The largest difference of each component over the states, relative to the state's force
    scale (qbar S for X, Y, Z; qbar S b for L, N; qbar S c for M), aero and prop separately,
    over the states whose JSBSim loads settled (states.settled)."""
    out = {}
    for part in ("aero", "prop"):
        worst = {c: 0.0 for c in COMPONENTS}
        where = {c: None for c in COMPONENTS}
        for i, (rec, fs) in enumerate(zip(forces_doc["states"], fs_states)):
            if not settled(rec):
                continue
            js = rec["jsbsim"]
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
    out["states"] = sum(1 for r in forces_doc["states"][:len(fs_states)] if settled(r))
    return out
