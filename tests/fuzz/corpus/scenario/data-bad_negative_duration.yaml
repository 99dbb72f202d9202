head: uc9
stimulus: {type: pendulum}
duration: -5
