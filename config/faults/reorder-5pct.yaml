# A case of the fault matrix (exoservo faults; docs/safety.md): 5 % of the packets overtaken by the next, each way.
name: reorder-5pct
what: "5 % of the packets overtaken by the next, each way"
seed: 1007  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_robot: {reorder: 0.05}
to_controller: {reorder: 0.05}
