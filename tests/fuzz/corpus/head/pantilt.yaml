# pantilt: a 2-DoF pan-tilt camera on a post (pantilt.xml, pantilt.urdf): one pinhole camera, position-driven
# hobby servos on a fast line, no neck, no second eye. Any controller that asks for "the pan and tilt joints of the
# dominant camera" runs on it.
name: pantilt
mjcf: pantilt.xml
urdf: pantilt.urdf
joints:
  pan:
    {part: camera, camera: cam, axis: pan, commands: [position],
     actuator: {model: hobby_servo, resolution_deg: 0.5, max_speed_deg_s: 300, max_accel_deg_s2: 6000, linkage: 0.0,
                update_period: 0.01}}
  tilt:
    {part: camera, camera: cam, axis: tilt, commands: [position],
     actuator: {model: hobby_servo, resolution_deg: 0.4, max_speed_deg_s: 300, max_accel_deg_s2: 6000, linkage: 0.0,
                update_period: 0.01}}
cameras:
  cam: {dominant: true, width: 320, height: 240, fps: 30, projection: pinhole}
rest: {pan: 0, tilt: 0}
