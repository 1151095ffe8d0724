# A case of the fault matrix (exoservo faults; docs/safety.md): 1 % of the packets lost, each way, at random.
name: loss-1pct
what: "1 % of the packets lost, each way, at random"
seed: 1001  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_robot: {loss: 0.01}
to_controller: {loss: 0.01}
