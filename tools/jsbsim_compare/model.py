"""Loading a JSBSim aircraft in the `jsbsim` Python package, and reading its XML files.

JSBSim's definitions used here are cited from its sources (JSBSim-Team/jsbsim, src/):
FGFDMExec::RunIC, FGPropulsion::InitRunning/GetSteadyState, FGKinemat::Run.
"""

import contextlib
import os
import re
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

os.environ.setdefault("JSBSIM_DEBUG", "0")  # no start-up banner on stdout
import jsbsim  # noqa: E402


def root_dir():
    """The root of the installed JSBSim package (its aircraft/, engine/, systems/)."""
    return jsbsim.get_default_root_dir()


def fleet_dir():
    return os.path.join(root_dir(), "aircraft")


def resolve(aircraft):
    """An aircraft given as a fleet name (`c172x`), a folder or its XML file:
    returns (aircraft folder's parent, name, main XML path)."""
    if os.path.isfile(aircraft):
        path = os.path.abspath(aircraft)
        folder = os.path.dirname(path)
        name = os.path.splitext(os.path.basename(path))[0]
        if os.path.basename(folder) != name:
            raise ValueError(f"{aircraft}: JSBSim loads NAME/NAME.xml; this file is not in a "
                             f"folder named {name}")
        return os.path.dirname(folder), name, path
    if os.path.isdir(aircraft):
        name = os.path.basename(os.path.normpath(aircraft))
        return os.path.dirname(os.path.abspath(aircraft)), name, os.path.join(
            os.path.abspath(aircraft), name + ".xml")
    path = os.path.join(fleet_dir(), aircraft, aircraft + ".xml")
    if not os.path.isfile(path):
        raise ValueError(f"{aircraft}: neither a file, a folder nor an aircraft of "
                         f"{fleet_dir()}")
    return fleet_dir(), aircraft, path


