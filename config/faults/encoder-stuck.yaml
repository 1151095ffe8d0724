# A case of the fault matrix (exoservo faults; docs/safety.md): the elbow's encoder stuck for 0.5 s from t = 3 s.
name: encoder-stuck
what: "the elbow's encoder stuck for 0.5 s from t = 3 s"
seed: 1012  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
sensor: {kind: stuck, joint: 4, start_s: 3.0, end_s: 3.5}
