# babybot: the 5-DoF head of Metta, Gasteratos & Sandini (q1 neck pan, q2 neck tilt, q3 common eye tilt, q4 right
# eye pan, q5 left eye pan) on a rotating torso (torso_yaw in babybot.xml, turned by a scenario's disturbance).
# DC motors through harmonic drives: velocity-commanded, no backlash, encoders read the position. The paper gives no
# speeds, only that the head "mimics the human visual system in terms of speed and acceleration": eyes 600 deg/s
# and 20000 deg/s^2, so that a 20 deg saccade takes about 63 ms and a 10 deg one 45 ms at full acceleration, as a
# human one does (the main sequence: about 21 ms + 2.2 ms a degree; peak speeds of 400-700 deg/s). The common eye
# tilt a little slower; the neck, which carries the whole head, far slower (90 deg/s).
# Encoders: 4096 counts per joint revolution (a 512-line encoder behind a 1:8 stage of the harmonic drive would
# give more; 4096 is what a Dynamixel-class bus reports, 0.09 deg).
name: babybot
mjcf: babybot.xml
urdf: babybot.urdf
joints:
  neck_pan:
    {part: neck, axis: pan, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 90, max_accel_deg_s2: 900, encoder_counts_per_rev: 4096,
                control_period: 0.002}}
  neck_tilt:
    {part: neck, axis: tilt, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 90, max_accel_deg_s2: 900, encoder_counts_per_rev: 4096,
                control_period: 0.002}}
  eye_tilt:
    {part: eyes, axis: tilt, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 500, max_accel_deg_s2: 16000, encoder_counts_per_rev: 4096,
                control_period: 0.002}}
  right_eye_pan:
    {part: camera, camera: right_eye, axis: pan, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 600, max_accel_deg_s2: 20000, encoder_counts_per_rev: 4096,
                control_period: 0.002}}
  left_eye_pan:
    {part: camera, camera: left_eye, axis: pan, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 600, max_accel_deg_s2: 20000, encoder_counts_per_rev: 4096,
                control_period: 0.002}}
# Two colour cameras at 25 Hz (one control step every 40 ms). The paper's sensors are log-polar CMOS chips; here
# each renders 256x256 Cartesian pixels that are resampled into 32 rings x 64 sectors (the paper's 2048 pixels):
# projection logpolar. The log records where the truth falls on the sensor (<prefix>_truth_ring, _truth_sector)
# and a colour tracker on these cameras works on their rings and sectors.
# The left eye leads (Fig. 9 is the left eye's map).
cameras:
  left_eye: {dominant: true, width: 256, height: 256, fps: 25, projection: logpolar, rings: 32, sectors: 64, log_prefix: left}
  right_eye: {width: 256, height: 256, fps: 25, projection: logpolar, rings: 32, sectors: 64, log_prefix: right}
sensors:
  gyro: {kind: gyro, site: imu, rate: 200, noise_deg_s: 0.2}
rest: {}
