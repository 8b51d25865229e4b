# Blue 0, heading -45 deg, drives at (30, 30) into a ball in front of the corner triangle at (0.75, -0.65), beside the right goal; then stops. FIRASim's ball escapes the corner along the goal line.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: ball_push
robot: [0.42112, -0.42054, -45.357]
ball: {position: [0.58000, -0.58000]}
commands:
  - {at: 0.0, wheels: [30, 30]}
  - {at: 2.0, wheels: [0, 0]}
