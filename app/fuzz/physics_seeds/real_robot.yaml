base: real-robot
name: rr
ball:
  linear_drag: 0.1
