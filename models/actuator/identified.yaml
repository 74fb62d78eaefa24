commit: ae8fe0213cd11b5d6d0b1495a36a23e937b21309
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
  sha256: 538a1c13b04b3d63c6054e1145006d7003a3c0fc915bdf9f5e860810e8024b9c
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
      b_rad: 0.0075912697374835745
    ci95:
      b_rad:
      - 0.006824016913265221
      - 0.008117564911594
    heldout_rmse_before: 0.9675652868491608
    heldout_rmse_after: 0.3204077226841218
    drop_ci95:
    - 0.6114234582956103
    - 0.6788987484320309
    bic_before: -99.38933201579854
    bic_after: -557.793842830555
    accepted: true
    diagnostic: 0.09327735270515425
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.1506516906806513
    ci95:
      g:
      - 0.14959752648374486
      - 0.15263620058635152
    heldout_rmse_before: 1.4152417116412017
    heldout_rmse_after: 0.22728156622591653
    drop_ci95:
    - 0.8641460809985518
    - 1.6114335350699753
    bic_before: 295.0106611105861
    bic_after: -792.2393909142916
    accepted: true
    diagnostic: 0.6053243910823718
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4963608746739945
      Fv_nm_s_rad: -0.006759512791228414
    ci95:
      Fc_nm:
      - 1.43938453837778
      - 1.5356363358308383
      Fv_nm_s_rad:
      - -0.022717370926579664
      - 0.019476704456918147
    heldout_rmse_before: 1.1147799581097835
    heldout_rmse_after: 0.8392476637825852
    drop_ci95:
    - 0.005886078679403243
    - 0.5751677745423207
    bic_before: 147.3392796189597
    bic_after: -361.3247637812989
    accepted: true
    diagnostic: 0.2940925358200881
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
        Fc_nm: -0.0273832477344638
        Fv_nm_s_rad: 0.007258154237596893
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
        b_rad: 0.00028039549605571274
      test: BIC
      why: the BIC does not improve
    - effect: friction
      joint: right_hip_pitch_joint
      params:
        Fc_nm: -0.0273832477344638
        Fv_nm_s_rad: 0.007258154237596893
      test: BIC
      why: the BIC does not improve
  proposed_effects:
  - joint: left_hip_roll_joint
    formula: 0.31 sin(27 q - 2.31) + 0.0238 sign(qdot)
    terms:
      sin(27 q): -0.20800234837737877
      cos(27 q): -0.23002674729708367
      sign(qdot): 0.023776984966558664
    ci95:
      sin(27 q):
      - -0.2244290739205956
      - -0.1811632974830953
      cos(27 q):
      - -0.2638060731322962
      - -0.1931030577692848
      sign(qdot):
      - -0.0016018111459675725
      - 0.05203435729719836
    heldout_rmse_nm:
    - 0.3204077226841218
    - 0.22328836062602841
    drop_ci95:
    - 0.05371743698885473
    - 0.13309922077012115
    position_lookup: null
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1147799581097835
        left_hip_roll_joint: 0.9675652868491608
        left_hip_yaw_joint: 0.12721111515753541
        left_knee_joint: 1.4152417116412017
        left_ankle_pitch_joint: 0.12222179617055941
        left_ankle_roll_joint: 0.12685494744811154
        right_hip_pitch_joint: 0.20478511040245057
        right_hip_roll_joint: 0.20686373241960343
        right_hip_yaw_joint: 0.14058376711288254
        right_knee_joint: 0.22751479199084515
        right_ankle_pitch_joint: 0.11960807589495492
        right_ankle_roll_joint: 0.11877418735606339
    identified:
      actuator:
        left_hip_pitch_joint: 0.8392476637825852
        left_hip_roll_joint: 0.3204077226841218
        left_hip_yaw_joint: 0.12721111515753541
        left_knee_joint: 0.22728156622591653
        left_ankle_pitch_joint: 0.12222179617055941
        left_ankle_roll_joint: 0.12685494744811154
        right_hip_pitch_joint: 0.20478511040245057
        right_hip_roll_joint: 0.20686373241960343
        right_hip_yaw_joint: 0.14058376711288254
        right_knee_joint: 0.22751479199084515
        right_ankle_pitch_joint: 0.11960807589495492
        right_ankle_roll_joint: 0.11877418735606339
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.3756585166955935
        lag1_autocorr: 0.406146125603168
        corr_q: 0.053323548202238544
        corr_qdot: 0.040795249789113204
        corr_tau: 0.008438273582700736
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.4436903045067604
        lag1_autocorr: 0.4895447254258036
        corr_q: 0.6160449709075202
        corr_qdot: 0.043174302555437014
        corr_tau: 0.3312135178136202
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0026270738909004
        lag1_autocorr: -0.025078255013974503
        corr_q: 0.023293673555802766
        corr_qdot: 0.04386670404459385
        corr_tau: 0.09120944248430722
      left_knee_joint:
        rmse_over_noise_floor: 0.9576648344998235
        lag1_autocorr: -0.03658767603493423
        corr_q: 0.04706928815981184
        corr_qdot: 0.09079328125105209
        corr_tau: 0.02432113049053299
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.985830182468598
        lag1_autocorr: -0.04017079434053373
        corr_q: 0.05342870388196707
        corr_qdot: 0.024156535986902646
        corr_tau: 0.09012257716438493
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9709417460936872
        lag1_autocorr: -0.06652869024004994
        corr_q: 0.07672220035803248
        corr_qdot: 0.032047210549255696
        corr_tau: 0.0404107582889738
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9707606903896652
        lag1_autocorr: -0.0565775494740472
        corr_q: 0.0694344159295511
        corr_qdot: 0.04904143954641088
        corr_tau: 0.017434542757936114
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.971063456664141
        lag1_autocorr: -0.029387853779737683
        corr_q: 0.04864737938625123
        corr_qdot: 0.048723679476776416
        corr_tau: 0.03247551275516151
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9659391351838521
        lag1_autocorr: -0.07413855276078125
        corr_q: 0.021801315539508287
        corr_qdot: 0.05061741513818588
        corr_tau: 0.054909881815488545
      right_knee_joint:
        rmse_over_noise_floor: 1.0134018796243494
        lag1_autocorr: -0.005373409597916377
        corr_q: 0.04404571062372319
        corr_qdot: 0.03063867010486069
        corr_tau: 0.026742561018666042
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9778240271550201
        lag1_autocorr: -0.03244277675142924
        corr_q: 0.03576375138574684
        corr_qdot: 0.010891228447295396
        corr_tau: 0.0033947342548012282
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9514585965728899
        lag1_autocorr: -0.06664150611879771
        corr_q: 0.040852400011143986
        corr_qdot: 0.06561095566581165
        corr_tau: 0.04224627388688906
  replay_rmse:
    position_mrad:
      nominal: 8.667405264301834
      identified: 8.102183515785217
      injected: 8.061116008786653
    velocity_rad_s:
      nominal: 0.40850903140231065
      identified: 0.38968698899214893
      injected: 0.396495739800401
