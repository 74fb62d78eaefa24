commit: fbb0ce72820456314956eb0fbd62c51cca6f3b18
nominal: paper actuator table
logs:
- log: data/measured/bench_synthetic_left_leg.mcap
  sha256: a5f40705a1ea52b471ee3b673c3cc77e2d84b0784142cb7f229cb72835598eef
  synthetic: true
  truncated: false
  control_rate_hz: 500.0
  accepted_effects:
  - effect: delay
    joint: null
    params:
      d_samples: 3.0
    ci95:
      d_samples:
      - 3.0
      - 3.0
    heldout_rmse_before: 4.6988000616320535
    heldout_rmse_after: 0.9196199143304681
    drop_ci95:
    - 3.655272442647475
    - 3.891930143873914
    bic_before: 76163.1860622646
    bic_after: -27604.506806430756
    accepted: true
    diagnostic: 0.9154923162258058
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4970846698947364
      Fv_nm_s_rad: 0.0016468221591140319
    ci95:
      Fc_nm:
      - 1.4924689393626775
      - 1.5025136650631803
      Fv_nm_s_rad:
      - -0.0005651595000969058
      - 0.004002102770315147
    heldout_rmse_before: 0.9196199143304681
    heldout_rmse_after: 0.6933831370648005
    drop_ci95:
    - 0.2201296777083231
    - 0.2336294543777555
    bic_before: -27604.506806430756
    bic_after: -77268.61225203145
    accepted: true
    diagnostic: 0.6936373126412128
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.14940365736380562
    ci95:
      g:
      - 0.14897991547785225
      - 0.1499669687820259
    heldout_rmse_before: 0.6933831370648005
    heldout_rmse_after: 0.16405753787692973
    drop_ci95:
    - 0.507335385615092
    - 0.5511963339162848
    bic_before: -77268.61225203145
    bic_after: -144799.17285288547
    accepted: true
    diagnostic: 0.7997370353874118
  heldout_rmse_nm:
    nominal:
      left_hip_pitch_joint: 6.578125834119783
      left_hip_roll_joint: 6.811043029818855
      left_hip_yaw_joint: 2.753321649162328
      left_knee_joint: 5.250614604488409
      left_ankle_pitch_joint: 1.9619243490986567
      left_ankle_roll_joint: 1.952281867816001
    identified:
      left_hip_pitch_joint: 0.23751832215739077
      left_hip_roll_joint: 0.1802965745797133
      left_hip_yaw_joint: 0.11378792078888067
      left_knee_joint: 0.18680924176405367
      left_ankle_pitch_joint: 0.11140227958985635
      left_ankle_roll_joint: 0.11095762531735906
  unexplained:
    left_hip_pitch_joint:
      rmse_over_noise_floor: 1.1969689877497747
      lag1_autocorr: 0.03359653104799218
      corr_q: 0.01460669724782086
      corr_qdot: 0.001005910623993614
      corr_tau: 6.400590954107103e-05
    left_hip_roll_joint:
      rmse_over_noise_floor: 1.2371867126669567
      lag1_autocorr: 0.003929916573228608
      corr_q: 0.004416123342337342
      corr_qdot: 0.0062612553632664086
      corr_tau: 0.014967138588320562
    left_hip_yaw_joint:
      rmse_over_noise_floor: 0.7117081595828392
      lag1_autocorr: 0.01523728233401766
      corr_q: 0.005314962361538962
      corr_qdot: 0.017184925848702775
      corr_tau: 0.003743512153396305
    left_knee_joint:
      rmse_over_noise_floor: 0.7516331527126141
      lag1_autocorr: -0.012742435797423114
      corr_q: 0.009567049386935526
      corr_qdot: 0.003241777485348676
      corr_tau: 0.0071831216641961805
    left_ankle_pitch_joint:
      rmse_over_noise_floor: 0.7359842245342783
      lag1_autocorr: 0.0020199538976294123
      corr_q: 0.004420110229245115
      corr_qdot: 0.007736868630167161
      corr_tau: 0.0025483893352081805
    left_ankle_roll_joint:
      rmse_over_noise_floor: 0.9011645932111042
      lag1_autocorr: 0.007509198994475478
      corr_q: 0.004588236173569022
      corr_qdot: 0.0011706280948894313
      corr_tau: 0.005408578669785899
