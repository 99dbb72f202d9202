# Babybot's VOR: the eyes fixate a still toy while the torso turns under the head (0.5 Hz, +-20 deg). First the
# closed loop learns C (eq. 9) with the head still; from 12 s the torso turns with the VOR off, from 22 s on, and
# from 32 s the torso steps (+15 deg, back to 0) with the VOR on. The VOR counter-rotates the eyes at the gyro's
# rate (200 Hz), gain 1; the best preset also fades it out when the gyro stalls (gyro.stall_at, gyro.stall). Pursuit
# is off and the closed loop keeps the paper preset's gain (4/s): the slip without the VOR is that loop's alone (the
# paper preset's run: babybot_vor).
name: babybot_vor_best
head: babybot
duration: 38.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 10, interval: 1000, approach_time: 1.0, distance: 0.8}
controller_start: 1.5
tracker: {type: colour, preset: best}
controller: {type: sensorimotor, preset: best, pursuit: 0, gain: 4, saccades: false, second_eye: true, exploration: {half_life: 50},
             vor: true, vor_from: 22}
disturbance:
  joint: torso_yaw
  sines: [{amplitude_deg: 20, freq_hz: 0.5, start: 12, stop: 32}]
  steps: [{t: 33, deg: 15}, {t: 35.5, deg: 0}]
expect:
  - that: vor.gain between 0.9 and 1.1
    why: "the VOR counter-rotates the eyes at the gyro's rate with gain 1 (see the top); the issue's bound: 0.9-1.1"
  - that: vor.slip_rms_off_deg_s > 20
    why: "without the VOR the 4/s loop lags far behind the torso's peak rate, 63 deg/s (20 deg at 0.5 Hz;
      test_babybot.cpp)"
  - that: vor.slip_rms_on_deg_s <= 7.5
    why: "the issue: the VOR leaves at most 20% of the slip without it (slip_rms_off: 37.8 deg/s, so 7.6)"
