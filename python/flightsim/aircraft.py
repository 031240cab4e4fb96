"""Aircraft files and operating points (a trim, or a derivatives file's reference)."""

import os
import re

from . import _flightsim
from ._flightsim import InputError
from ._numbers import number, optional_number

_number = number
from .linear import LinearModel
from . import frequency
from .response import history_inputs, respond

# The trim JSON's fields, in its order (`flightsim trim --json`, "trim" object).
TRIM_FIELDS = (
    "alpha", "beta", "theta", "phi", "elevator", "aileron", "rudder", "throttle", "thrust",
    "residual", "turn_rate", "load_factor",
)


def load(path):
    """Reads and checks an aircraft file (YAML) into an :class:`Aircraft`.

    Raises :class:`flightsim.InputError` naming the file, key, line and legal range.
    """
    return Aircraft(*_flightsim.load(os.fspath(path)))


# A percentage of the mean aerodynamic chord: a decimal number, then "%" or "%MAC".
_PERCENT = re.compile(r"([+-]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)%(?:MAC|mac)?")


def _cg(cg):
    """(metres, fraction of the chord) of the ``cg`` keyword, as ``--cg`` reads its value."""
    if cg is None:
        return None, None
    if isinstance(cg, str):
        match = _PERCENT.fullmatch(cg)
        if match is None:
            raise InputError(f"cg: '{cg}' must be a number of metres aft of the file's centre "
                             "of mass, or a percentage of the mean aerodynamic chord as a "
                             "string ('25%' or '25%MAC')")
        number = match.group(1)
        # As the command line: a decimal exponent where it can be, so '21.26%' is 0.2126.
        return None, float(number) / 100.0 if "e" in number.lower() else float(number + "e-2")
    return _number("cg", cg), None


class Aircraft:
    """An aircraft read from its file: ``name``, ``warnings`` (non-fatal remarks of the
    reader), and the analyses :meth:`trim` and :meth:`reference`."""

    def __init__(self, native, warnings):
        self._native = native
        self._warnings = list(warnings)

    @property
    def name(self):
        """The file's ``name``."""
        return self._native.name

    @property
    def warnings(self):
        """The reader's non-fatal remarks on the file (the command line's ``warning:`` lines)."""
        return list(self._warnings)

    def __repr__(self):
        return f"<flightsim.Aircraft {self.name!r}>"

    def trim(self, altitude=None, speed=None, mach=None, gamma=None, turn_rate=None, bank=None,
             sideslip=None, load_factor=None, glide=False, throttle=None, mass=None, cg=None):
        """Steady flight of a file with an ``aerodynamics`` block.

        ``altitude`` (m), ``speed`` (m/s true airspeed) or ``mach`` replace the file's
        condition (an altitude drops its density override); ``gamma`` (rad, climb positive)
        is the flight-path angle, 0 (level) unless given. At most one of ``turn_rate``
        (rad/s) or ``bank`` (rad) for a coordinated turn, ``sideslip`` (rad) for a
        steady-heading sideslip, ``load_factor`` for a symmetric pull-up; none is straight
        flight.

        ``glide=True`` (or a ``throttle`` given, 0..1; always for an aircraft without engines)
        fixes the throttle (0 unless given) and solves the flight-path angle instead
        (``op.gamma``; ``gamma`` cannot also be given), as ``--glide`` and ``--throttle``.

        ``mass`` (kg) and ``cg`` give the loading, as ``--mass`` and ``--cg``: ``cg`` in metres
        aft of the file's centre of mass along the body x axis, or a string ``"25%"`` (also
        ``"25%MAC"``) for 25 % of the mean aerodynamic chord aft of its leading edge (the
        file's ``configuration.h`` needed). Returns an :class:`OperatingPoint`.
        """
        cg_metres, cg_mac = _cg(cg)
        numbers = {k: optional_number(k, v) for k, v in (
            ("altitude", altitude), ("speed", speed), ("mach", mach), ("gamma", gamma),
            ("turn_rate", turn_rate), ("bank", bank), ("sideslip", sideslip),
            ("load_factor", load_factor), ("throttle", throttle), ("mass", mass))}
        return OperatingPoint(self, _flightsim.trim(
            self._native, glide=bool(glide), cg=cg_metres, cg_mac=cg_mac, **numbers))

    def reference(self):
        """The reference condition of a file with ``stability_derivatives`` only (no trim):
        an :class:`OperatingPoint` whose linear model is the analytic one."""
        return OperatingPoint(self, _flightsim.reference(self._native))

    def operating_point(self, **trim_arguments):
        """:meth:`trim` for a file with ``aerodynamics``, :meth:`reference` for a file with
        ``stability_derivatives`` only (which takes no arguments), as the command line's
        ``modes`` and ``linearize`` do."""
        if self._native.has_aerodynamics or trim_arguments:
            return self.trim(**trim_arguments)
        return self.reference()


