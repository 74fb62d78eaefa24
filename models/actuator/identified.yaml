commit: 3933e960c6619b07461c4df3db664f99639a5f33
nominal: paper actuator table
logs:
- log: data/measured/bench_synthetic_left_leg.mcap
  sha256: 339316bc07ceb4db838e318998e7e65adb25f6feecbc01312dac92dfefa0f752
  synthetic: true
  control_rate_hz: 500.0
  gains: the log's
  truncated: false
  dropped_samples: 0
  excerpt: ''
  accepted_effects:
  - effect: delay
    joint: null
    params:
      d_samples: 3.0
    ci95:
      d_samples:
      - 3.0
      - 3.0
    heldout_rmse_before: 4.825514951987747
    heldout_rmse_after: 0.9467588073154921
    drop_ci95:
    - 3.7558451884367594
    - 3.995208148528288
    bic_before: 79397.20517725273
    bic_after: -22524.831299715494
    accepted: true
    diagnostic: 0.8922450337099677
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4974380169356725
      Fv_nm_s_rad: 0.0014565632990732901
    ci95:
      Fc_nm:
      - 1.4926291998852237
      - 1.5033999738115171
      Fv_nm_s_rad:
      - -0.0008172650481971949
      - 0.0034277303959614454
    heldout_rmse_before: 1.4985485116858492
    heldout_rmse_after: 0.23779945245337966
    drop_ci95:
    - 1.2408813888001844
    - 1.2792275176255883
    bic_before: 5609.9104893099375
    bic_after: -18338.915242341067
    accepted: true
    diagnostic: 0.4928477050424106
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.14938555102846415
    ci95:
      g:
      - 0.14883713374635363
      - 0.14986622042340872
    heldout_rmse_before: 1.660983181477734
    heldout_rmse_after: 0.1868891126088572
    drop_ci95:
    - 1.4210844974842947
    - 1.5311461390826648
    bic_before: -1876.5563121373377
    bic_after: -22502.368567233032
    accepted: true
    diagnostic: 0.16566309189550665
    why_rejected: ''
    rejected_by: ''
  - effect: armature
    joint: left_ankle_pitch_joint
    params:
      dI_kg_m2: 0.003563611574294172
    ci95:
      dI_kg_m2:
      - 0.0035344736728860206
      - 0.003582528294064447
    heldout_rmse_before: 0.5239743010314669
    heldout_rmse_after: 0.0426006074378924
    drop_ci95:
    - 0.46271380610586904
    - 0.4980707540149011
    bic_before: -23039.71265469302
    bic_after: -51365.56167458803
    accepted: true
    diagnostic: 0.008355447282428874
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 40
    notable: []
  proposed_effects:
  - joint: left_hip_roll_joint
    formula: 1 sin(10 q + 0.00)
    terms:
      sin(10 q): 1.0002860788809842
      cos(10 q): 0.0021830565807919077
    ci95:
      sin(10 q):
      - 0.9958707812503228
      - 1.0039550574485079
      cos(10 q):
      - -0.0015814389723643814
      - 0.007450423713450801
    heldout_rmse_nm:
    - 0.579770607423067
    - 0.18083168755770596
    drop_ci95:
    - 0.3844864678254986
    - 0.4123942083262112
    position_lookup:
      harmonics:
      - 10
      sin_nm:
      - 1.0002860788809842
      cos_nm:
      - 0.0021830565807919077
      spring_nm_rad: 0.0
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 6.577695728325409
        left_hip_roll_joint: 7.325047247345885
        left_hip_yaw_joint: 2.753138840202028
        left_knee_joint: 5.249089094039502
        left_ankle_pitch_joint: 1.9613862262160433
        left_ankle_roll_joint: 1.952286690494146
      dynamics:
        left_hip_pitch_joint: 1.0779798359875927
        left_hip_roll_joint: 0.8960300694097418
        left_hip_yaw_joint: 0.3853772370494305
        left_knee_joint: 0.3295946226708853
        left_ankle_pitch_joint: 0.5239743010314669
        left_ankle_roll_joint: 0.035428796421235004
    identified:
      actuator:
        left_hip_pitch_joint: 0.23779945245337966
        left_hip_roll_joint: 0.579770607423067
        left_hip_yaw_joint: 0.11384793676128765
        left_knee_joint: 0.1868891126088572
        left_ankle_pitch_joint: 0.11042483294259207
        left_ankle_roll_joint: 0.11095814833546551
      dynamics:
        left_hip_pitch_joint: 1.0779798359875927
        left_hip_roll_joint: 0.8960300694097418
        left_hip_yaw_joint: 0.3853772370494305
        left_knee_joint: 0.3295946226708853
        left_ankle_pitch_joint: 0.0426006074378924
        left_ankle_roll_joint: 0.035428796421235004
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0162288690611083
        lag1_autocorr: 0.03376227017111401
        corr_q: 0.018568878603566707
        corr_qdot: 0.0009787777306528743
        corr_tau: 0.0020309833922204745
      left_hip_roll_joint:
        rmse_over_noise_floor: 3.5286367814298276
        lag1_autocorr: 0.9161084731520754
        corr_q: 0.13103317153216149
        corr_qdot: 0.015718609774169237
        corr_tau: 0.09187976680161875
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0101132178480763
        lag1_autocorr: 0.015941030683552803
        corr_q: 0.0043221882168258535
        corr_qdot: 0.017082783999223968
        corr_tau: 0.004514251846977841
      left_knee_joint:
        rmse_over_noise_floor: 0.9901767559462369
        lag1_autocorr: -0.013236751804200635
        corr_q: 0.009180754948440806
        corr_qdot: 0.0028511258771024765
        corr_tau: 0.0076787817015688134
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 1.0025306029595247
        lag1_autocorr: 0.0024963760292148096
        corr_q: 0.0032610683626227237
        corr_qdot: 0.007395759456553635
        corr_tau: 0.00017732298471202405
      left_ankle_roll_joint:
        rmse_over_noise_floor: 1.0076632558364091
        lag1_autocorr: 0.007778776697032249
        corr_q: 0.004398083554741549
        corr_qdot: 0.0009821893702401268
        corr_tau: 0.0055927383955731245
    dynamics:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0083810302102505
        lag1_autocorr: 0.216927662228787
        corr_qacc: 0.03555968491814509
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0829338943340283
        lag1_autocorr: 0.25752302098017255
        corr_qacc: 0.018928713209055686
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.6051934203063745
        lag1_autocorr: 0.2876939520368293
        corr_qacc: 0.0053062815475175065
      left_knee_joint:
        rmse_over_noise_floor: 1.5684903291983296
        lag1_autocorr: 0.23708221379155342
        corr_qacc: 0.016806418771394376
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.8530285789642076
        lag1_autocorr: 0.6919193288061575
        corr_qacc: 0.12148994845613546
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.765558669697017
        lag1_autocorr: 0.8527999084719297
        corr_qacc: 0.05974526615708097
  replay_rmse:
    position_mrad:
      nominal: 24.19424870877879
      identified: 1.8184851919851854
      injected: 0.2017097678686604
    velocity_rad_s:
      nominal: 0.6204260561059763
      identified: 0.04469238730797969
      injected: 0.020001455163602386