@contextlib.contextmanager
def captured_stderr(sink):
    """Redirects file descriptors 1 and 2 (JSBSim's C++ logging writes to both) into a temporary
    file for the block; its text is appended to the list `sink`."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    with tempfile.TemporaryFile(mode="w+b") as tmp:
        os.dup2(tmp.fileno(), 1)
        os.dup2(tmp.fileno(), 2)
        try:
            yield
        finally:
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            os.close(saved[0])
            os.close(saved[1])
            tmp.seek(0)
            sink.append(tmp.read().decode("utf-8", "replace"))


_MISSING = re.compile(r"The property (\S+) does not exist")
MAX_DEFAULTED = 20


class LoadError(RuntimeError):
    pass


class Model:
    """One FGFDMExec with one aircraft loaded; `load_s` is the wall time of the load."""

    def __init__(self, aircraft, default_missing=True):
        self.default_missing = default_missing
        self.defaulted = []
        self.parent, self.name, self.xml = resolve(aircraft)
        t0 = time.perf_counter()
        fdm = jsbsim.FGFDMExec(root_dir())
        fdm.set_debug_level(0)
        fdm.set_aircraft_path(self.parent)
        # Files' <output> elements open their CSV at run_ic() even with output disabled
        # (FGOutput::InitModel): send them to a scratch folder of this model's own (two models
        # of one aircraft cannot share the file), not into the package.
        self._scratch = tempfile.TemporaryDirectory(prefix="jsbsim_compare_")
        fdm.set_output_path(self._scratch.name)
        log = []
        try:
            with captured_stderr(log):
                ok = fdm.load_model(self.name)
        except Exception as e:  # JSBSim throws BaseError/RuntimeError on bad files
            raise LoadError(f"{self.name}: JSBSim cannot load it: {e} {_last(log)}") from e
        if not ok:
            raise LoadError(f"{self.name}: JSBSim cannot load it: {_last(log)}")
        fdm.disable_output()
        self.load_s = time.perf_counter() - t0
        self.fdm = fdm
        self.pm = fdm.get_property_manager()
        self.n_engines = fdm.get_propulsion().get_num_engines()

    def run_ic(self):
        """FGFDMExec::RunIC: the state from the IC, every model run twice at dt = 0 (integration
        suspended). Its output-file noise is captured; a failure raises with JSBSim's message.
        A property the model reads and nothing defines (the FlightGear-only ones: fleet.md's
        `/sim/model/pushback/...`, `/controls/...`, `systems/radar/range`) is created at 0 when
        `self.default_missing` is true, named in `self.defaulted`, and the run repeated."""
        for _ in range(MAX_DEFAULTED):
            log = []
            try:
                with captured_stderr(log):
                    ok = self.fdm.run_ic()
            except Exception as e:  # FGPropertyValue::GetValue: "The property P does not exist"
                missing = _MISSING.search(str(e))
                if not (missing and self.default_missing):
                    raise
                self.fdm[missing.group(1)] = 0.0
                self.defaulted.append(missing.group(1))
                continue
            if not ok:
                raise RuntimeError(f"{self.name}: run_ic failed: {_last(log)}")
            return
        raise RuntimeError(f"{self.name}: more than {MAX_DEFAULTED} missing properties")

    def has(self, prop):
        return self.pm.hasNode(prop)

    def get(self, prop, default=None):
        """A property's value, or `default` where this model does not have it."""
        if not self.has(prop):
            return default
        return self.fdm[prop]

    def set(self, prop, value):
        """Sets a property this model has (never creates one: a typo must not pass)."""
        if not self.has(prop):
            return False
        self.fdm[prop] = value
        return True

    def start_engines(self, altitude_ft=5000.0, kcas=100.0):
        """Starts every engine as JSBSim's `<running>-1` initial condition does:
        FGPropulsion::InitRunning(-1) (property propulsion/set-running), which sets throttle and
        mixture to 1 and runs FGPropulsion::GetSteadyState. It needs a state in flight (at the
        default IC, on the ground at rest, the c310's engines do not keep running), so it
        follows one run_ic() at (altitude_ft, kcas). Mixture 1 and magnetos 3 (both), as the
        trim grid's engines."""
        if self.n_engines == 0:
            return
        self.fdm["ic/h-sl-ft"] = altitude_ft
        self.fdm["ic/vc-kts"] = kcas
        self.run_ic()
        self.fdm["propulsion/set-running"] = -1
        for i in range(self.n_engines):
            self.set(f"fcs/mixture-cmd-norm[{i}]", 1.0)
        self.set("propulsion/magneto_cmd", 3)


def _last(log):
    lines = [ln.strip() for ln in "".join(log).splitlines() if ln.strip()]
    return " / ".join(lines[-3:])


def write_ic_file(path, altitude_ft, kcas, gamma_deg=0.0, running=True):
    """An initial-condition file as fleet.md's trim grid uses (JSBSim's <initialize> format,
    FGInitialCondition::Load_v1): latitude/longitude 0, heading north, engines `<running>-1`."""
    with open(path, "w") as f:
        f.write('<?xml version="1.0"?>\n<initialize name="jsbsim_compare">\n'
                '  <latitude unit="DEG">0</latitude>\n  <longitude unit="DEG">0</longitude>\n'
                f'  <altitude unit="FT">{altitude_ft!r}</altitude>\n'
                f'  <vc unit="KTS">{kcas!r}</vc>\n'
                f'  <gamma unit="DEG">{gamma_deg!r}</gamma>\n'
                '  <psi unit="DEG">0</psi>\n  <phi unit="DEG">0</phi>\n'
                '  <beta unit="DEG">0</beta>\n'
                + ('  <running>-1</running>\n' if running else '') + '</initialize>\n')


# ---------------------------------------------------------------------------------------------
# The XML files: every file an aircraft's main file refers to, for tables and classification.

