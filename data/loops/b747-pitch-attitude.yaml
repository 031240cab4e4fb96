# Pitch-rate damper inside pitch-attitude hold, on the elevator (notes Fig. 7.2 with matrices;
# docs/cli/loop-spec.md). Use with data/b747-cruise.yaml:
#   flightsim loop data/b747-cruise.yaml --spec data/loops/b747-pitch-attitude.yaml
# The cascade elevator = kq (kth (theta_ref - theta) - q) is the notes' single level
# c = J (r - z) with J = [kq, kq kth] (and a reference on z_q of 0): here kq = -1.5 rad of
# elevator per rad/s (the elevator's positive deflection pitches the nose down), the attitude
# loop -2 rad/rad proportional with an integral -0.4 /s that removes the steady error.
controls: [elevator]
outputs: [q, theta]
feedback:
  - {name: q, gains: {q: 1}, lag: 0.02}       # rate gyro, 20 ms
  - {name: theta, gains: {theta: 1}, lag: 0.05}  # attitude from the inertial platform
controller:
  - {control: elevator, feedback: q, kp: -1.5}
  - {control: elevator, feedback: theta, kp: -2, ki: -0.4}
gusts: [w_g]
step: {theta: 0.0175}  # 1 deg of pitch attitude (the --nonlinear run's reference), rad
