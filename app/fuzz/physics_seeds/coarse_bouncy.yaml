dt: 0.05
substeps: 3
ball:
  mass: 0.005
  radius: 0.01
restitution:
  ball_robot: 1
  ball_wall: 1
