# A case of the fault matrix (exoservo faults; docs/safety.md): nothing from the controller after t = 4 s, as if its process died.
name: controller-killed
what: "nothing from the controller after t = 4 s, as if its process died"
seed: 1014  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_robot: {cut_at_s: 4.0}
