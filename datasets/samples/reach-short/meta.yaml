# exoservo dataset (datasets/README.md)
format: exoservo.dataset/2
exoservo_version: 0.1.0
created_utc: 2026-12-24T08:26:21Z
producer: sim
seed: 1
camera: ""
complete: true
streams:
  joints: {rows: 3692, dropped: 0}
  measurements: {rows: 53, dropped: 0}
  events: {rows: 4, dropped: 0}
  estimates: {rows: 3692, dropped: 0}
  truth: {rows: 3692, dropped: 0}
  cam0: {rows: 55, dropped: 0}
files:
  robot: |
    # ETS-MARSE: 7-DOF upper-limb rehabilitation exoskeleton (right arm).
    # Sources: Brahmi et al. 2018 (seed 001) Table 1 (modified DH), Table 2 (workspace), Table 3
    # (masses, centres of mass, link lengths); Rahman et al. (seed 000) §II (Maxon EC45/EC90 motors).
    # Everything the papers do not give is estimated; docs/model.md says how, value by value.
    #
    # Conventions: SI units and radians inside exoservo; keys ending in _deg are degrees.
    # DH rows follow Craig: T_{i-1,i} = RotX(alpha) TransX(a) RotZ(q_i + theta_offset) TransZ(d).
    # d_m may be a number or one of the names under lengths_m.
    # Each joint's link is the body joint i moves, with its centre of mass and inertia tensor (about
    # the centre of mass, as [xx, yy, zz, xy, xz, yz]) in frame i.

    name: ets-marse

    lengths_m:
      d_s: 0.145   # base to shoulder centre, along z0 (Table 3, joint 1)
      d_e: 0.250   # shoulder to elbow, upper arm (Table 3, joint 3)
      d_w: 0.267   # elbow to wrist, forearm (Table 3, joint 5)

    # Frame 0: z0 is the joint-1 axis and points down: at q = 0 the arm hangs straight along +z0
    # (elbow extended, Table 2 elbow 0°), so gravity is +z0.
    gravity_mps2: [0.0, 0.0, 9.81]

    # Tool frame = centre of the palm: 7.5 cm beyond the wrist centre along the hand axis (+x7, the
    # continuation of the forearm when the wrist is straight). Orientation as frame 7.
    tool:
      translation_m: [0.075, 0.0, 0.0]
      rpy_deg: [0.0, 0.0, 0.0]

    # Armature: motor rotor inertia reflected through the harmonic drive, J_rotor × ratio²
    # (docs/model.md, "Reflected rotor inertia").
    # Limits: workspace from Table 2. Continuous torque = motor nominal torque × harmonic-drive ratio
    # × 0.75 efficiency; velocity = motor nominal speed / ratio (docs/model.md, "Actuator limits").
    joints:
      - name: shoulder_horizontal
        motion: shoulder horizontal flexion/extension
        dh: {alpha_deg: 0, a_m: 0, d_m: d_s, theta_offset_deg: 0}
        workspace_deg: [0, 140]
        max_velocity_deg_s: 120
        max_torque_nm: 40
        armature_kgm2: 4.41
        link: {mass_kg: 3.475, com_m: [0, 0, -0.0466],
               inertia_kgm2: [0.009216, 0.009127, 0.006344, 0.0, 0.0, 0.000506]}
      - name: shoulder_vertical
        motion: shoulder vertical flexion/extension
        dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: 0}
        workspace_deg: [0, 140]
        max_velocity_deg_s: 120
        max_torque_nm: 40
        armature_kgm2: 4.41
        link: {mass_kg: 3.737, com_m: [0, -0.1959, 0],
               inertia_kgm2: [0.022341, 0.007212, 0.022827, 0.002753, 0.0, 0.0]}
      - name: shoulder_rotation
        motion: shoulder internal/external rotation
        dh: {alpha_deg: 90, a_m: 0, d_m: d_e, theta_offset_deg: 0}
        workspace_deg: [-85, 75]
        max_velocity_deg_s: 160
        max_torque_nm: 15
        armature_kgm2: 0.463
        link: {mass_kg: 0, com_m: [0, 0, 0], inertia_kgm2: [0, 0, 0, 0, 0, 0]}
      - name: elbow
        motion: elbow flexion/extension
        dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: 0}
        workspace_deg: [0, 120]
        max_velocity_deg_s: 160
        max_torque_nm: 15
        armature_kgm2: 0.463
        link: {mass_kg: 2.066, com_m: [0, -0.163, 0],
               inertia_kgm2: [0.013234, 0.002914, 0.013565, 0.001878, 0.0, 0.0]}
      - name: forearm
        motion: forearm pronation/supination
        dh: {alpha_deg: 90, a_m: 0, d_m: d_w, theta_offset_deg: 0}
        workspace_deg: [-85, 85]
        max_velocity_deg_s: 240
        max_torque_nm: 6
        armature_kgm2: 0.0925
        link: {mass_kg: 0, com_m: [0, 0, 0], inertia_kgm2: [0, 0, 0, 0, 0, 0]}
      - name: wrist_deviation
        motion: wrist ulnar/radial deviation
        dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: -90}
        workspace_deg: [-30, 20]
        max_velocity_deg_s: 240
        max_torque_nm: 4
        armature_kgm2: 0.0379
        link: {mass_kg: 0.779, com_m: [0.121, 0, 0],
               inertia_kgm2: [0.000642, 0.001246, 0.001228, 0.0, 0.000107, 0.0]}
      - name: wrist_flexion
        motion: wrist flexion/extension
        dh: {alpha_deg: -90, a_m: 0, d_m: 0, theta_offset_deg: 0}
        workspace_deg: [-50, 60]
        max_velocity_deg_s: 240
        max_torque_nm: 4
        armature_kgm2: 0.0379
        link: {mass_kg: 0.496, com_m: [0.0622, 0, 0],
               inertia_kgm2: [0.000403, 0.000612, 0.000605, 0.0, 0.000037, 0.0]}

  exercise: |
    # The sample's exercise (datasets/samples/README.md): the first target of the reaching task of
    # Brahmi et al. 2018 §4.1 (config/exercises/reaching.yaml), a fifth of the way there, and back:
    # a few seconds of Cartesian reaching under adaptive visual TDE control.
    name: reach-short
    description: "a fifth of the way to target A of the reaching task, and back"
    space: cartesian
    task: position
    rest_deg: [30, 30, 0, 90, 0, -5, 0]
    max_speed_m_s: 0.08
    dwell_s: 0.1
    repetitions: 1
    targets:
      - {name: A, offset_m: [0.02, 0.008, -0.008]}

  controller: |
    # Adaptive visual tracking with time delay estimation and the recursive estimator, Brahmi et al.
    # 2018 (seed 001) eqs. (10)–(27). k1 = 20, k2 = 70, k3 = 18, β = 10 are §4.1's. Two of §4.1's
    # gains are not used as printed, because on this plant they diverge (docs/results.md, "Seed 001
    # gains"; docs/experiments/adaptive-tde-seed001-gains.yaml reproduces it):
    #   k_f = 0.01 enters eq. (22) as k_f⁻¹ = 100, and its tracking term acts on a camera error
    #     75–110 ms old: γ̂ runs to its bounds. k_f ≤ 3 diverges, k_f = 10 is stable but close;
    #     k_f = 30 keeps a factor of 10 and adapts three times faster than the 100 shipped before,
    #     with less error in 9 of 10 runs, within the spread over seeds (docs/results.md, "Does the
    #     adaptation matter");
    #   k4 = 0.5 per tick in eq. (25) makes ε̂ grow without bound within 0.3 s (it is a discrete
    #     integrator of s, gain k4 per 0.5 ms, inside the delayed loop). Even k4 = 0.01 builds a slow
    #     oscillation that grows until the supervisor stops the task, so ε̂ also forgets over 0.5 s
    #     (σ-modification: ε̂ ← ρ ε̂ + k4 s, ρ = exp(−t_d/τ); adaptive/time_delay_estimation.hpp).
    # k1, k2, k3 act on task-space vectors (3 or 6 rows): control/adaptive_tde_controller.hpp explains
    # the reading of §4.1's "k3 = 18 I_{7×7}".
    # Λ (the filter of eq. 6), the TDE filter, the null-space gain and M̄'s rotor inertia are not in
    # the paper: Λ = 5 /s averages the 30 Hz camera over a few frames, the TDE low-pass at 5 Hz
    # keeps the torque above 10 Hz five times below the drive filter's (a higher cutoff buys back the
    # wrist's orientation error with torque: docs/results.md, "Joint observer"), the posture pull
    # 2 /s is slow beside the task (β = 10 /s), and M̄ holds half the catalogue rotor inertia (the
    # full value makes the delayed loop unstable).
    controller: adaptive-tde
    name: adaptive-tde
    description: adaptive Jacobian + TDE + recursive time-delay-error estimator, seed 001 (k_f, k4 retuned)
    gains:
      k1: 20
      k2: 70
      k3: 18
      beta: 10
      k4: 0.01                 # §4.1: 0.5 (see above)
      k4_forgetting_time_s: 0.5   # ε̂ forgets over 0.5 s (not in eq. 25: see above)
      k_f: [30, 30, 30, 30, 30]   # §4.1: 0.01 (see above)
      lambda: 5
      tde_cutoff_hz: 5
      null_space_gain: 2
      armature_fraction: 0.5
      tde_on_sent_torque: true   # eq. (24)'s U(t − t_d) is the torque the supervisor sent (issue 14, item 1)
    # γ̂ stays within ±30 % of the nominal upper-arm and forearm lengths and ±5 cm of the nominal
    # tool offset (a hand cuff cannot be further off than that).
    adaptation_bounds:
      length_fraction: 0.3
      tool_m: 0.05

  subject: |
    # Simulated subject s1: Subject-1 of Brahmi et al. 2018 (27 years, 177 cm, 83 kg)
    # Anthropometry: arm segments follow from height and mass (docs/model.md, "The subject's arm").
    # Passive joint properties, per exoskeleton joint (1 shoulder horizontal, 2 shoulder vertical,
    # 3 shoulder rotation, 4 elbow, 5 forearm, 6 wrist deviation, 7 wrist flexion): values of the
    # order reported for relaxed adults (elbow: Wiegner & Watts 1986; wrist and forearm: Formica,
    # Charles, Zanotto & Hogan 2012); docs/simulation.md lists them. The neutral posture is where
    # the passive spring is relaxed.
    # Optional `envelope:` (the therapist's limits for this patient, inside the robot's workspace and
    # speeds; docs/safety.md): the supervisor keeps every session inside it, and an exercise that
    # leaves it is refused before it starts, e.g.
    #   envelope:
    #     lower_deg: [0, 0, -30, 30, -45, -20, -30]
    #     upper_deg: [90, 90, 30, 115, 45, 15, 40]
    #     max_velocity_deg_s: [60, 60, 60, 60, 90, 90, 90]
    name: s1
    description: "Subject-1 of Brahmi et al. 2018 (27 years, 177 cm, 83 kg)"
    age_years: 27
    height_m: 1.77
    mass_kg: 83
    passive:
      stiffness_nm_per_rad: [2.0, 2.0, 1.0, 1.5, 0.5, 1.0, 0.8]
      damping_nms_per_rad: [0.3, 0.3, 0.1, 0.2, 0.05, 0.03, 0.03]
      neutral_deg: [45, 15, 0, 70, 0, -5, 10]

  session: |
    # The sample's session (written by record.sh from config/sim/default.yaml): the settle times
    # shortened (loop.settle_s 0.1, cartesian.settle_s 0.3) and the camera of sample-camera.yaml.

    loop:
      rate_hz: 2000          # Rahman et al. §IV, Brahmi et al. §4.1: 0.5 ms control period
      settle_s: 0.1          # simulated after the reference ends (default 1.0)
      log_rate_hz: 500       # rows per second in log.csv (metrics use every tick)
      # The joints' velocity and acceleration for every controller: an extended state observer on the
      # encoder counts, driven by the nominal model and the torque sent (adaptive/joint_observer.hpp),
      # at this bandwidth (docs/results.md, "Joint observer", measures 8 Hz against others); 0: the
      # drive's filtered difference (plant.encoder.velocity_filter_hz) and its difference per tick.
      observer_bandwidth_hz: 8

    plant:
      full_inertia: true           # products of inertia from the robot file (nominal: diagonal only)
      mass_perturbation: 0.10      # each link mass × (1 ± 10 %), inertia with it: CAD vs as built
      com_perturbation_m: 0.01     # each centre of mass moved up to ±1 cm per axis
      subject_arm: true            # the subject's own arm (nominal: an average adult male arm)
      friction:                    # harmonic drives and bearings: Coulomb with stiction, and viscous
        coulomb_nm: [1.5, 1.5, 0.8, 0.8, 0.4, 0.2, 0.2]
        viscous_nms_per_rad: [0.4, 0.4, 0.2, 0.2, 0.1, 0.05, 0.05]
      torque_saturation: true      # at the robot file's max_torque_nm
      command_delay_ticks: 1       # computed at tick k, applied from tick k+1, held (zero-order hold)
      actuator_time_constant_s: 0.0005  # current loop and motor electrical lag
      encoder:
        # Hall-sensor commutation counts on the motor side: 6 × pole pairs × gear ratio
        # (EC90 flat 12 pole pairs, ratio 120; EC45 flat 8 pole pairs, ratios 160/160/100/64/64).
        counts_per_rev: [8640, 8640, 7680, 7680, 4800, 3072, 3072]
        velocity_filter_hz: 20     # backward difference through a first-order low-pass
        zero_offset_deg: 0.3       # each encoder's zero off its link's by up to ± this (homing), seeded
      human_passive: true          # the subject's passive joint stiffness and damping
      spasticity: true             # as the subject file says (only spastic subjects have it)
      disturbance:                 # external torque noise, off by default
        enabled: false
        std_nm: [0.5, 0.5, 0.3, 0.3, 0.1, 0.05, 0.05]
        bandwidth_hz: 2
      end_stop_margin_deg: 5       # mechanical stops beyond the Table 2 workspace
      # The less friendly plant (issue 14, item 7; docs/simulation.md): encoder zero offsets (above),
      # DH twist errors, the tags on a compliant cuff, compliant drives, and the camera's latency jitter
      # and stamp noise (config/vision/). docs/experiments/friendly.sh makes the earlier, friendlier
      # plant from this file.
      dh_twist_error_deg: 0.2      # each joint axis's twist α off the drawing by up to ± this, seeded
      cuff:                        # the tags' cuff on soft tissue: a mass on a spring-damper to the hand
        enabled: true
        mass_kg: 0.15              # cuff and tag plate
        stiffness_n_per_m: 3000    # Schiebl et al. 2025: arm-cuff interfaces 2.1–4.5 N/mm
        damping_ratio: 0.3
      transmission:                # the harmonic drives: each rotor (the robot file's armature) sprung to
        enabled: true              # its link, passing nothing inside its lost motion; the encoders, the
        # drives' friction (above) and the brakes act on the rotors (docs/simulation.md).
        # K1, the catalogues' softest (low-torque) region: Harmonic Drive's size-32 gear, 6.7e4 N·m/rad,
        # scaled by size³ to the sizes the joints' ratings ask (25, 25, 17, 17, 14, 11, 11).
        stiffness_nm_per_rad: [31900, 31900, 10000, 10000, 5600, 2700, 2700]
        lost_motion_arcmin: 1      # the catalogues' lost motion at ±4 % of the rated torque
        damping_ratio: 0.05        # structural, of a rotor against its link held: our estimate

    nominal:
      diagonal_inertia: true       # Rahman et al. §IV: only Ixx, Iyy, Izz
      # Rahman et al. §IV estimated masses and inertias from the CAD model: links, not the motors'
      # rotor inertia reflected through the gears. Their SMC and CTC gains fit that link-only model
      # (docs/simulation.md, "Reflected rotor inertia"); the plant has it.
      armature: false
      # Rahman et al. §IV: "the dynamic model also includes ... adult male arm's model"; their
      # subjects averaged 177 cm and 81 kg.
      subject: {height_m: 1.77, mass_kg: 81}
      coulomb_nm: [1.0, 1.0, 0.5, 0.5, 0.3, 0.15, 0.15]   # eq. (2), about two thirds of the truth
      coulomb_smoothing_deg_s: 1.0

    supervisor:
      workspace_margin_deg: 1      # stop within 1° of a Table 2 limit (exercises keep 5° away)
      velocity_fraction: 1.0       # of each joint's max velocity in the robot file
      torque_rate_nm_s: 2000       # 1 N·m per 0.5 ms tick
      torque_trip_s: 0.05          # a command above the limit is clipped; held above it this long, stop
      torque_trip_factor: 3.0      # ... and above 3 × the limit, stop at once
      hold_damping_nms_per_rad: 2.0
      hold_s: 1.0
      tracking_error_deg: 10       # the law running, a joint this far from its reference: stop
      tracking_error_m: 0.05       # ... or, Cartesian, the hand this far from x_d (as the loop measures it)
      # Resistance (docs/safety.md, "Resistance"): |ρ| above these for 0.15 s pauses the exercise;
      # every joint below them for 1 s resumes it (crossings undone within 50 ms ignored); more than
      # 10 s of pauses in a session stops it.
      resistance_nm: [6, 10, 4, 4.4, 2, 1.5, 1.5]   # docs/experiments/resistance.sh
      resistance_sustain_s: 0.15
      resistance_resume_s: 1.0
      resistance_pause_budget_s: 10

    camera:
      mode: rendered               # rendered (images through the tag tracker), ideal (pose + noise), off
      intrinsics: kinect-v1        # config/cameras/
      bundle: hand-cuff            # config/bundles/
      simulated: datasets/samples/recipe/sample-camera.yaml  # default: simulated-kinect
      detector: default            # config/vision/ (detector:)
      # A Kinect above the hand, a little in front, looking down at it (z0 points down, so negative
      # z is above the shoulder); the image's up is the patient's forward, +x0. Placed so that over
      # the elbow and elbow-forearm exercises one cuff tag always faces it within 52° (docs/vision.md).
      position_m: [0.45, 0.25, -0.55]
      look_at_m: [0.30, 0.17, 0.40]
      image_up_m: [1.0, 0.0, 0.0]
      # Optional fault injection: loop-time windows [start, end) in s when the view is blocked, e.g.
      # blackouts_s: [[6.0, 6.5]] (camera/encoder fallback: docs/adaptive.md, "Camera loss").
      blackouts_s: []

    # What the adaptation must handle in Cartesian sessions (seed 001; issue 5), drawn per seed.
    uncertainty:
      length_fraction: 0.10        # true upper-arm and forearm lengths within ±10 % of the robot file
      tool_fraction: 0.10          # true tool (tag) offset: each component ±10 % of its length
      camera_rotation_deg: 1.5     # camera-to-base calibration error, about a random axis
      camera_translation_m: 0.005  # ... and a few millimetres
      camera_scale: 0.005          # the true focal length is 0.5 % longer than the intrinsics file says

    # Camera/encoder fusion (adaptive::CameraFusion).
    fusion:
      max_age_s: 0.25              # a measurement older than this on arrival is not used
      loss_timeout_s: 0.3          # silent this long: continue on the encoders alone ...
      encoder_only_s: 2.0          # ... for at most this long, then hold the posture

    # Cartesian sessions: settle at the start position before the path begins.
    cartesian:
      settle_s: 0.3

  bundle: |
    # Three 36h11 tags on the hand cuff, on three faces of a hexagonal sleeve around the hand's long
    # axis (x of the end-effector frame, the tool frame of the robot file), on its dorsal side (+z of
    # that frame: up when the forearm is horizontal), where a camera above and in front of the
    # patient sees them through the elbow's whole range. Two tags at different angles remove the
    # planar pose ambiguity. The faces are 60° apart (φ = −60°, 0°, +60° from +z, turning toward −y),
    # 4.5 cm from the axis (5.2 cm wide: room for a 3.5 cm tag and its white ring).
    # T_ee_tag places each tag frame (x right, y down as printed, z into the tag, i.e. toward the
    # hand's axis): position 0.045 (0, −sin φ, cos φ), rotation RotX(φ + 180°).
    # rpy_deg: roll, pitch, yaw about the fixed x, y, z axes (R = Rz Ry Rx).
    name: hand-cuff
    description: "three 3.5 cm tags on the dorsal faces of the hand cuff at φ = −60°, 0°, +60° around the hand's axis"
    family: 36h11
    tags:
      - id: 0
        size_m: 0.035
        T_ee_tag: {translation_m: [0.0, 0.0, 0.045], rpy_deg: [180, 0, 0]}
      - id: 1
        size_m: 0.035
        T_ee_tag: {translation_m: [0.0, -0.038971, 0.0225], rpy_deg: [-120, 0, 0]}
      - id: 2
        size_m: 0.035
        T_ee_tag: {translation_m: [0.0, 0.038971, 0.0225], rpy_deg: [120, 0, 0]}

  tracker: |
    # The tag tracker's settings (vision::DetectorConfig).
    detector:
      decimate: 1.5                # apriltag quad_decimate, full frame: < 6 ms, 99 % of 6 cm tags to 1.5 m
      roi_decimate: 1.0            # ... inside the region of interest (small, so full resolution)
      threads: 1
      sharpening: 0.25             # apriltag decode_sharpening
      roi_tracking: true           # search around the predicted tags first
      roi_margin: 0.5              # of the predicted tags' extent
      roi_min_margin_px: 24
      temporal_window_s: 0.5       # an older pose does not decide the planar ambiguity
      max_rotation_rate_deg_s: 360 # faster apparent hand rotation between frames is reported
      ambiguity_factor: 1.5        # a second planar solution fitting within 1.5 × best + 0.3 px
      ambiguity_slack_px: 0.3      #   competes (corner noise is ~0.05–0.2 px)
      max_reprojection_px: 3.0

  simulated_camera: |
    # The sample's simulated Kinect v1 (written by record.sh from config/vision/simulated-kinect.yaml):
    # no sensor noise and a plain background, so that its PNGs compress to a few kB (noise makes
    # each 160 kB) and the sample stays under 5 MB. Everything else is the shipped camera's.
    simulated_camera:
      distortion: true
      supersampling: 4
      white_level: 220
      black_level: 30
      background_mean: 120
      background_contrast: 0
      exposure_gain: 1.0
      exposure_offset: 0.0
      blur_sigma_px: 0.7
      noise_std: 0.0
      latency_s: 0.075             # Kinect v1 RGB: 60–90 ms from exposure to the host
      # Each frame's latency within latency_s ± this (uniform: 60–90 ms), and its stamp's error
      # (standard deviation): the less friendly plant's timing (issue 14, item 7; docs/simulation.md).
      latency_jitter_s: 0.015
      timestamp_noise_s: 0.002
      drop_probability: 0.01
      occlusion_probability: 0.0
      occlusion_max_fraction: 0.5
      ideal_position_std_m: 0.001
      ideal_rotation_std_deg: 0.2

  intrinsics: |
    # Microsoft Kinect v1 (Xbox 360) RGB camera, 640×480 at 30 Hz: typical intrinsics, of the values
    # published for the Kinect's RGB sensor by N. Burrus (Kinect calibration, 2011) and in the ROS
    # openni_camera defaults (fx ≈ fy ≈ 525 px). ROS camera_info format; frame_rate_hz is exoservo's.
    image_width: 640
    image_height: 480
    camera_name: kinect_v1_rgb
    camera_matrix:
      rows: 3
      cols: 3
      data: [529.215, 0.0, 328.943, 0.0, 525.564, 267.481, 0.0, 0.0, 1.0]
    distortion_model: plumb_bob
    distortion_coefficients:
      rows: 1
      cols: 5
      data: [0.2645, -0.8399, -0.0019922, 0.0014372, 0.9119]
    frame_rate_hz: 30

  calibration: |
    # the camera placement the loop believed (base frame), row-major 4x4
    T_base_cam: [0.0082415635321704955, -0.98367785296332577, -0.17974970993024408, 0.44635543327142951, 0.99618314148157827, 0.023697561575915165, -0.084009369734866127, 0.25194795866694714, 0.086897786268920182, -0.17837126216074553, 0.98011859873014529, -0.55281470964628021, 0, 0, 0, 1]

