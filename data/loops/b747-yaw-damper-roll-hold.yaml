# Yaw damper (r -> rudder, washed out) together with roll-attitude hold (phi -> aileron), two
# loops of one lateral plant (notes Fig. 7.2 with matrices; docs/cli/loop-spec.md). Use with
# data/b747-cruise.yaml:
#   flightsim loop data/b747-cruise.yaml --spec data/loops/b747-yaw-damper-roll-hold.yaml
# The washout (2 s) passes the Dutch-roll yaw rate and blocks the steady r of a turn, so the
# damper does not oppose a turn; the roll loop holds the bank with proportional and integral.
controls: [aileron, rudder]
outputs: [phi, r]
feedback:
  - {name: phi, gains: {phi: 1}, lag: 0.05}
  - {name: r, gains: {r: 1}, lag: 0.02, washout: 2}
controller:
  - {control: aileron, feedback: phi, kp: -1.0, ki: -0.1}
  - {control: rudder, feedback: r, kp: -1.5}
gusts: [v_g]
step: {phi: 0.0175}  # 1 deg of bank (the --nonlinear run's reference), rad
