#!/usr/bin/env python3
"""JSBSim's own steady state of supercharged piston engines, for
tests/test_jsbsim_supercharger.cpp to compare with.

Run with the jsbsim package (1.3.3): /work/venv-jsbsim/bin/python scripts/jsbsim_supercharger_compare.py

As scripts/jsbsim_propulsion_compare.py, but the engines are started after run_ic (as
tools/jsbsim_compare's start_engines: propulsion/set-running -1, mixture 1, magnetos 3; the
Boeing 314's engines do not run otherwise), then the throttle is set, the state frozen (the
integrators off) and the model run 60 s. Engine 0's thrust, rpm, manifold pressure, power and
boost loss, the throttle position its FCS made of the command, and the air data it ran in.
"""
import jsbsim

CASES = [
    ("Boeing314", 2000.0, 0.2, 0.7),
    ("Boeing314", 8000.0, 0.25, 1.0),
    ("Short_S23", 1000.0, 0.2, 1.0),
    ("Short_S23", 6000.0, 0.22, 1.0),
]


def get(fdm, name):
    try:
        return fdm[name]
    except KeyError:
        return float("nan")


def run(aircraft, alt_ft, mach, throttle):
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model(aircraft)
    fdm["ic/h-sl-ft"] = alt_ft
    fdm["ic/mach"] = mach
    fdm["ic/gamma-deg"] = 0.0
    n = fdm.get_propulsion().get_num_engines()
    for which in ("rate/rotational", "rate/translational", "position/rotational",
                  "position/translational"):
        fdm[f"simulation/integrator/{which}"] = 0
    fdm.run_ic()
    fdm["propulsion/set-running"] = -1
    fdm["propulsion/magneto_cmd"] = 3
    for i in range(n):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = throttle
        fdm[f"fcs/mixture-cmd-norm[{i}]"] = 1.0
        fdm[f"fcs/advance-cmd-norm[{i}]"] = 1.0
    dt = fdm.get_delta_t()
    for _ in range(int(60.0 / dt)):
        fdm.run()
    e = "propulsion/engine[0]/"
    print(
        f"{aircraft} alt {alt_ft:g} mach {mach:g} throttle_cmd {throttle:g}"
        f" throttle_pos {fdm['fcs/throttle-pos-norm[0]']:.12f}"
        f" mixture_pos {fdm['fcs/mixture-pos-norm[0]']:.12f}"
        f" mach_now {fdm['velocities/mach']:.12f}"
        f" p_psf {fdm['atmosphere/P-psf']:.9f} T_R {fdm['atmosphere/T-R']:.9f}"
        f" rho {fdm['atmosphere/rho-slugs_ft3']:.12f} a_fps {fdm['atmosphere/a-fps']:.9f}"
        f" u_fps {fdm['velocities/u-aero-fps']:.9f}"
        f" thrust {fdm[e + 'thrust-lbs']:.6f} rpm {get(fdm, e + 'propeller-rpm'):.6f}"
        f" map_pa {get(fdm, e + 'map-pa'):.6f} power_hp {get(fdm, e + 'power-hp'):.6f}"
        f" boostloss_hp {get(fdm, e + 'boostloss-hp'):.6f}"
        f" boost_speed {get(fdm, e + 'boost-speed'):g} pitch {get(fdm, e + 'blade-angle'):.9f}"
    )


for case in CASES:
    run(*case)
