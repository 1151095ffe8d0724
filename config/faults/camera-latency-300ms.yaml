# A case of the fault matrix (exoservo faults; docs/safety.md): reaching: the frames of 1 s from t = 8 s arrive 300 ms late.
name: camera-latency-300ms
what: "reaching: the frames of 1 s from t = 8 s arrive 300 ms late"
seed: 1021  # the case's place in the matrix: the same figures run alone or with the rest
exercise: reaching
controller: adaptive-tde
subject: s1
camera: ideal
camera_faults: {latency_spikes_s: [[8.0, 9.0]]}
