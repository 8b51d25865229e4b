# Blue 0 drives an arc with wheels (30, 50) for 1.5 s, then stops.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: robot_arc
robot: [-0.40006, -0.39988, 0.087]
ball: {position: [0.00000, 0.45000]}
commands:
  - {at: 0.0, wheels: [30, 50]}
  - {at: 1.5, wheels: [0, 0]}
