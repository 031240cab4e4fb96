#!/usr/bin/env python3
"""JSBSim's own steady-state engine thrust, for tests/test_jsbsim_propulsion.cpp to compare with.

Run with the jsbsim package (1.3.3): /work/venv-jsbsim/bin/python scripts/jsbsim_propulsion_compare.py

For each case the aircraft is started at the altitude and Mach number with its engines running,
mixture 1 and propeller advance 1, the throttle set, its state frozen (the integrators set to
none, so the air data stay exactly those of the initial condition), and run for 60 s so the
spools, manifold pressure and propeller rpm settle (constant to the printed digits from 30 s). It prints one line per
case: the condition, JSBSim's density altitude (ft) and Mach, engine 0's thrust (lbf) after
run_ic and after 60 s, N2 or the propeller's rpm, J, C_T and induced velocity, the air data
(psf, R, slug/ft^3, ft/s), the propulsive force and moments (lbf, lbf ft), the CG (in), and a
piston engine's manifold pressure, power, supercharger loss and boost speed, the mixture
position its FCS made of the command (NaN where the engine has none of these).

The supercharged cases (Boeing 314, Short S.23, for tests/test_jsbsim_supercharger.cpp) start
their engines after run_ic (propulsion/set-running -1, magnetos 3, as tools/jsbsim_compare's
start_engines): the Boeing 314's engines do not run otherwise. The Concorde's cases (for
tests/test_jsbsim_engine_tables.cpp) check its engine's 3-D tables; they run with the fuel frozen
(propulsion/fuel_freeze): its collector tanks hold 46 lbs each and starve the engines in 60 s
(its fuel system, which refills them, is not run with the state frozen).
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
    ("c172p", 5000.0, 0.15, 0.8),
    ("c172p", 2000.0, 0.12, 1.0),
    ("c182", 5000.0, 0.18, 0.8),
    ("pa28", 4000.0, 0.15, 0.9),
    ("c310", 6000.0, 0.25, 0.9),
    ("pc7", 5000.0, 0.2, 0.8),
    ("pc7", 10000.0, 0.3, 1.0),
    ("pc7", 2000.0, 0.15, 0.5),
    ("DHC6", 5000.0, 0.18, 0.9),
    ("C130", 5000.0, 0.3, 0.9),
    ("Boeing314", 2000.0, 0.2, 0.7, True),
    ("Boeing314", 8000.0, 0.25, 1.0, True),
    ("Short_S23", 1000.0, 0.2, 1.0, True),
    ("Short_S23", 6000.0, 0.22, 1.0, True),
    # 3-D turbine tables (their third key fcs/ground-idle, fcs/intake-subsonic-pos: 0)
    ("Concorde", 0.0, 0.1, 0.3, False, True),
    ("Concorde", 5000.0, 0.4, 0.6, False, True),
    ("Concorde", 40000.0, 1.35, 1.0, False, True),
]


def get(fdm, name):
    """The property's value, or NaN when the model has no such property (a turbine's rpm)."""
    try:
        return fdm[name]
    except KeyError:
        return float("nan")


def start_engines(fdm):
    fdm["propulsion/set-running"] = -1
    fdm["propulsion/magneto_cmd"] = 3


def command(fdm, throttle):
    for i in range(fdm.get_propulsion().get_num_engines()):
        fdm[f"fcs/throttle-cmd-norm[{i}]"] = throttle
        fdm[f"fcs/mixture-cmd-norm[{i}]"] = 1.0
        fdm[f"fcs/advance-cmd-norm[{i}]"] = 1.0


def run(aircraft, alt_ft, mach, throttle, start_after_ic=False, freeze_fuel=False):
    fdm = jsbsim.FGFDMExec(None)
    fdm.set_debug_level(0)
    fdm.load_model(aircraft)
    fdm["ic/h-sl-ft"] = alt_ft
    fdm["ic/mach"] = mach
    fdm["ic/gamma-deg"] = 0.0
    if freeze_fuel:
        fdm["propulsion/fuel_freeze"] = 1
    if not start_after_ic:
        start_engines(fdm)
    if not start_after_ic:
        command(fdm, throttle)
    # Freeze the state (integrators "none"): the air data stay those of the initial condition
    # exactly, and the engines settle at it.
    for which in ("rate/rotational", "rate/translational", "position/rotational",
                  "position/translational"):
        fdm[f"simulation/integrator/{which}"] = 0
    fdm.run_ic()
    if start_after_ic:
        start_engines(fdm)
        command(fdm, throttle)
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
        f" n2 {get(fdm, 'propulsion/engine[0]/n2'):.6f}"
        f" fbx {fdm['forces/fbx-prop-lbs']:.6f} fbz {fdm['forces/fbz-prop-lbs']:.6f}"
        f" m {fdm['moments/m-prop-lbsft']:.6f}"
        f" cg_in {fdm['inertia/cg-x-in']:.6f} {fdm['inertia/cg-y-in']:.6f}"
        f" {fdm['inertia/cg-z-in']:.6f}"
        f" p_psf {fdm['atmosphere/P-psf']:.9f} T_R {fdm['atmosphere/T-R']:.9f}"
        f" rho {fdm['atmosphere/rho-slugs_ft3']:.12f} a_fps {fdm['atmosphere/a-fps']:.9f}"
        f" uvw {fdm['velocities/u-aero-fps']:.9f} {fdm['velocities/v-aero-fps']:.9f}"
        f" {fdm['velocities/w-aero-fps']:.9f}"
        f" rpm {get(fdm, 'propulsion/engine[0]/propeller-rpm'):.6f}"
        f" J {get(fdm, 'propulsion/engine[0]/advance-ratio'):.9f}"
        f" ct {get(fdm, 'propulsion/engine[0]/thrust-coefficient'):.9f}"
        f" vi {get(fdm, 'propulsion/engine[0]/prop-induced-velocity_fps'):.9f}"
        f" pitch {get(fdm, 'propulsion/engine[0]/blade-angle'):.9f}"
        f" l {fdm['moments/l-prop-lbsft']:.6f} n {fdm['moments/n-prop-lbsft']:.6f}"
        f" mixture_pos {get(fdm, 'fcs/mixture-pos-norm[0]'):.12f}"
        f" map_pa {get(fdm, 'propulsion/engine[0]/map-pa'):.6f}"
        f" power_hp {get(fdm, 'propulsion/engine[0]/power-hp'):.6f}"
        f" boostloss_hp {get(fdm, 'propulsion/engine[0]/boostloss-hp'):.6f}"
        f" boost_speed {get(fdm, 'propulsion/engine[0]/boost-speed'):g}"
    )


for case in CASES:
    run(*case)
