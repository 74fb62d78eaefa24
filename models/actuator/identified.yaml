commit: 659f4bc5037930ccb2fe849fe74c380196f0848a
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
    diagnostic: 0.8922450337099675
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
    diagnostic: 0.49284770504241004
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
    diagnostic: 0.16566309189550643
    why_rejected: ''
    rejected_by: ''
  - effect: armature
    joint: left_ankle_pitch_joint
    params:
      dI_kg_m2: 0.003563611574294169
    ci95:
      dI_kg_m2:
      - 0.0035344736728860184
      - 0.0035825282940644444
    heldout_rmse_before: 0.5239743010314679
    heldout_rmse_after: 0.04260060743789242
    drop_ci95:
    - 0.46271380610586993
    - 0.49807075401490225
    bic_before: -23039.712654692998
    bic_after: -51365.56167458798
    accepted: true
    diagnostic: 0.008355447282428763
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
        left_hip_pitch_joint: 1.0779798359875947
        left_hip_roll_joint: 0.8960300694097485
        left_hip_yaw_joint: 0.38537723704943455
        left_knee_joint: 0.3295946226708851
        left_ankle_pitch_joint: 0.5239743010314679
        left_ankle_roll_joint: 0.03542879642123526
    identified:
      actuator:
        left_hip_pitch_joint: 0.23779945245337966
        left_hip_roll_joint: 0.579770607423067
        left_hip_yaw_joint: 0.11384793676128765
        left_knee_joint: 0.1868891126088572
        left_ankle_pitch_joint: 0.11042483294259207
        left_ankle_roll_joint: 0.11095814833546551
      dynamics:
        left_hip_pitch_joint: 1.0779798359875947
        left_hip_roll_joint: 0.8960300694097485
        left_hip_yaw_joint: 0.38537723704943455
        left_knee_joint: 0.3295946226708851
        left_ankle_pitch_joint: 0.04260060743789242
        left_ankle_roll_joint: 0.03542879642123526
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0162288690611083
        lag1_autocorr: 0.03376227017111399
        corr_q: 0.01856887860356671
        corr_qdot: 0.0009787777306528686
        corr_tau: 0.002030983392220471
      left_hip_roll_joint:
        rmse_over_noise_floor: 3.5286367814298276
        lag1_autocorr: 0.9161084731520752
        corr_q: 0.13103317153216162
        corr_qdot: 0.015718609774169234
        corr_tau: 0.09187976680161879
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0101132178480763
        lag1_autocorr: 0.015941030683552813
        corr_q: 0.0043221882168258535
        corr_qdot: 0.01708278399922396
        corr_tau: 0.004514251846977841
      left_knee_joint:
        rmse_over_noise_floor: 0.9901767559462369
        lag1_autocorr: -0.013236751804200633
        corr_q: 0.009180754948440801
        corr_qdot: 0.002851125877102485
        corr_tau: 0.007678781701568815
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 1.0025306029595247
        lag1_autocorr: 0.0024963760292148174
        corr_q: 0.0032610683626227276
        corr_qdot: 0.007395759456553636
        corr_tau: 0.00017732298471202974
      left_ankle_roll_joint:
        rmse_over_noise_floor: 1.0076632558364091
        lag1_autocorr: 0.0077787766970322456
        corr_q: 0.004398083554741545
        corr_qdot: 0.0009821893702401392
        corr_tau: 0.0055927383955731175
    dynamics:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0083810302102507
        lag1_autocorr: 0.2169276622287981
        corr_qacc: 0.035559684918148156
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0829338943340312
        lag1_autocorr: 0.25752302098018187
        corr_qacc: 0.018928713209054607
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.6051934203063827
        lag1_autocorr: 0.2876939520368395
        corr_qacc: 0.00530628154753098
      left_knee_joint:
        rmse_over_noise_floor: 1.56849032919833
        lag1_autocorr: 0.23708221379157074
        corr_qacc: 0.016806418771393574
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.8530285789642075
        lag1_autocorr: 0.6919193288061577
        corr_qacc: 0.12148994845614211
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.7655586696970194
        lag1_autocorr: 0.8527999084719291
        corr_qacc: 0.05974526615707893
  replay_rmse:
    position_mrad:
      nominal: 24.19424870877879
      identified: 1.818485191985183
      injected: 0.2017097678686604
    velocity_rad_s:
      nominal: 0.6204260561059763
      identified: 0.04469238730797971
      injected: 0.020001455163602386
