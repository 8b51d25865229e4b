# Every field in range; together a ball that never slows bounces off walls and charging robots
# faster than a ball can move (10 m/s): the game stops at that tick.
ball:
  floor_friction: 0
restitution:
  ball_wall: 1
  ball_robot: 1
robot:
  max_wheel_speed: 120
  motor_torque: 1
  traction_coefficient: 2
