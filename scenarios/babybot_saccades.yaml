# Babybot, Fig. 7a against 7b and the Fig. 9 map: a red toy held still for 14 s (the first learning stage: C from 0,
# eq. 9, while exploration decays), then jumping to a random place within 15 deg every 1.5 s. Each jump above the
# threshold starts a trial; each foveation trains the left eye's saccade map (eq. 10), which fires once it holds
# 40 pairs. learned.json in the run folder keeps C and the maps (load it with controller.load).
# The paper preset; `--set controller.preset=best` gives the named departures (local linear map units, a VOR that
# fades out on a stalled gyro).
name: babybot_saccades
head: babybot
duration: 300.0
latency: 0.02
stimulus: {type: toy, motion: jumps, field_deg: 15, interval: 1.5, approach_time: 1.0, first_hold: 14, distance: 0.8}
# lost_frames 0: the toy keeps its colour, so the tracker keeps its model when a jump takes it out of sight.
tracker: {type: colour, lost_frames: 0}
controller_start: 1.0
controller: {type: sensorimotor, preset: paper, exploration: {half_life: 50}}
record: {video: false}
