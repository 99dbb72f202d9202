# The default rig: commands go to the simulated servos, images come from the simulated eyes.
actuators: sim
cameras: sim
