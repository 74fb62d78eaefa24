commit: 08355616d4555e88875425fcf23ed052a166e134
nominal: paper actuator table
logs:
- log: data/measured/bench_synthetic_left_leg.mcap
  sha256: 996a0fcfa91ace8f979b46bf8ade9e4178d74c0c41ab974ae07d2d43846c2895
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
  sha256: f7f122079a3e89e36aa0a4fd4ea9253c430f0ce34800c8df4ce4c3f420673426
  synthetic: true
  control_rate_hz: 50.0
  gains: the log's
  truncated: false
  dropped_samples: 0
  excerpt: ''
  accepted_effects:
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15187081780073217
    ci95:
      g:
      - 0.15021419058726818
      - 0.15313398882901677
    heldout_rmse_before: 1.267042545887985
    heldout_rmse_after: 0.2313780400970464
    drop_ci95:
    - 0.7583814169867371
    - 1.262771917183096
    bic_before: 351.5537618891346
    bic_after: -760.1431435308223
    accepted: true
    diagnostic: 0.6030812600415976
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.5111281897333542
      Fv_nm_s_rad: -0.012376381996854792
    ci95:
      Fc_nm:
      - 1.4384044245476475
      - 1.5817000270905623
      Fv_nm_s_rad:
      - -0.05481245279397672
      - 0.027031814587067344
    heldout_rmse_before: 1.155075819065714
    heldout_rmse_after: 0.7735256633163247
    drop_ci95:
    - 0.13838180827232552
    - 0.6465977142704361
    bic_before: 172.87548836250508
    bic_after: -432.709126014788
    accepted: true
    diagnostic: 0.2689429680248452
    why_rejected: ''
    rejected_by: ''
  rounds: 2
  cap_hit: false
  rejected:
    by_test:
      practical drop: 64
      BIC: 2
      out-of-library: 2
    notable:
    - effect: encoder_bias
      joint: left_hip_roll_joint
      params:
        b_rad: 0.00547088847017297
      test: out-of-library
      why: fitted beside sin/cos(16 q), sin/cos(1 q) (out of the library) it keeps
        -6594 % of its size
    - effect: torque_gain
      joint: left_hip_roll_joint
      params:
        g: 0.006353409010691211
      test: BIC
      why: the BIC does not improve
    - effect: encoder_bias
      joint: left_hip_roll_joint
      params:
        b_rad: 0.00547088847017297
      test: out-of-library
      why: fitted beside sin/cos(16 q), sin/cos(1 q) (out of the library) it keeps
        -6594 % of its size
    - effect: torque_gain
      joint: left_hip_roll_joint
      params:
        g: 0.006353409010691211
      test: BIC
      why: the BIC does not improve
  proposed_effects:
  - joint: left_hip_pitch_joint
    formula: 0.362 sign(qdot) - 0.225 qdot + 0.0822 sin(28 q - 1.60) + 0.0883 sin(11
      q + 0.05)
    terms:
      sign(qdot): 0.3616193553398305
      qdot: -0.22535175944023533
      sin(28 q): -0.0022029669047714143
      cos(28 q): -0.082187857589123
      sin(11 q): 0.08819725285543227
      cos(11 q): 0.004186192897986114
    ci95:
      sign(qdot):
      - 0.2648208205397736
      - 0.4330856631946296
      qdot:
      - -0.2827458688490163
      - -0.16020746619731613
      sin(28 q):
      - -0.04348988702667376
      - 0.0458427770905865
      cos(28 q):
      - -0.13184555004954335
      - -0.030595148113033228
      sin(11 q):
      - 0.03677411850966663
      - 0.13714620894973079
      cos(11 q):
      - -0.043652480257647654
      - 0.060838972153014675
    heldout_rmse_nm:
    - 0.7735256633163247
    - 0.6015610052237971
    drop_ci95:
    - 0.12255292023786905
    - 0.2062923951798293
  - joint: left_hip_roll_joint
    formula: 1.03 sin(10 q - 0.01)
    terms:
      sin(10 q): 1.033892670176922
      cos(10 q): -0.007700531122046793
    ci95:
      sin(10 q):
      - 0.9994878868413445
      - 1.0639888313026151
      cos(10 q):
      - -0.026990371041815564
      - 0.012272214456411029
    heldout_rmse_nm:
    - 0.8224475559570322
    - 0.22383775788643875
    drop_ci95:
    - 0.5212683166450242
    - 0.6755600277833366
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.155075819065714
        left_hip_roll_joint: 0.8224475559570322
        left_hip_yaw_joint: 0.12458763426904809
        left_knee_joint: 1.267042545887985
        left_ankle_pitch_joint: 0.12661018553150064
        left_ankle_roll_joint: 0.12985411372681663
        right_hip_pitch_joint: 0.2206944317360516
        right_hip_roll_joint: 0.20741974437916263
        right_hip_yaw_joint: 0.140366223751676
        right_knee_joint: 0.24754211259209305
        right_ankle_pitch_joint: 0.12238041381485505
        right_ankle_roll_joint: 0.11838290196248248
    identified:
      actuator:
        left_hip_pitch_joint: 0.7735256633163247
        left_hip_roll_joint: 0.8224475559570322
        left_hip_yaw_joint: 0.12458763426904809
        left_knee_joint: 0.2313780400970464
        left_ankle_pitch_joint: 0.12661018553150064
        left_ankle_roll_joint: 0.12985411372681663
        right_hip_pitch_joint: 0.2206944317360516
        right_hip_roll_joint: 0.20741974437916263
        right_hip_yaw_joint: 0.140366223751676
        right_knee_joint: 0.24754211259209305
        right_ankle_pitch_joint: 0.12238041381485505
        right_ankle_roll_joint: 0.11838290196248248
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.1447924416029558
        lag1_autocorr: 0.2387431862759033
        corr_q: 0.1129735912179967
        corr_qdot: 0.031187054080490915
        corr_tau: 0.02518814735862579
      left_hip_roll_joint:
        rmse_over_noise_floor: 3.490252628552334
        lag1_autocorr: 0.7488818104867397
        corr_q: 0.31730706052795987
        corr_qdot: 0.048621340070673966
        corr_tau: 0.19341243240536118
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0052406671346918
        lag1_autocorr: -0.019539639404672206
        corr_q: 0.03433242984473298
        corr_qdot: 0.025360424627412288
        corr_tau: 0.013398662341794093
      left_knee_joint:
        rmse_over_noise_floor: 0.9546247610719838
        lag1_autocorr: -0.05026780970108156
        corr_q: 0.05293728399392402
        corr_qdot: 0.12060520455636072
        corr_tau: 0.007808789588740859
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9848600840417996
        lag1_autocorr: -0.0413482920964158
        corr_q: 0.017574855245565808
        corr_qdot: 0.001042515981635733
        corr_tau: 0.04304546484761209
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9709339860336099
        lag1_autocorr: -0.06865321192687059
        corr_q: 0.10712742677503395
        corr_qdot: 0.09365986960766982
        corr_tau: 0.02946945110891476
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9580459268651595
        lag1_autocorr: -0.0781107048340307
        corr_q: 0.03335048499666169
        corr_qdot: 0.07226250263143935
        corr_tau: 0.0027374049186902403
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9648361529751205
        lag1_autocorr: -0.037258374534277924
        corr_q: 0.07299615083805469
        corr_qdot: 0.00944885739181571
        corr_tau: 0.005107426618169813
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9646165765676102
        lag1_autocorr: -0.0754595863973083
        corr_q: 0.02214826440002919
        corr_qdot: 0.08588415297177927
        corr_tau: 0.04520896462508439
      right_knee_joint:
        rmse_over_noise_floor: 1.0226821906228147
        lag1_autocorr: 0.002094881970315871
        corr_q: 0.07039095269866592
        corr_qdot: 0.04513834359536561
        corr_tau: 0.007795503611421098
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9819053630308673
        lag1_autocorr: -0.028092591973370554
        corr_q: 0.007445485809631652
        corr_qdot: 0.04070480773941073
        corr_tau: 0.03366296126224564
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9442369595916262
        lag1_autocorr: -0.07899825301411365
        corr_q: 0.052966372536381916
        corr_qdot: 0.049985001977800536
        corr_tau: 0.09875743409574753
  replay_rmse:
    position_mrad:
      nominal: 7.901387975548063
      identified: 7.0427564017607
      injected: 6.963096744557054
    velocity_rad_s:
      nominal: 0.2917668085502156
      identified: 0.27263536108815684
      injected: 0.2735499233931438