def _include(folder, ref):
    """The file a `file=` attribute names (JSBSim adds .xml where the name has none; system files
    also live in Systems/ or the root's systems/)."""
    cands = []
    for base in (folder, os.path.join(folder, "Systems"), os.path.join(root_dir(), "systems")):
        cands += [os.path.join(base, ref), os.path.join(base, ref + ".xml")]
    for c in cands:
        if os.path.isfile(c):
            return c
    return None


def aircraft_trees(xml_path):
    """The parsed main file and every file its top-level elements include (file=...)."""
    folder = os.path.dirname(xml_path)
    root = ET.parse(xml_path).getroot()
    trees = [root]
    for el in root:
        ref = el.get("file")
        if ref:
            p = _include(folder, ref)
            if p:
                try:
                    trees.append(ET.parse(p).getroot())
                except ET.ParseError:
                    pass
    return trees


def engine_files(xml_path):
    """[(engine element tag, thruster element tag)] for each engine instance, resolved as JSBSim
    resolves them (FGFDMExec's engine path: the aircraft's Engines/ folder, then root engine/)."""
    folder = os.path.dirname(xml_path)
    out = []
    for tree in aircraft_trees(xml_path):
        for eng in tree.iter("engine"):
            ef = eng.get("file")
            if not ef:
                continue
            thr = eng.find("thruster")
            tf = thr.get("file") if thr is not None else None
            out.append((_engine_kind(folder, ef), _engine_kind(folder, tf) if tf else None))
    return out


def _engine_kind(folder, ref):
    for base in (os.path.join(folder, "Engines"), os.path.join(root_dir(), "engine")):
        p = os.path.join(base, ref + ".xml")
        if os.path.isfile(p):
            try:
                return ET.parse(p).getroot().tag
            except ET.ParseError:
                return "unreadable"
    return "missing"


def aero_properties(xml_path):
    """Every property the aerodynamics reads (<property> and <independentVar> texts)."""
    props = set()
    for tree in aircraft_trees(xml_path):
        aero = tree if tree.tag == "aerodynamics" else tree.find("aerodynamics")
        if aero is None:
            continue
        for el in aero.iter():
            if el.tag in ("property", "independentVar") and el.text:
                props.add(el.text.strip().lstrip("-"))
    return props


def table_ranges(xml_path):
    """{property: (lowest, highest)} over the breakpoints of every aerodynamic table that reads
    the property as an independent variable: the union of their ranges (a value drawn in it is
    inside the model's tables; a table narrower than the union is clamped at its end, as
    JSBSim's FGTable::GetValue clamps, which the comparison then checks too)."""
    ranges = {}
    for tree in aircraft_trees(xml_path):
        aero = tree if tree.tag == "aerodynamics" else tree.find("aerodynamics")
        if aero is None:
            continue
        for table in aero.iter("table"):
            ivs = {iv.get("lookup", "row"): iv.text.strip() for iv in table.findall("independentVar")}
            datas = table.findall("tableData")
            if not datas or not ivs:
                continue
            rows = [ln.split() for ln in (datas[0].text or "").strip().splitlines() if ln.split()]
            if not rows:
                continue
            bps = {}
            if len(ivs) == 1:
                bps["row"] = [float(r[0]) for r in rows]
            else:
                bps["column"] = [float(v) for v in rows[0]]
                bps["row"] = [float(r[0]) for r in rows[1:]]
                if len(datas) > 1 or "table" in ivs:
                    bps["table"] = [float(d.get("breakPoint")) for d in datas if d.get("breakPoint")]
            for lookup, prop in ivs.items():
                b = bps.get(lookup)
                if not b:
                    continue
                lo, hi = min(b), max(b)
                if prop in ranges:
                    lo0, hi0 = ranges[prop]
                    lo, hi = min(lo, lo0), max(hi, hi0)
                ranges[prop] = (lo, hi)
    return ranges
