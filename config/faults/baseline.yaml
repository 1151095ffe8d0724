# A case of the fault matrix (exoservo faults; docs/safety.md): no fault: the protocol alone.
name: baseline
what: "no fault: the protocol alone"
seed: 1000  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
