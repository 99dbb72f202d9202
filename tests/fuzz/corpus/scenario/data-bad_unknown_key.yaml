head: uc9
duration: 1
cameras:
  width: 160
  hieght: 120
