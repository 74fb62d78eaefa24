code: 04ed7fceef26244d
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
  sha256: 18ac797af0bffc394af1b3630d78fe5283f09609f3eae952625d4317523bc33c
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
      b_rad: 0.006531863780992634
    ci95:
      b_rad:
      - 0.005617523899409933
      - 0.007279204367557608
    heldout_rmse_before: 0.936217446780892
    heldout_rmse_after: 0.36682648888482966
    drop_ci95:
    - 0.5445781281589732
    - 0.592565233555771
    bic_before: -143.39742752056827
    bic_after: -480.50741237254465
    accepted: true
    diagnostic: 0.06477186237848287
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15070112151191237
    ci95:
      g:
      - 0.14955525597802502
      - 0.15250996710169656
    heldout_rmse_before: 1.381889416564699
    heldout_rmse_after: 0.2295943396953743
    drop_ci95:
    - 0.8288956914068852
    - 1.5363507033204167
    bic_before: 330.98999600088416
    bic_after: -781.0368438671865
    accepted: true
    diagnostic: 0.6389796194455195
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.5144122167036527
      Fv_nm_s_rad: -0.014112027134095081
    ci95:
      Fc_nm:
      - 1.4682045843302305
      - 1.5494971670444484
      Fv_nm_s_rad:
      - -0.03309378458549935
      - 0.014689809947964413
    heldout_rmse_before: 1.1562027825385213
    heldout_rmse_after: 0.8182518685110733
    drop_ci95:
    - 0.04043524590868813
    - 0.6595285899757336
    bic_before: 143.61746043021677
    bic_after: -276.5711900600682
    accepted: true
    diagnostic: 0.24791177711823942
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
        b_rad: 0.0025
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
    - effect: friction
      joint: right_ankle_pitch_joint
      params:
        Fc_nm: -0.01435036436141762
        Fv_nm_s_rad: 0.005296760741842343
      test: BIC
      why: the BIC does not improve
    - effect: backlash
      joint: left_hip_roll_joint
      params:
        b_rad: 0.0025
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
    - effect: friction
      joint: right_ankle_pitch_joint
      params:
        Fc_nm: -0.01435036436141762
        Fv_nm_s_rad: 0.005296760741842343
      test: BIC
      why: the BIC does not improve
  proposed_effects: []
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1562027825385213
        left_hip_roll_joint: 0.936217446780892
        left_hip_yaw_joint: 0.12734425350642173
        left_knee_joint: 1.381889416564699
        left_ankle_pitch_joint: 0.12172941505149763
        left_ankle_roll_joint: 0.12807122316495023
        right_hip_pitch_joint: 0.20442454411990865
        right_hip_roll_joint: 0.20577904431187777
        right_hip_yaw_joint: 0.13882385427663083
        right_knee_joint: 0.2315069661415035
        right_ankle_pitch_joint: 0.11985530659598335
        right_ankle_roll_joint: 0.1187068131610699
    identified:
      actuator:
        left_hip_pitch_joint: 0.8182518685110733
        left_hip_roll_joint: 0.36682648888482966
        left_hip_yaw_joint: 0.12734425350642173
        left_knee_joint: 0.2295943396953743
        left_ankle_pitch_joint: 0.12172941505149763
        left_ankle_roll_joint: 0.12807122316495023
        right_hip_pitch_joint: 0.20442454411990865
        right_hip_roll_joint: 0.20577904431187777
        right_hip_yaw_joint: 0.13882385427663083
        right_knee_joint: 0.2315069661415035
        right_ankle_pitch_joint: 0.11985530659598335
        right_ankle_roll_joint: 0.1187068131610699
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.4229823904982744
        lag1_autocorr: 0.43689842247453536
        corr_q: 0.05116488207299932
        corr_qdot: 0.03738505549791877
        corr_tau: 0.09736045176125926
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.692377678923298
        lag1_autocorr: 0.6153827249197863
        corr_q: 0.7465980876156264
        corr_qdot: 0.04481016794613584
        corr_tau: 0.43001017520453766
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0145733453108152
        lag1_autocorr: -0.010656989405092172
        corr_q: 0.004570808053124909
        corr_qdot: 0.020683053508957935
        corr_tau: 0.10903237049159212
      left_knee_joint:
        rmse_over_noise_floor: 0.9436820288642848
        lag1_autocorr: -0.057117512815276376
        corr_q: 0.03703067972524263
        corr_qdot: 0.08613022694808681
        corr_tau: 0.03079469312166953
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9899730972150804
        lag1_autocorr: -0.034893523781448235
        corr_q: 0.059718336938494196
        corr_qdot: 0.07490964051430105
        corr_tau: 0.09736327306537496
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9684007275846134
        lag1_autocorr: -0.07104932363687977
        corr_q: 0.027960824650991912
        corr_qdot: 0.03782814377959586
        corr_tau: 0.03800888837870241
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9807788044740592
        lag1_autocorr: -0.04181238368262465
        corr_q: 0.05250558616249447
        corr_qdot: 0.04620233085945077
        corr_tau: 0.02288491746009748
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9677466255580224
        lag1_autocorr: -0.03268374430109119
        corr_q: 0.03602589139119854
        corr_qdot: 0.025009698972581058
        corr_tau: 0.06043551931879386
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9716749453590224
        lag1_autocorr: -0.06686447515371007
        corr_q: 0.026070370372717568
        corr_qdot: 0.033313553409331544
        corr_tau: 0.08649450556371159
      right_knee_joint:
        rmse_over_noise_floor: 1.015650054088045
        lag1_autocorr: -0.002198354932461562
        corr_q: 0.042877346468195285
        corr_qdot: 0.033109796808751354
        corr_tau: 0.04894454009081386
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9843331459801052
        lag1_autocorr: -0.021146381836601655
        corr_q: 0.05066870605612955
        corr_qdot: 0.019199592703214696
        corr_tau: 0.0348703777896364
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9509639389530263
        lag1_autocorr: -0.0702617749062085
        corr_q: 0.05316160948330357
        corr_qdot: 0.0010422263670428955
        corr_tau: 0.024614543181452554
  replay_rmse:
    position_mrad:
      nominal: 8.205271212622671
      identified: 7.422313490401757
      injected: 7.356930976061977
    velocity_rad_s:
      nominal: 0.34222204910973353
      identified: 0.32341938292390066
      injected: 0.3293149691999706
