# The ball, placed at 1.0 m/s along +x, rolls into the side of blue 0 standing still (heading 90 deg).
# Placements: the trace's first row (t = 0, after FIRASim settled the bodies).
kind: ball_into_robot
robot: [-0.00009, -0.29928, 89.528]
ball: {position: [-0.50000, -0.30000], velocity: [1.0, 0.0]}
