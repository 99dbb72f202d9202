# A short pendulum run for determinism tests: noisy truth tracker and a scripted eye so every column moves.
head: uc9
stimulus: {type: pendulum, length: 1.0, distance: 0.56, amplitude_px: 40}
cameras: {width: 160, height: 120, fps: 30}
duration: 1.5
seed: 7
tracker: {type: truth, noise_px: 1.5, delay: 0.033}
latency: 0.02
controller:
  type: script
  steps: [{joint: left_eye_pan, t: 0.3, deg: 8}]
  sines: [{joint: neck_pan, amplitude_deg: 3, freq_hz: 1.0, start: 0.5}]
record: {video: false}
rig: ../../rigs/sim.yaml
