"""Small-perturbation models as NumPy matrices and python-control state-space systems."""

import numpy as np


class LinearSystem:
    """x' = A x + B u in perturbations from the operating point (SI, radians): ``A``, ``B``
    (NumPy arrays) and the names of their ``states`` and ``inputs``."""

    def __init__(self, states, inputs, A, B):
        self.states = list(states)
        self.inputs = list(inputs)
        self.A = np.array(A, dtype=float)
        self.B = np.array(B, dtype=float)

    def to_control(self, name=None):
        """A ``control.StateSpace`` with C = I and D = 0: its outputs are the states, and
        states, inputs and outputs carry the names of ``states`` and ``inputs``."""
        n, m = self.B.shape
        return self._state_space(np.eye(n), np.zeros((n, m)), self.states, name)

    def _state_space(self, C, D, outputs, name):
        import control

        return control.ss(self.A, self.B, C, D, states=self.states, inputs=self.inputs,
                          outputs=outputs, name=name)

    def __repr__(self):
        return f"<{type(self).__name__} states={self.states} inputs={self.inputs}>"


def _block_diagonal(longitudinal, lateral):
    """The two blocks side by side: states [u, w, q, theta, v, p, r, phi, psi], inputs
    [elevator, throttle, aileron, rudder]."""
    n1, m1 = longitudinal.B.shape
    n2, m2 = lateral.B.shape
    A = np.zeros((n1 + n2, n1 + n2))
    B = np.zeros((n1 + n2, m1 + m2))
    A[:n1, :n1], A[n1:, n1:] = longitudinal.A, lateral.A
    B[:n1, :m1], B[n1:, m1:] = longitudinal.B, lateral.B
    return (longitudinal.states + lateral.states, longitudinal.inputs + lateral.inputs, A, B)


class LinearModel(LinearSystem):
    """The linear model of an operating point, the content of ``flightsim linearize --json``.

    ``longitudinal`` ([u, w, q, theta] x [elevator, throttle]) and ``lateral``
    ([v, p, r, phi, psi] x [aileron, rudder]) are :class:`LinearSystem` blocks; ``full`` is
    the 12-state numeric linearization [x, y, z, u, v, w, p, q, r, phi, theta, psi] x
    [elevator, aileron, rudder, throttle] (None for a derivatives file's analytic model).
    ``A``, ``B``, ``states``, ``inputs`` of the model itself are ``full``'s where it exists,
    else the two blocks side by side (9 states). ``axes`` is "stability" or "body".

    ``outputs`` (at a trim; None at a derivatives file's reference) is ``linearize --json``'s
    "outputs": y = C x + D u of the output signals (notes eq. 7.4) over the 12 body-axes
    states, perturbations in SI and radians: ``signals`` (nz, nz_sensor, altitude, gamma, ay,
    V, alpha, beta), their ``units``, ``states``, ``inputs``, ``C``, ``D`` (NumPy),
    ``sensor_x`` (m ahead of the centre of mass, of nz_sensor) and ``axes`` ("body").
    :meth:`to_control` has them as outputs after the states, C carried to the model's axes.
    """

    def __init__(self, native):
        self.axes = native["axes"]
        outputs = native["outputs"]
        self._outputs_C = None if outputs is None else np.array(outputs.pop("C_model"))
        self.outputs = outputs
        self.longitudinal = LinearSystem(**native["longitudinal"])
        self.lateral = LinearSystem(**native["lateral"])
        full = native["full"]
        self.full = None if full is None else LinearSystem(**full)
        if self.full is not None:
            super().__init__(self.full.states, self.full.inputs, self.full.A, self.full.B)
        else:
            super().__init__(*_block_diagonal(self.longitudinal, self.lateral))

    def to_control(self, name=None):
        """A ``control.StateSpace`` of the model: its outputs are the states (C = I, D = 0)
        and then, at a trim, the output signals of ``outputs`` (their C in the model's axes:
        the same physical signal in stability or body axes), all named."""
        if self.outputs is None:
            return super().to_control(name)
        n, m = self.B.shape
        C = np.vstack([np.eye(n), self._outputs_C])
        D = np.vstack([np.zeros((n, m)), self.outputs["D"]])
        return self._state_space(C, D, self.states + list(self.outputs["signals"]), name)
