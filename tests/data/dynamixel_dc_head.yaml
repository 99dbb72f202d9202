# The test dc head's turntable on an emulated Dynamixel bus (velocity mode), for the backend's tests.
head: ./dc_head
actuators:
  type: dynamixel
  port: emulated
  baud: 57600
  update_period: 0.01
  joints:
    yaw: {id: 3, direction: -1, offset: 1000}
cameras: sim
