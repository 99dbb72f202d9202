head: uc9
duration: 1
stimulus: {type: pendulum, length: 1.0
cameras: {width: 160}