- log: data/measured/tracking_synthetic_walk.mcap
  sha256: 6b14917938446c9fa450bdb8f3f67d1465d0e46df599059e42094acac43f00ad
  synthetic: true
  control_rate_hz: 50.0
  gains: the log's
  truncated: false
  dropped_samples: 0
  excerpt: ''
  accepted_effects:
  - effect: encoder_bias
    joint: left_hip_roll_joint
    params:
      b_rad: 0.007987245818020551
    ci95:
      b_rad:
      - 0.007181306986369206
      - 0.008540169010412713
    heldout_rmse_before: 0.9755184647461573
    heldout_rmse_after: 0.2937600466179516
    drop_ci95:
    - 0.6503022449373336
    - 0.7098624867885482
    bic_before: -77.56593888611353
    bic_after: -553.2689077244208
    accepted: true
    diagnostic: 0.10279774099053618
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15091883643382895
    ci95:
      g:
      - 0.14966311987295167
      - 0.15255197457921962
    heldout_rmse_before: 1.3574355554034858
    heldout_rmse_after: 0.22930954640546525
    drop_ci95:
    - 0.813447394946092
    - 1.5144889495942027
    bic_before: 292.365352461024
    bic_after: -793.0718224892076
    accepted: true
    diagnostic: 0.6023514829722085
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4893635542138721
      Fv_nm_s_rad: -0.003622088626630664
    ci95:
      Fc_nm:
      - 1.4278347474729363
      - 1.531547328861445
      Fv_nm_s_rad:
      - -0.019358172914444454
      - 0.030630072480411386
    heldout_rmse_before: 1.1303445907611225
    heldout_rmse_after: 0.8121145242282907
    drop_ci95:
    - 0.05912694697813085
    - 0.6280852797364641
    bic_before: 147.60308612156794
    bic_after: -353.09875571029227
    accepted: true
    diagnostic: 0.29487986392641274
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 64
      BIC: 2
      drop interval: 2
    notable:
    - effect: backlash
      joint: left_hip_roll_joint
      params:
        b_rad: 0.002
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
    - effect: friction
      joint: right_hip_pitch_joint
      params:
        Fc_nm: -0.018104714393457157
        Fv_nm_s_rad: 0.003733146110842966
      test: BIC
      why: the BIC does not improve
    - effect: backlash
      joint: left_hip_roll_joint
      params:
        b_rad: 0.002
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
    - effect: friction
      joint: right_hip_pitch_joint
      params:
        Fc_nm: -0.018104714393457157
        Fv_nm_s_rad: 0.003733146110842966
      test: BIC
      why: the BIC does not improve
  proposed_effects:
  - joint: left_hip_roll_joint
    formula: 0.286 sin(30 q - 2.71)
    terms:
      sin(30 q): -0.25988152656903724
      cos(30 q): -0.11863805795746235
    ci95:
      sin(30 q):
      - -0.28236670500049127
      - -0.2162757455663544
      cos(30 q):
      - -0.1509852077263334
      - -0.07821466478146627
    heldout_rmse_nm:
    - 0.2937600466179516
    - 0.22619343040587472
    drop_ci95:
    - 0.031111201121128706
    - 0.1013348209803598
    position_lookup:
      harmonics:
      - 30
      sin_nm:
      - -0.25988152656903724
      cos_nm:
      - -0.11863805795746235
      spring_nm_rad: 0.0
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1303445907611225
        left_hip_roll_joint: 0.9755184647461573
        left_hip_yaw_joint: 0.12727560089127357
        left_knee_joint: 1.3574355554034858
        left_ankle_pitch_joint: 0.122591100701169
        left_ankle_roll_joint: 0.12743043510210747
        right_hip_pitch_joint: 0.2047224983595419
        right_hip_roll_joint: 0.2068637292691705
        right_hip_yaw_joint: 0.14073066953993812
        right_knee_joint: 0.227766487365826
        right_ankle_pitch_joint: 0.12033842384611083
        right_ankle_roll_joint: 0.11848565621883238
    identified:
      actuator:
        left_hip_pitch_joint: 0.8121145242282907
        left_hip_roll_joint: 0.2937600466179516
        left_hip_yaw_joint: 0.12727560089127357
        left_knee_joint: 0.22930954640546525
        left_ankle_pitch_joint: 0.122591100701169
        left_ankle_roll_joint: 0.12743043510210747
        right_hip_pitch_joint: 0.2047224983595419
        right_hip_roll_joint: 0.2068637292691705
        right_hip_yaw_joint: 0.14073066953993812
        right_knee_joint: 0.227766487365826
        right_ankle_pitch_joint: 0.12033842384611083
        right_ankle_roll_joint: 0.11848565621883238
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.2851508420179143
        lag1_autocorr: 0.35705467286779935
        corr_q: 0.08550109883653642
        corr_qdot: 0.03480476582008424
        corr_tau: 0.019668472231675612
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.4212216171521055
        lag1_autocorr: 0.4765134487654153
        corr_q: 0.5988507543730331
        corr_qdot: 0.03937140957137696
        corr_tau: 0.3006225089986646
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0065444044319851
        lag1_autocorr: -0.017602759122685628
        corr_q: 0.016903894961383014
        corr_qdot: 0.033170511648544995
        corr_tau: 0.08184336940137305
      left_knee_joint:
        rmse_over_noise_floor: 0.9510020783229698
        lag1_autocorr: -0.04820903801745608
        corr_q: 0.047609424382949
        corr_qdot: 0.08816296768548808
        corr_tau: 0.02330116413671568
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9869137380807792
        lag1_autocorr: -0.038240700327142205
        corr_q: 0.04812274806641361
        corr_qdot: 0.030249797956788244
        corr_tau: 0.09243828749952092
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9717912038544612
        lag1_autocorr: -0.0661065022386395
        corr_q: 0.06449569991568366
        corr_qdot: 0.007647637203952501
        corr_tau: 0.024153323699647625
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9683336874525648
        lag1_autocorr: -0.05995430952617836
        corr_q: 0.06241931385979949
        corr_qdot: 0.04752615009436305
        corr_tau: 0.01749868903178882
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.973595504296138
        lag1_autocorr: -0.026310013456658
        corr_q: 0.052859934938684745
        corr_qdot: 0.06262818180846648
        corr_tau: 0.04598017891460548
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9672103552769808
        lag1_autocorr: -0.07369774083859097
        corr_q: 0.024367861765188507
        corr_qdot: 0.05518236096882357
        corr_tau: 0.058028606265688294
      right_knee_joint:
        rmse_over_noise_floor: 1.0138950853839028
        lag1_autocorr: -0.006981735179314498
        corr_q: 0.05237855486571684
        corr_qdot: 0.04374143436070335
        corr_tau: 0.03717315916819702
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9826636910516197
        lag1_autocorr: -0.025835593469272524
        corr_q: 0.023718504887714313
        corr_qdot: 0.05915684322182338
        corr_tau: 0.03766914107562846
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9491726559269248
        lag1_autocorr: -0.0718778129083855
        corr_q: 0.019160345903133296
        corr_qdot: 0.09817457499581392
        corr_tau: 0.041817874771208324
  replay_rmse:
    position_mrad:
      nominal: 8.348885500634015
      identified: 7.067548253289359
      injected: 7.55193957717289
    velocity_rad_s:
      nominal: 0.39632563646405994
      identified: 0.3956758860195116
      injected: 0.401994521690656
