# A head whose MJCF is malformed: the error names the MJCF's own line and attribute.
mjcf: bad_head.xml
urdf: bad_head.urdf
joints:
  neck_pan: {part: neck, axis: pan, actuator: {model: hobby_servo}}