class OperatingPoint:
    """A flight about which the aircraft is analysed.

    After :meth:`Aircraft.trim` it has the trim JSON's fields as attributes (``alpha``,
    ``beta``, ``theta``, ``phi``, ``elevator``, ``aileron``, ``rudder``, ``throttle`` in SI and
    radians, ``thrust`` N, ``residual``, ``turn_rate`` rad/s, ``load_factor``); at a
    derivatives file's reference it has none (``trimmed`` is False). ``condition`` is the
    resolved flight condition (``altitude``, ``speed``, ``mach``, ``density``, ``gamma``);
    ``gamma`` is its flight-path angle (a glide's solved one) and ``glide`` says whether the
    trim was a glide.
    """

    def __init__(self, aircraft, native):
        self.aircraft = aircraft
        self._native = native
        self._trim = native.trim
        self.condition = native.condition

    @property
    def trimmed(self):
        """Whether this is a trim (False at a derivatives file's reference)."""
        return self._trim is not None

    @property
    def gamma(self):
        """The flight-path angle, rad (``condition["gamma"]``): the one asked for, or the one a
        glide solved."""
        return self.condition["gamma"]

    @property
    def glide(self):
        """Whether the trim is a glide: the flight-path angle solved, the throttle fixed."""
        return self._native.glide

    def __getattr__(self, name):
        if name in TRIM_FIELDS:
            if self._trim is None:
                raise AttributeError(
                    f"{name}: this operating point is the stability-derivative reference of "
                    f"'{self.aircraft.name}', it has no trim")
            return self._trim[name]
        raise AttributeError(name)

    def as_dict(self):
        """The ``trim`` object of ``flightsim trim --json`` (None at a derivatives file's
        reference, as the ``modes --json`` document has ``"trim": null``)."""
        return None if self._trim is None else {k: self._trim[k] for k in TRIM_FIELDS}

    def __repr__(self):
        if self._trim is None:
            return f"<flightsim.OperatingPoint {self.aircraft.name!r} reference>"
        return (f"<flightsim.OperatingPoint {self.aircraft.name!r} alpha={self.alpha:.6g} "
                f"elevator={self.elevator:.6g} throttle={self.throttle:.6g}>")

    def linearize(self, axes="stability", sensor_x=0.0):
        """The small-perturbation model, a :class:`LinearModel`: the numeric linearization at a
        trim, in ``axes`` "stability" (of the reference condition) or "body"; or the analytic
        model of a derivatives file (stability axes). At a trim it has the output signals
        (``outputs``: nz, nz_sensor at ``sensor_x`` m ahead of the centre of mass, altitude,
        gamma, ay, V, alpha, beta), as ``linearize --json --sensor-x``."""
        return LinearModel(self._native.linearize(axes, sensor_x=number("sensor_x", sensor_x)))

    def modes(self, axes="stability"):
        """The modal analysis, as ``flightsim modes --json``: a list of :class:`Mode`,
        longitudinal modes first, fastest first within a block. Raises
        :class:`flightsim.InputError` at a banked, turning or sideslipping trim, where the
        separate longitudinal and lateral blocks are not the aircraft's dynamics."""
        return self._native.modes(axes)

    def derivatives(self):
        """The stability and control derivatives (stability axes), the content of
        ``flightsim derivs --json``: ``reference`` (u0, theta0, density, Cw0),
        ``nondimensional`` (CL0, CD0, Cxu, ... as notes Table 3.2) and ``dimensional`` (Xu,
        ..., SI, notes Tables 3.3, 3.4); computed at the trim, or the file's set."""
        return _flightsim.derivatives(self._native)

    def transfer_function(self, input="elevator", output="theta", as_dict=False):
        """The transfer function from the control ``input`` to the signal ``output`` (u, w, q,
        theta, alpha, V; v, p, r, phi, psi, beta) of the stability-axes linear model, as
        ``flightsim tf``: a python-control ``TransferFunction`` (s in 1/s), or with ``as_dict``
        the content of ``tf --json`` (numerator, denominator, poles, zeros, gain, dc_gain)."""
        return frequency.transfer_function(self._native, input, output, as_dict)

    def frequency_response(self, input="elevator", output="theta", wmin=1e-3, wmax=1e2,
                           points=200):
        """The frequency response (Bode) of :meth:`transfer_function` at ``points``
        frequencies log-spaced from ``wmin`` to ``wmax`` rad/s, as ``flightsim freq``: a
        DataFrame with columns ``frequency`` (rad/s), ``magnitude_db``, ``phase_deg``
        (unwrapped); ``attrs`` hold ``gain_crossovers``, ``resonances``, ``bandwidth``."""
        return frequency.frequency_response(self._native, input, output, wmin, wmax, points)

    def loop(self, input="elevator", output=None, measure=None, kp=0.0, ki=0.0, kd=0.0,
             reference=1.0, derivative_filter=0.01, sensor_gain=1.0, sensor_lag=0.0,
             washout=0.0, actuator_lag=0.0, sign=-1, proportional_on="error",
             derivative_on="error", sensor_x=None, disturbance=None, disturbance_amplitude=1.0):
        """A feedback loop closed on the body-axes linear model, as ``flightsim loop``: the
        control ``input``, the measured ``output`` (or ``measure``, a dict signal -> gain of
        one block, e.g. ``{"q": 1, "theta": 0.5}``), the PID ``kp``, ``ki``, ``kd`` (per rad
        of error, SI), the filter, sensor, washout and actuator time constants (s) and
        ``sign`` (-1 negative feedback), and the signal of the ``kp`` and ``kd`` terms
        (``proportional_on``, ``derivative_on``: "error" e = r - z, or "measurement" -z, so a
        reference step does not kick the actuator).

        The measured signal is a state (u, w, q, theta; v, p, r, phi, psi), alpha, V, beta or
        an output signal of the linear model at the trim (nz, nz_sensor, altitude, gamma, ay;
        ``sensor_x``: nz_sensor's position, m ahead of the centre of mass), as ``--output``
        and ``--sensor-x``.

        Returns ``loop --json``'s content as a dict: ``open_loop`` (margins, crossovers,
        Nyquist counts, poles), ``closed_loop`` (poles, ``modes``: the mode each pole is named
        as, stable, and ``step``: the figures of a step of ``reference`` in r, in the unit of
        the measured signal), ``design``, and ``open_loop_system``, L(s) as a python-control
        ``StateSpace``.

        ``disturbance`` "gust", "noise" or "input" is the regulator view (``--disturbance``): no
        reference, and in place of ``closed_loop["step"]`` a ``closed_loop["disturbance"]`` with
        ``kind``, ``amplitude`` (``disturbance_amplitude``, SI: a gust in m/s, a sensor bias in
        the measured signal's unit, an input disturbance at the control in rad or throttle
        0..1), the figures ``peak``, ``peak_time``, ``recovery_time``, ``residual`` (SI) and
        the same figures of the plant alone in its ``open_loop`` (None for the noise)."""
        return frequency.loop(self._native, input, output, measure, kp, ki, kd, reference,
                              sensor_x=sensor_x, disturbance=disturbance,
                              disturbance_amplitude=disturbance_amplitude,
                              derivative_filter=derivative_filter, sensor_gain=sensor_gain,
                              sensor_lag=sensor_lag, washout=washout, actuator_lag=actuator_lag,
                              sign=sign, proportional_on=proportional_on,
                              derivative_on=derivative_on)

    def root_locus(self, min_gain, max_gain, points=101, input="elevator", output=None,
                   measure=None, kp=0.0, ki=0.0, kd=0.0, derivative_filter=0.01,
                   sensor_gain=1.0, sensor_lag=0.0, washout=0.0, actuator_lag=0.0, sign=-1,
                   proportional_on="error", derivative_on="error", sensor_x=None):
        """The root locus of :meth:`loop`'s loop (the same keywords) against the gain k in
        series with the controller, L = k L0, at ``points`` gains evenly spaced from
        ``min_gain`` to ``max_gain`` (k = 1 is the design), as ``loop --locus
        KMIN:KMAX:N --json``: a dict of ``input``, ``output`` and ``locus``: ``gains`` (a NumPy
        array) and ``branches``, one per closed-loop pole, each with ``mode`` (its name at the
        first gain), ``poles`` (complex NumPy array, one per gain) and ``crossings`` of the
        imaginary axis (dicts of ``gain``, ``frequency`` rad/s, ``into_right_half_plane``:
        the gain at which that mode becomes unstable, or stable again)."""
        return frequency.root_locus(self._native, input, output, measure, kp, ki, kd,
                                    min_gain, max_gain, points, sensor_x=sensor_x,
                                    derivative_filter=derivative_filter,
                                    sensor_gain=sensor_gain, sensor_lag=sensor_lag,
                                    washout=washout, actuator_lag=actuator_lag, sign=sign,
                                    proportional_on=proportional_on,
                                    derivative_on=derivative_on)

    # Time responses. Every one returns a pandas DataFrame with the columns of the command
    # line's CSV: t, x, y, z, u, v, w, p, q, r, phi, theta, psi, V, alpha, beta, altitude,
    # elevator, aileron, rudder, throttle (SI, radians; controls absolute), and with
    # model="compare" the linear run's lin_x ... lin_altitude after them; with outputs=True
    # the output signals nz, nz_sensor, gamma, ay after those (and lin_nz ... under compare).

    def step(self, input, amplitude, duration=60.0, start=0.0, **options):
        """A step of ``amplitude`` (rad; throttle 0..1) in the control ``input`` (elevator,
        aileron, rudder, throttle) from ``start`` s on, for ``duration`` s (notes eq. 6.17).

        ``options``: ``model`` "nonlinear" (the default with a trim), "linear" (the default and
        the only run at a derivatives file's reference:
        the 12-state model linearized at the trim, body axes) or "compare" (both on one time
        grid: the CSV's lin_* columns); ``rate`` (Hz; default: 20 samples in the
        shortest time constant or period of the linearization, 10 to 1000 Hz, as the command
        line), ``rtol``, ``atol`` (CVODE,
        default 1e-8), ``method`` (CVODE's: "auto", the default, Adams-Moulton or BDF from the
        stiffness of the Jacobian at the start; "adams"; "bdf"), ``wind`` (a constant wind x, y, z in m/s, earth axes), ``outputs``
        (True: the output-signal columns nz and nz_sensor in g, gamma in rad, ay in m/s^2 of
        each run, as ``--outputs``; at a trim only) with ``sensor_x`` (nz_sensor's position, m
        ahead of the centre of mass, as ``--sensor-x``; default 0). The frame's
        ``attrs`` hold ``model``, CVODE's ``stats`` per run and the ``start`` state's trim.
        Raises :class:`flightsim.NoSolutionError` where a run leaves the model's validity
        (the frame up to there is the error's ``response``), :class:`flightsim.InputError`
        for a bad argument or a control past its limit."""
        return self._respond("step", duration, input=input, amplitude=amplitude, start=start,
                             **options)

    def impulse(self, input, amplitude, width=0.1, duration=60.0, start=0.0, **options):
        """The pulse of notes eq. (6.18): height ``amplitude / width`` for ``width`` s from
        ``start``, so its area is ``amplitude`` (rad s; throttle: s). Options as :meth:`step`."""
        return self._respond("impulse", duration, input=input, amplitude=amplitude,
                             width=width, start=start, **options)

    def doublet(self, input, amplitude, width=2.0, duration=60.0, start=0.0, **options):
        """``+amplitude`` for ``width / 2`` s from ``start``, then ``-amplitude`` for
        ``width / 2``, then 0 (rad; throttle 0..1). Options as :meth:`step`."""
        return self._respond("doublet", duration, input=input, amplitude=amplitude,
                             width=width, start=start, **options)

    def simulate(self, inputs, duration=None, **options):
        """The response to an input history, as ``flightsim sim --inputs``: a path to its CSV
        file, or a DataFrame (or a mapping of columns) with ``t`` (s, increasing) and any of
        ``elevator``, ``aileron``, ``rudder`` (rad), ``throttle`` (increments from the trim)
        and ``wind_x``, ``wind_y``, ``wind_z`` (m/s, earth axes, absolute), interpolated
        linearly between rows. ``duration`` defaults to the last row's time (60 s if that is
        0). Options as :meth:`step`; a bad history is an InputError naming its line as the
        CSV would have it (header line 1)."""
        return self._respond("history", duration, **history_inputs(inputs), **options)

    def _respond(self, shape, duration, model=None, rate=None, rtol=1e-8, atol=1e-8,
                 method="auto", wind=None, outputs=False, sensor_x=None, **inputs):
        if model is None:
            model = "nonlinear" if self.trimmed else "linear"
        if sensor_x is not None and not outputs:
            raise InputError("sensor_x: places the nz_sensor column of outputs=True; give "
                             "outputs=True")
        return respond(self, model, shape, duration, rate, rtol, atol, method, wind,
                       bool(outputs), 0.0 if sensor_x is None else number("sensor_x", sensor_x),
                       **inputs)
