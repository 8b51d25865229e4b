# Blue 0, heading -90 deg, drives at (40, 40) into a ball lying 0.1 m from the wall y = -0.65 and pins it against the wall: where the ball squirts, how the robot turns; then stops.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: ball_push
robot: [-0.00009, -0.29927, -90.449]
ball: {position: [0.00500, -0.55000]}
commands:
  - {at: 0.0, wheels: [40, 40]}
  - {at: 2.0, wheels: [0, 0]}