- log: data/measured/tracking_synthetic_walk.mcap
  sha256: cdaf6e0f5cc51b1005b7306c7160700f55f954293ba5df108871b2dbbef48f22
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
      b_rad: 0.00759126469999034
    ci95:
      b_rad:
      - 0.006824010703075876
      - 0.008117558976871088
    heldout_rmse_before: 0.9675654782114894
    heldout_rmse_after: 0.32040795176514403
    drop_ci95:
    - 0.6114238096585499
    - 0.6788984817426115
    bic_before: -99.38958127673516
    bic_after: -557.7936711851388
    accepted: true
    diagnostic: 0.09327728032308302
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15065169191578484
    ci95:
      g:
      - 0.14959752996483583
      - 0.15263619100823533
    heldout_rmse_before: 1.4152414105981395
    heldout_rmse_after: 0.22728149251256147
    drop_ci95:
    - 0.8641456427684558
    - 1.611433488247069
    bic_before: 295.0104921043849
    bic_after: -792.2395389105358
    accepted: true
    diagnostic: 0.6053242548189232
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.496360759642381
      Fv_nm_s_rad: -0.0067594571370756164
    ci95:
      Fc_nm:
      - 1.4393842866874431
      - 1.5356363333980363
      Fv_nm_s_rad:
      - -0.0227173539017139
      - 0.019476618161945174
    heldout_rmse_before: 1.1147800461541697
    heldout_rmse_after: 0.8392476014883545
    drop_ci95:
    - 0.005886601836347717
    - 0.5751678236207017
    bic_before: 147.33923621993475
    bic_after: -361.3249975267148
    accepted: true
    diagnostic: 0.29409265269211093
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 63
      BIC: 3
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
        Fc_nm: -0.02738322482774485
        Fv_nm_s_rad: 0.007258141602537268
      test: BIC
      why: the BIC does not improve
    - effect: backlash
      joint: left_hip_roll_joint
      params:
        b_rad: 0.002
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
    - effect: encoder_bias
      joint: left_hip_pitch_joint
      params:
        b_rad: 0.0002803964595828396
      test: BIC
      why: the BIC does not improve
    - effect: friction
      joint: right_hip_pitch_joint
      params:
        Fc_nm: -0.02738322482774485
        Fv_nm_s_rad: 0.007258141602537268
      test: BIC
      why: the BIC does not improve
  proposed_effects:
  - joint: left_hip_roll_joint
    formula: 0.31 sin(27 q - 2.31) + 0.0238 sign(qdot)
    terms:
      sin(27 q): -0.20800200478342315
      cos(27 q): -0.2300272973743515
      sign(qdot): 0.023777106772119912
    ci95:
      sin(27 q):
      - -0.2244288228273728
      - -0.18116297067578627
      cos(27 q):
      - -0.2638067781988969
      - -0.19310337807421712
      sign(qdot):
      - -0.0016017371689386792
      - 0.052034140151576855
    heldout_rmse_nm:
    - 0.32040795176514403
    - 0.22328826072248334
    drop_ci95:
    - 0.053717538651356166
    - 0.13309955728624348
    position_lookup: null
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1147800461541697
        left_hip_roll_joint: 0.9675654782114894
        left_hip_yaw_joint: 0.12721112161158554
        left_knee_joint: 1.4152414105981395
        left_ankle_pitch_joint: 0.12222178062492169
        left_ankle_roll_joint: 0.12685494498371286
        right_hip_pitch_joint: 0.20478500235377836
        right_hip_roll_joint: 0.2068637570292415
        right_hip_yaw_joint: 0.14058376176252313
        right_knee_joint: 0.22751475909415528
        right_ankle_pitch_joint: 0.1196081236906631
        right_ankle_roll_joint: 0.11877417957617481
    identified:
      actuator:
        left_hip_pitch_joint: 0.8392476014883545
        left_hip_roll_joint: 0.32040795176514403
        left_hip_yaw_joint: 0.12721112161158554
        left_knee_joint: 0.22728149251256147
        left_ankle_pitch_joint: 0.12222178062492169
        left_ankle_roll_joint: 0.12685494498371286
        right_hip_pitch_joint: 0.20478500235377836
        right_hip_roll_joint: 0.2068637570292415
        right_hip_yaw_joint: 0.14058376176252313
        right_knee_joint: 0.22751475909415528
        right_ankle_pitch_joint: 0.1196081236906631
        right_ankle_roll_joint: 0.11877417957617481
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.3756586301439147
        lag1_autocorr: 0.4061464918287293
        corr_q: 0.05332309439325626
        corr_qdot: 0.040795230892237154
        corr_tau: 0.008438986285107107
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.443691539257401
        lag1_autocorr: 0.4895453604186905
        corr_q: 0.6160452803823316
        corr_qdot: 0.043174368332962725
        corr_tau: 0.3312129152812923
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0026270183411654
        lag1_autocorr: -0.025078398392733677
        corr_q: 0.023293867083756144
        corr_qdot: 0.04386669019220078
        corr_tau: 0.09120960111527264
      left_knee_joint:
        rmse_over_noise_floor: 0.9576648382587665
        lag1_autocorr: -0.036587645757740345
        corr_q: 0.04706950310569703
        corr_qdot: 0.09079314460641069
        corr_tau: 0.024321342071254706
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9858300130082477
        lag1_autocorr: -0.04017108508180107
        corr_q: 0.0534284193956325
        corr_qdot: 0.024156308189852232
        corr_tau: 0.0901221883338912
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9709417913865975
        lag1_autocorr: -0.06652864044279956
        corr_q: 0.07672234281839621
        corr_qdot: 0.032047011747266395
        corr_tau: 0.040410536590030154
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9707604290771135
        lag1_autocorr: -0.056577849771198355
        corr_q: 0.06943484058975549
        corr_qdot: 0.049041599986709636
        corr_tau: 0.017435070871064443
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.971063096032887
        lag1_autocorr: -0.02938842550328023
        corr_q: 0.04864735096919898
        corr_qdot: 0.0487238387178717
        corr_tau: 0.032475080087280124
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9659391836665276
        lag1_autocorr: -0.07413854989270616
        corr_q: 0.021801366465633857
        corr_qdot: 0.05061724819490035
        corr_tau: 0.054909602065775075
      right_knee_joint:
        rmse_over_noise_floor: 1.0134018937071712
        lag1_autocorr: -0.0053734589275717245
        corr_q: 0.044045670003583934
        corr_qdot: 0.030638760605698208
        corr_tau: 0.026742768012333114
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9778234917686792
        lag1_autocorr: -0.032443586151950685
        corr_q: 0.03576401793774097
        corr_qdot: 0.010891284374527369
        corr_tau: 0.0033949639463925554
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.951458631860763
        lag1_autocorr: -0.06664147593009136
        corr_q: 0.04085237598032356
        corr_qdot: 0.06561091731953334
        corr_tau: 0.042246198028798275
  replay_rmse:
    position_mrad:
      nominal: 8.664063649092876
      identified: 8.102175533887435
      injected: 8.061109735684756
    velocity_rad_s:
      nominal: 0.40842651695308424
      identified: 0.3896873276048782
      injected: 0.3964960961937157
