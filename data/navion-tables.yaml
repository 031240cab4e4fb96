# North American Navion at sea level, its aerodynamics as tables (aerodynamics.tables): the
# tables form of data/navion.yaml, every table built from the same published derivatives, so
# that the tables reproduce that file's linear build-up exactly (linear data on every grid,
# extended linearly beyond it) and every command gives navion.yaml's numbers. Nelson's data are
# in the stability axes of the reference condition; here body axes = those stability axes, so
# the aircraft trims near alpha = 0 (CL0 = 0.41 is the lift at alpha = 0, Cm0 = 0).
# Units converted to SI: lb -> N x 4.448222, slug ft^2 -> kg m^2 x 1.355818, ft -> m x 0.3048,
# slug/ft^3 -> kg/m^3 x 515.379.
name: North American Navion
source: >-
  Nelson, Flight Stability and Automatic Control, 2nd ed., 1998, App. B (Navion data,
  after Teper); Stanford AA271 transcription; as quoted in shared/reference/aircraft-data.md.
  Thrust level, alpha_max and control limits are not from the source (see comments)
# W = 2750 lb = 12232.61 N; mass = W / g = 12232.61 / 9.80665 = 1247.379 kg.
mass: 1247.379
# Ix = 1048, Iy = 3000, Iz = 3530 slug ft^2, Ixz = 0 (stability axes)
inertia: { Ixx: 1420.897, Iyy: 4067.454, Izz: 4786.038, Ixz: 0.0 }
# S = 184 ft^2, c = 5.7 ft, b = 33.4 ft
geometry: { S: 17.09416, c: 1.737360, b: 10.18032 }
propulsion:
  # One propeller engine on the thrust axis through the CG (z = 0), constant power:
  # T = dp * max_thrust * (rho/rho0) * (V / 53.64)^-1.
  # max_thrust chosen so that trim throttle is about 0.65: at the condition
  # qbar = 0.5 * 1.225571 * 53.64^2 = 1763.14 Pa, drag ~ CD0 qbar S = 0.05 * 30139.3 = 1507 N
  # (alpha at trim is about -0.001 rad, so CDa alpha is negligible), and
  # 1507 N / 0.65 / (1.225571/1.225) = 2317 N -> 2320 N. Check: 2320 N * 53.64 m/s = 124 kW
  # thrust power, i.e. the Navion's 205 hp (153 kW) at a propeller efficiency of about 0.81.
  engines:
    - { max_thrust: 2320.0, position: [0.0, 0.0, 0.0], angle: 0.0 }
  density_exponent: 1.0
  speed_exponent: -1.0
  reference_speed: 53.64
aerodynamics:
  alpha_max: 0.25               # not from the source: an estimate of clean stall (~14 deg)
  tables:
    # The build-up's axes: CL, CD, CY, Cl, Cm, Cn in the stability axes of alpha, rates
    # p_hat = p_s b/2V, q_hat = q c/2V, r_hat = r_s b/2V in those axes. Each coefficient is the
    # sum of its tables; a table with `times` is a derivative times that rate. Values over alpha
    # are CL0 + CLa alpha, CD0 + CDa alpha, Cma alpha at alpha = -0.1 ... 0.3 rad; the control
    # tables are the control derivatives times the deflection at the control limits.
    axes: stability
    CL:
      - breakpoints: { alpha: [-0.1, 0.0, 0.1, 0.2, 0.3] }
        values: [-0.034, 0.41, 0.854, 1.298, 1.742]          # CL0 = 0.41, CLa = 4.44
        extrapolate: linear
      - breakpoints: { elevator: [-0.35, 0.35] }
        values: [-0.12425, 0.12425]                          # CLde = 0.355
        extrapolate: linear
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [3.8, 3.8]                                   # CLq
        times: q_hat
    CD:
      - breakpoints: { alpha: [-0.1, 0.0, 0.1, 0.2, 0.3] }
        values: [0.017, 0.05, 0.083, 0.116, 0.149]           # CD0 = 0.05, CDa = 0.33, K = 0
        extrapolate: linear
    CY:
      - breakpoints: { beta: [-0.3, 0.3] }
        values: [0.1692, -0.1692]                            # CYb = -0.564
        extrapolate: linear
      - breakpoints: { rudder: [-0.5, 0.5] }
        values: [-0.0785, 0.0785]                            # CYdr = 0.157
        extrapolate: linear
    Cl:
      - breakpoints: { beta: [-0.3, 0.3] }
        values: [0.0222, -0.0222]                            # Clb = -0.074
        extrapolate: linear
      - breakpoints: { aileron: [-0.35, 0.35] }
        values: [0.0469, -0.0469]                            # Clda = -0.134
        extrapolate: linear
      - breakpoints: { rudder: [-0.5, 0.5] }
        values: [-0.0535, 0.0535]                            # Cldr = 0.107
        extrapolate: linear
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [-0.41, -0.41]                               # Clp
        times: p_hat
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [0.107, 0.107]                               # Clr
        times: r_hat
    Cm:
      - breakpoints: { alpha: [-0.1, 0.0, 0.1, 0.2, 0.3] }
        values: [0.0683, 0.0, -0.0683, -0.1366, -0.2049]     # Cm0 = 0, Cma = -0.683
        extrapolate: linear
      - breakpoints: { elevator: [-0.35, 0.35] }
        values: [0.32305, -0.32305]                          # Cmde = -0.923
        extrapolate: linear
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [-9.96, -9.96]                               # Cmq
        times: q_hat
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [-4.36, -4.36]                               # Cmadot
        times: alphadot_hat
    Cn:
      - breakpoints: { beta: [-0.3, 0.3] }
        values: [-0.0213, 0.0213]                            # Cnb = 0.071
        extrapolate: linear
      - breakpoints: { aileron: [-0.35, 0.35] }
        values: [-0.001225, 0.001225]                        # Cnda = 0.0035
        extrapolate: linear
      - breakpoints: { rudder: [-0.5, 0.5] }
        values: [0.036, -0.036]                              # Cndr = -0.072
        extrapolate: linear
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [-0.0575, -0.0575]                           # Cnp
        times: p_hat
      - breakpoints: { alpha: [-0.1, 0.3] }
        values: [-0.125, -0.125]                             # Cnr
        times: r_hat
flying_qualities: { class: I, category: B }   # light aircraft, cruise
condition:
  # Nelson's data are for sea level; the condition is flown 1000 ft up so that a simulation
  # from it has room to descend, with the density held at Nelson's sea-level value.
  altitude: 304.8               # 1000 ft
  speed: 53.64                  # 176 ft/s
  gamma: 0.0
  density: 1.225571             # Nelson's 0.002378 slug/ft^3 x 515.379 (ISA at sea level: 1.225)
