"""Command line of tools/jsbsim_compare.py (see that file's docstring)."""

import argparse
import json
import sys

from . import fleet as fleet_mod
from . import flightsim_side, states, trim


def _write(doc, path):
    text = json.dumps(doc, indent=1, allow_nan=True)
    if path in (None, "-"):
        sys.stdout.write(text + "\n")
    else:
        with open(path, "w") as f:
            f.write(text + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="jsbsim_compare.py",
                                 description="flightsim against JSBSim on JSBSim's own fleet")
    sub = ap.add_subparsers(dest="cmd", required=True)

    p = sub.add_parser("forces", help="random states set in JSBSim, its loads (SI, body axes, CG)")
    p.add_argument("aircraft", help="fleet name (c172x), folder or NAME/NAME.xml")
    p.add_argument("--states", type=int, default=200)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--json", default="-", help="output file (default stdout)")
    p.add_argument("--flightsim", help="flightsim binary: also compare its loads at the states")

    p = sub.add_parser("trim", help="JSBSim's FGTrim over a speed grid")
    p.add_argument("aircraft")
    p.add_argument("--altitude-ft", type=float, default=5000.0)
    p.add_argument("--kcas", default=",".join(str(v) for v in trim.GRID_KCAS))
    p.add_argument("--json", default="-")
    p.add_argument("--flightsim", help="flightsim binary: its trims beside JSBSim's")

    p = sub.add_parser("accelerations", help="JSBSim's body accelerations at a state")
    p.add_argument("aircraft")
    p.add_argument("--state", required=True,
                   help="JSON file: flightsim trim --json's document, or a flat object with "
                        "altitude, speed (m/s), alpha, beta, theta, phi, elevator, aileron, "
                        "rudder, throttle (SI, rad)")
    p.add_argument("--json", default="-")

    p = sub.add_parser("timing", help="wall time of JSBSim's load, FGTrim, FGLinearization")
    p.add_argument("aircraft")
    p.add_argument("--altitude-ft", type=float, default=5000.0)
    p.add_argument("--kcas", type=float, default=90.0)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--json", default="-")

    p = sub.add_parser("fleet", help="classify the folders of JSBSim's aircraft/")
    p.add_argument("--json", default="-")

    p = sub.add_parser("report", help="run everything and write docs/jsbsim-fleet.md")
    p.add_argument("--out", default="docs/jsbsim-fleet.md")
    p.add_argument("--results", default="build/jsbsim-compare",
                   help="folder for the per-aircraft JSON results")
    p.add_argument("--reuse", action="store_true",
                   help="reuse the JSBSim results already in --results")
    p.add_argument("--flightsim", default="build/bin/flightsim")
    p.add_argument("--states", type=int, default=200)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--only", help="comma-separated aircraft (default: every fixed-wing one)")

    a = ap.parse_args(argv)
    if a.cmd == "forces":
        doc = states.forces(a.aircraft, a.states, a.seed)
        if a.flightsim:
            fs, msg = flightsim_side.loads(a.flightsim, doc["file"], doc)
            source = flightsim_side.aileron_source(doc["file"])
            doc["flightsim"] = (flightsim_side.compare(doc, fs, source) if fs is not None
                                else {"not_run": msg})
        _write(doc, a.json)
    elif a.cmd == "trim":
        speeds = [float(v) for v in a.kcas.split(",")]
        doc = trim.trim_grid(a.aircraft, a.altitude_ft, speeds)
        if a.flightsim:
            from .report import flightsim_trims
            flightsim_trims(doc, a.flightsim)
        _write(doc, a.json)
    elif a.cmd == "accelerations":
        with open(a.state) as f:
            s = json.load(f)
        if "trim" in s:  # flightsim trim --json
            flat = dict(s["trim"])
            flat["altitude"] = s["condition"]["altitude"]
            flat["speed"] = s["condition"]["speed"]
            s = flat
        _write(trim.accelerations(a.aircraft, s), a.json)
    elif a.cmd == "timing":
        _write(trim.timing(a.aircraft, a.altitude_ft, a.kcas, a.repeat), a.json)
    elif a.cmd == "fleet":
        _write(fleet_mod.fleet(), a.json)
    elif a.cmd == "report":
        from .report import report
        report(a)
    return 0
