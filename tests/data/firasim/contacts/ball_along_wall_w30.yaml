# Blue 0 drives at (30, 30) along the wall y = -0.65 into a ball touching it and pushes it along the wall; then stops.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: ball_push
robot: [-0.55001, -0.60735, 0.015]
ball: {position: [-0.40000, -0.62850]}
commands:
  - {at: 0.0, wheels: [30, 30]}
  - {at: 2.0, wheels: [0, 0]}
