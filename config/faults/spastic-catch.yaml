# A case of the fault matrix (exoservo faults; docs/safety.md): elbow-flexion-fast with the spastic subject s1-spastic (catch above 30°/s).
name: spastic-catch
what: "elbow-flexion-fast with the spastic subject s1-spastic (catch above 30°/s)"
seed: 1015  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-fast
controller: ctc
subject: s1-spastic
camera: off
