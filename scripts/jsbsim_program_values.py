#!/usr/bin/env python3
"""jsbsim_program_values.py OUT_DIR [AIRCRAFT ...] [--states N] [--seed S]

JSBSim's own values of every aerodynamics function of the fleet, for the cross-check of
flightsim's compiled function language (tests/test_jsbsim_program.cpp, the test
JsbsimProgramFleet.FunctionValuesEqualJsbsims, run when FLIGHTSIM_JSBSIM_ROOT and
FLIGHTSIM_JSBSIM_VALUES are set). Run it with the Python that has the `jsbsim` package.

For each aircraft (default: every one whose <aerodynamics> is inline) and each of N random
states (altitude, calibrated airspeed, alpha, beta, body rates, the pilot's elevator,
aileron, rudder and flap commands; the FCS then positions the surfaces), it writes
OUT_DIR/AIRCRAFT.txt with one block per state:
    state K
    in PROPERTY VALUE     every property the functions read that they do not define
    out PROPERTY VALUE    every named function of <aerodynamics> (JSBSim evaluates it on read)
"""
import argparse
import os
import random
import re
import xml.etree.ElementTree as ET

import jsbsim


def canonical(name):
    name = name.strip()
    if name.startswith("/fdm/jsbsim/"):
        name = name[len("/fdm/jsbsim/"):]
    return re.sub(r"\[0\](?=/|$)", "", name)


def reads_and_functions(aerodynamics):
    """The properties the aerodynamics' functions read, and the names they define."""
    reads, defined = [], []
    for e in aerodynamics.iter():
        if e.tag in ("function", "table", "product", "sum") and e.get("name"):
            defined.append(canonical(re.sub(r"\s", "-", e.get("name"))))
        if e.tag in ("property", "p", "independentVar"):
            reads.append(canonical((e.text or "").strip().lstrip("-")))
    return [r for r in dict.fromkeys(reads) if r not in defined], defined


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("aircraft", nargs="*")
    parser.add_argument("--states", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    root = jsbsim.get_default_root_dir()
    names = args.aircraft or sorted(os.listdir(os.path.join(root, "aircraft")))
    os.makedirs(args.out, exist_ok=True)
    rng = random.Random(args.seed)
    for name in names:
        path = os.path.join(root, "aircraft", name, name + ".xml")
        if not os.path.exists(path):
            continue
        try:
            tree = ET.parse(path).getroot()
        except ET.ParseError:
            continue
        aero = tree.find("aerodynamics")
        if tree.tag != "fdm_config" or aero is None or aero.get("file"):
            continue
        reads, defined = reads_and_functions(aero)
        if any(r.startswith("buoyant_forces/") for r in reads):
            # JSBSim runs its buoyant forces after the aerodynamics, whose functions hold the
            # values of that run: read afterwards, the gas cell's state is a later one.
            print(f"{name}: reads buoyant_forces/, not comparable this way")
            continue
        fdm = jsbsim.FGFDMExec(root)
        fdm.set_debug_level(0)
        try:
            if not fdm.load_model(name):
                continue
        except Exception as e:  # JSBSim refuses some of its own models (FlightGear-only parts)
            print(f"{name}: JSBSim does not load it ({e})")
            continue
        pm = fdm.get_property_manager()
        lines = []
        for k in range(args.states):
            fdm["ic/h-sl-ft"] = rng.uniform(1000, 20000)
            fdm["ic/vc-kts"] = rng.uniform(60, 250)
            fdm["ic/alpha-deg"] = rng.uniform(-4, 12)
            fdm["ic/beta-deg"] = rng.uniform(-5, 5)
            for rate in ("p", "q", "r"):
                fdm[f"ic/{rate}-rad_sec"] = rng.uniform(-0.2, 0.2)
            for cmd in ("elevator", "aileron", "rudder"):
                fdm[f"fcs/{cmd}-cmd-norm"] = rng.uniform(-0.5, 0.5)
            fdm["fcs/flap-cmd-norm"] = rng.choice([0.0, 0.5])
            try:
                fdm.run_ic()
            except Exception as e:  # e.g. a property only FlightGear supplies
                print(f"{name}: JSBSim does not run it ({e})")
                break
            lines.append(f"state {k}")
            for r in reads:
                if pm.hasNode(r):
                    lines.append(f"in {r} {fdm[r]!r}")
            for d in defined:
                if pm.hasNode(d):
                    lines.append(f"out {d} {fdm[d]!r}")
        if not lines:
            continue
        with open(os.path.join(args.out, name + ".txt"), "w") as f:
            f.write("\n".join(lines) + "\n")
        print(f"{name}: {len(reads)} inputs, {len(defined)} functions, {args.states} states")


if __name__ == "__main__":
    main()
