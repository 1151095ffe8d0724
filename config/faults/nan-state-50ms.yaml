# A case of the fault matrix (exoservo faults; docs/safety.md): the elbow's velocity NaN for 50 ms from t = 3 s.
name: nan-state-50ms
what: "the elbow's velocity NaN for 50 ms from t = 3 s"
seed: 1010  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
sensor: {kind: nan, joint: 4, start_s: 3.0, end_s: 3.05}
