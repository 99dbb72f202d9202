head: uc9
duration: 1
cameras:
  width: 1280
  height: 960
