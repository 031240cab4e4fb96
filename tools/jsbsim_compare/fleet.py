"""Which folders of JSBSim's aircraft/ are fixed-wing airplanes and gliders, from the files.

Rules, in order (each aircraft gets the first that applies; the evidence is kept):
1. no NAME/NAME.xml, or a root element that is not <fdm_config> with children: `empty`;
2. a <buoyant_forces> element: `lighter_than_air` (airships, balloons);
3. a thruster that is a <rotor>: `rotorcraft`;
4. aerodynamics that never read an elevator position (fcs/elevator-pos-rad|-deg, or their mag-
   variants): not a fixed-wing airplane flown by an elevator: `multirotor` when it has
   propellers, `rocket_vehicle` when its engines are rockets, else `ballistic`;
   the paraglider reads fcs/elevator-pos-norm (its brakes), not a surface angle: `paraglider`;
5. every engine a rocket: `rocket_plane`;
6. no engine: `glider`;
7. otherwise: `airplane` (powered fixed-wing).
"""

import os
import xml.etree.ElementTree as ET

from .model import LoadError, Model, aero_properties, engine_files, fleet_dir

ELEVATOR = ("fcs/elevator-pos-rad", "fcs/elevator-pos-deg", "fcs/mag-elevator-pos-rad",
            "fcs/mag-elevator-pos-deg")


def classify(folder):
    name = os.path.basename(os.path.normpath(folder))
    xml = os.path.join(folder, name + ".xml")
    if not os.path.isfile(xml):
        return {"name": name, "class": "empty", "why": f"no {name}/{name}.xml"}
    try:
        root = ET.parse(xml).getroot()
    except ET.ParseError as e:
        return {"name": name, "class": "empty", "why": f"not XML: {e}"}
    if root.tag != "fdm_config" or len(root) == 0:
        return {"name": name, "class": "empty", "why": f"root <{root.tag}> with {len(root)} children"}
    engines = engine_files(xml)
    kinds = sorted({e for e, _ in engines})
    thrusters = sorted({t for _, t in engines if t})
    props = aero_properties(xml)
    rec = {"name": name, "file": xml, "engines": len(engines), "engine_kinds": kinds,
           "thruster_kinds": thrusters}
    if root.find("buoyant_forces") is not None:
        return dict(rec, **{"class": "lighter_than_air", "why": "<buoyant_forces>"})
    if "rotor" in thrusters:
        return dict(rec, **{"class": "rotorcraft", "why": "a <rotor> thruster"})
    if not any(p in props for p in ELEVATOR):
        if "fcs/elevator-pos-norm" in props:
            cls = "paraglider"
        elif "propeller" in thrusters:
            cls = "multirotor"
        elif kinds and all(k == "rocket_engine" for k in kinds):
            cls = "rocket_vehicle"
        else:
            cls = "ballistic"
        return dict(rec, **{"class": cls, "why": "its aerodynamics read no elevator angle"})
    if kinds and all(k == "rocket_engine" for k in kinds):
        return dict(rec, **{"class": "rocket_plane", "why": "rocket engines only"})
    if not engines:
        return dict(rec, **{"class": "glider", "why": "no engine, an elevator"})
    return dict(rec, **{"class": "airplane", "why": "engines " + ", ".join(kinds)})


def loads(name):
    """(JSBSim's load_model accepts it, a run_ic() at the default initial condition then runs,
    the message where one fails), with no property defaulted."""
    try:
        m = Model(name, default_missing=False)
    except LoadError as e:
        return False, False, " ".join(str(e).split())
    try:
        m.run_ic()
        return True, True, ""
    except Exception as e:  # JSBSim's own exceptions (a property nothing defines, ...)
        return True, False, " ".join(f"{type(e).__name__}: {e}".split("\n")[0].split())


def fleet(root=None, check_load=True):
    root = root or fleet_dir()
    rows = [classify(os.path.join(root, d)) for d in sorted(os.listdir(root))
            if os.path.isdir(os.path.join(root, d))]
    if check_load:
        for r in rows:
            if r["class"] != "empty":
                r["loads_in_jsbsim"], r["runs_ic_in_jsbsim"], r["load_message"] = loads(r["name"])
    counts = {}
    for r in rows:
        counts[r["class"]] = counts.get(r["class"], 0) + 1
    return {"folder": root, "folders": len(rows), "counts": counts,
            "load_in_jsbsim": sum(1 for r in rows if r.get("loads_in_jsbsim")),
            "run_ic_in_jsbsim": sum(1 for r in rows if r.get("runs_ic_in_jsbsim")),
            "fixed_wing": [r["name"] for r in rows if r["class"] in ("airplane", "glider")],
            "aircraft": rows}
