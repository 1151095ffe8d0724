# A case of the fault matrix (exoservo faults; docs/safety.md): 5 % of the packets sent twice, each way.
name: duplicate-5pct
what: "5 % of the packets sent twice, each way"
seed: 1006  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_robot: {duplicate: 0.05}
to_controller: {duplicate: 0.05}
