# A turntable on a DC motor velocity drive (90 deg/s, 450 deg/s^2, 4096-count encoder), for the drive's tests.
mjcf: dc_head.xml
urdf: dc_head.urdf
joints:
  yaw:
    {part: neck, axis: pan, commands: [velocity, position],
     actuator: {model: dc_velocity, max_velocity_deg_s: 90, max_accel_deg_s2: 450, encoder_counts_per_rev: 4096}}
cameras:
  cam: {width: 320, height: 240, fps: 30}
