# A case of the fault matrix (exoservo faults; docs/safety.md): the elbow's reading's lowest exponent bit flipped for one tick (t = 3 s).
name: encoder-bit-flip
what: "the elbow's reading's lowest exponent bit flipped for one tick (t = 3 s)"
seed: 1013  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
sensor: {kind: bit-flip, joint: 4, start_s: 3.0, end_s: 3.0}
