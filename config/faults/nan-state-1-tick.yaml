# A case of the fault matrix (exoservo faults; docs/safety.md): the elbow's velocity NaN in one state (t = 3 s).
name: nan-state-1-tick
what: "the elbow's velocity NaN in one state (t = 3 s)"
seed: 1009  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
sensor: {kind: nan, joint: 4, start_s: 3.0, end_s: 3.0}
