# A case of the fault matrix (exoservo faults; docs/safety.md): the elbow's encoder reads 5° off for one tick (t = 3 s).
name: encoder-spike
what: "the elbow's encoder reads 5° off for one tick (t = 3 s)"
seed: 1011  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
sensor: {kind: spike, joint: 4, start_s: 3.0, end_s: 3.0}
