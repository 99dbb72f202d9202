# The PTZ stereo rig's oscillation response: a seated person's head sways 0.8 m side to side (about 18 deg of pan)
# and back every 8 s, 2.5 m in front of the rig, tracked through the paper's P law around its identified plant
# with the dead time L = 0.48 s (see ptz_step.yaml). The report fits sines to the nose's direction and the left
# camera's pan: the type-0 loop's gain at 0.125 Hz and its phase lag.
name: ptz_sine
head: ptz_stereo
stimulus: {type: person, motion: sine, from: [0.4, -0.3, 2.5], to: [-0.4, -0.3, 2.5], period: 8.0}
duration: 40.0
latency: 0.48
tracker: {type: nose}
controller: {type: ptz, preset: paper, kc: 0.5}
record: {video: true, frames: false}
# Not expected here: the issue's triangulation within 2% on 90% of frontal frames (this paper preset: 79.5%; the best
# presets meet it on ptz_step).
expect:
  - that: oscillation.gain between 0.46 and 0.56
    why: "the type-0 loop Kc G / (1 + Kc G) at 0.125 Hz (Kc = 0.5, L = 0.48 s, the law's half-frame hold): 0.51;
      +-10% for the nose tracker's noise over 3 cycles"
  - that: oscillation.phase_deg between -36 and -26
    why: "the same closed loop's phase: -31 deg; +-5 deg"
  - that: nose.within_4px >= 0.9
    why: "the issue: the nose within 4 px on 90% of frontal frames (the seated, swaying head stays frontal)"
