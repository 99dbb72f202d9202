# The sweep benchmark's six points: the pendulum pursuit (DI, partitioned control, vergence) for 4 s at six
# latencies, without video, so that each point is mostly loop and little start-up.
name: sweep_bench
scenario: ../../scenarios/uc9_pendulum.yaml
set: {duration: 4, record.video: false, record.frames: false}
axes:
  latency: [0.0, 0.02, 0.04, 0.06, 0.08, 0.1]
