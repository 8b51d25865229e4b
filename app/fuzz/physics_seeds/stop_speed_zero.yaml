ball:
  stop_speed: 0
