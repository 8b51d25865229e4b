# Blue 0 spins in place at (-50, 50) for 0.5 s beside the ball; then stops. FIRASim moved the
# overlapping placement (ball at (0.045, -0.245)) to where t = 0 has it, 0.14 m from the robot's
# centre and already rolling away at 0.08 m/s: the spinning robot never touches it, so this
# trace measures a slow roll, not a kick.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: spin_kick
robot: [-0.00065, -0.29986, 0.356]
ball: {position: [0.06355, -0.17728], velocity: [0.02120, 0.07737]}
commands:
  - {at: 0.0, wheels: [-50, 50]}
  - {at: 0.5, wheels: [0, 0]}
