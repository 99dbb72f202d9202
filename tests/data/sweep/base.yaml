# A short, cheap run for the suite and sweep tests: the head holds still, the truth tracker adds Gaussian noise of
# noise_px per axis to the pendulum ball's true centre. The centre error is then Rayleigh-distributed: mean
# noise_px * sqrt(pi / 2) (1.88 px at 1.5 px), within 5 px with probability 1 - exp(-25 / (2 noise_px^2)) (0.996).
head: uc9
stimulus: {type: pendulum, length: 1.0, distance: 0.56, amplitude_px: 40}
cameras: {width: 160, height: 120, fps: 30}
duration: 1.5
seed: 3
tracker: {type: truth, noise_px: 1.5}
controller: none
record: {video: false}
rig: ../../../rigs/sim.yaml
expect:
  - that: tracking.mean between 1.4 and 2.4
    why: "Rayleigh mean 1.88 px; 45 frames give it a standard error of 0.15 px: 3 of them either side"
  - that: tracking.precision_5px >= 0.93
    why: "0.996 expected; 45 frames: at most 3 misses"
