# Babybot, Fig. 6: the head still, a red toy passing back and forth in front of it (20 deg either way, 4 s there and
# back). The colour tracker bootstraps from the motion (temporal differencing while the head is still), builds the
# object and background HS histograms (14 x 10, HSI saturation) and then segments by back-projection; the estimate
# is the segmented region's centroid, computed in Cartesian coordinates of the log-polar cells.
name: babybot_segmentation
head: babybot
duration: 12.0
stimulus: {type: toy, motion: sweep, amplitude_deg: 20, period: 4, distance: 0.8}
tracker: {type: colour}
controller: {type: none}
expect:
  - that: tracking.precision_10px >= 0.9
    why: "the issue: the estimate within 2 deg (7.7 px at f = 221.7 px) on 90% of in-view frames
      (test_babybot.cpp), so within 10 px on at least as many"
  - that: tracking.lost <= 30
    why: "the same bound: lost frames count as misses, so at most 10% of the 300 in-view frames"
  - that: saccades.count == 0
    why: "controller none: the head stays still (Fig. 6: head control off), which lets motion bootstrap the histograms"
