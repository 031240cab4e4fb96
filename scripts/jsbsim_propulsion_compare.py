#!/usr/bin/env python3
"""JSBSim's own steady-state engine thrust, for tests/test_jsbsim_propulsion.cpp to compare with.

Run with the jsbsim package (1.3.3): /work/venv-jsbsim/bin/python scripts/jsbsim_propulsion_compare.py

For each case the aircraft is started at the altitude and Mach number with its engines running
and the throttle set, held in place (forces/hold-down, so the air data stay at the initial
condition), and run for 60 s so the spools settle (FGTurbine::Run's Seek). It prints one line per
case: aircraft, altitude ft, Mach, throttle, JSBSim's density altitude ft and Mach, engine 0's
thrust in lbf after run_ic (FGTurbine::Trim) and after 60 s (FGTurbine::Run), N2, and the
propulsive body force fbx (lbf) and pitching moment (lbf ft) about the CG with the CG (in).
"""
import jsbsim

CASES = [
    ("737", 0.0, 0.2, 0.3),
    ("737", 10000.0, 0.4, 0.5),
    ("737", 30000.0, 0.78, 0.85),
    ("737", 35000.0, 0.8, 1.0),
    ("F4N", 20000.0, 0.9, 0.9),
    ("F4N", 20000.0, 0.9, 1.0),
    ("F4N", 5000.0, 0.5, 0.6),
]


def run(aircraft, alt_ft, mach, throttle):
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model(aircraft)
    fdm["ic/h-sl-ft"] = alt_ft
    fdm["ic/mach"] = mach
    fdm["ic/gamma-deg"] = 0.0
    fdm["propulsion/set-running"] = -1
    n = fdm.get_propulsion().get_num_engines()
    for i in range(n):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = throttle
    fdm["forces/hold-down"] = 1
    fdm.run_ic()
    thrust_ic = fdm["propulsion/engine[0]/thrust-lbs"]
    dt = fdm.get_delta_t()
    for _ in range(int(60.0 / dt)):
        fdm.run()
    print(
        f"{aircraft} alt {alt_ft:g} mach {mach:g} throttle {throttle:g}"
        f" density_alt {fdm['atmosphere/density-altitude']:.6f}"
        f" mach_now {fdm['velocities/mach']:.9f}"
        f" throttle_pos {fdm['fcs/throttle-pos-norm[0]']:.6f}"
        f" thrust_ic {thrust_ic:.6f} thrust_run {fdm['propulsion/engine[0]/thrust-lbs']:.6f}"
        f" n2 {fdm['propulsion/engine[0]/n2']:.6f}"
        f" fbx {fdm['forces/fbx-prop-lbs']:.6f} fbz {fdm['forces/fbz-prop-lbs']:.6f}"
        f" m {fdm['moments/m-prop-lbsft']:.6f}"
        f" cg_in {fdm['inertia/cg-x-in']:.6f} {fdm['inertia/cg-y-in']:.6f}"
        f" {fdm['inertia/cg-z-in']:.6f}"
    )


for case in CASES:
    run(*case)
