# Blue 0 at (50, 50) drives head-on into yellow 0 standing idle (wheels 0): how far it shoves it; then stops.
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: robot_push
robot: [-0.45005, -0.29990, 0.074]
robot2: [-0.14990, -0.29990, 179.882]
ball: {position: [0.00000, 0.45000]}
commands:
  - {at: 0.0, wheels: [50, 50]}
  - {at: 2.0, wheels: [0, 0]}
