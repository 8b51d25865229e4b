# Blue 0 drives straight at (10, 10) for 1.5 s (a slow drive), then stops.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: robot_straight
robot: [-0.64997, -0.29989, -0.040]
ball: {position: [0.00000, 0.45000]}
commands:
  - {at: 0.0, wheels: [10, 10]}
  - {at: 1.5, wheels: [0, 0]}
