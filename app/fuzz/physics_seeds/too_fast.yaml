# each field in range, together robots at 50 rad/s x 0.05 m x 2 = 5 m/s
robot:
  wheel_radius: 0.05
  max_wheel_speed: 100
