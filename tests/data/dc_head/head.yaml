# A turntable on a DC motor velocity drive carrying a servo-tilted camera; the turntable (90 deg/s, 450 deg/s^2, 4096-count encoder), for the drive's tests.
mjcf: dc_head.xml
urdf: dc_head.urdf
joints:
  yaw:
    {part: neck, axis: pan, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 90, max_accel_deg_s2: 450, encoder_counts_per_rev: 4096}}
  pitch:
    {part: camera, camera: cam, axis: tilt, commands: [position],
     actuator: {model: hobby_servo, resolution_deg: 0.5, max_speed_deg_s: 300, max_accel_deg_s2: 6000}}
cameras:
  cam: {width: 320, height: 240, fps: 30}
