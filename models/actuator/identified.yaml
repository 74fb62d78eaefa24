commit: 9eec4d427e80fcbf4ccd1d3368ad19a79159e2d0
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
  sha256: c8a42bc22ba3dd9ad74043652f61de50a04cd4e97d5c514e3adfc13e6302db90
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
      g: 0.1507465703299505
    ci95:
      g:
      - 0.14940012306605555
      - 0.15200867726351766
    heldout_rmse_before: 1.3815571449148294
    heldout_rmse_after: 0.21913037634312843
    drop_ci95:
    - 0.813208359600126
    - 1.572106298227496
    bic_before: 285.0618005429896
    bic_after: -774.6283964708498
    accepted: true
    diagnostic: 0.5505567437928122
    why_rejected: ''
    rejected_by: ''
  rounds: 2
  cap_hit: false
  rejected:
    by_test:
      practical drop: 64
      BIC: 2
      drop interval: 1
      out-of-library: 2
    notable:
    - effect: encoder_bias
      joint: left_hip_roll_joint
      params:
        b_rad: 0.00710849087122207
      test: out-of-library
      why: fitted beside sin/cos(10 q), sign(qdot) (out of the library) it keeps 20
        % of its size
    - effect: backlash
      joint: right_ankle_pitch_joint
      params:
        b_rad: 0.0005
      test: BIC
      why: the BIC does not improve
    - effect: encoder_bias
      joint: left_hip_roll_joint
      params:
        b_rad: 0.00710849087122207
      test: out-of-library
      why: fitted beside sin/cos(10 q), sign(qdot) (out of the library) it keeps 20
        % of its size
    - effect: backlash
      joint: right_ankle_pitch_joint
      params:
        b_rad: 0.0005
      test: BIC
      why: the BIC does not improve
    - effect: friction
      joint: left_hip_pitch_joint
      params:
        Fc_nm: 1.5101473459012453
        Fv_nm_s_rad: -0.012848246416961506
      test: drop interval
      why: 'after the joint refit with the other accepted effects: the held-out drop''s
        95 % interval reaches 0'
  proposed_effects:
  - joint: left_hip_pitch_joint
    formula: -0.778 sign(qdot) + 0.00874 e[t-2] + 1.32 sin(1 q - 2.74) - 2.42 e[t-1]
    terms:
      sign(qdot): -0.7775829642222248
      e[t-2]: 0.008741005458779982
      sin(1 q): -1.217728614978369
      cos(1 q): -0.5126314393989294
      e[t-1]: -2.415835789069619
    ci95:
      sign(qdot):
      - -0.9534835513565209
      - -0.6093744665763998
      e[t-2]:
      - -1.6460676116859037
      - 1.5779870924834312
      sin(1 q):
      - -1.6175145529456834
      - -0.8622193982684094
      cos(1 q):
      - -0.7376236479115399
      - -0.30612652006191876
      e[t-1]:
      - -4.264488416490847
      - -0.6017641160711176
    heldout_rmse_nm:
    - 1.136028027664985
    - 0.5389101025704243
    drop_ci95:
    - 0.4011696784466452
    - 0.8040851347162601
  - joint: left_hip_roll_joint
    formula: 1.17 sin(7 q + 0.10) + 0.029 sign(qdot)
    terms:
      sin(7 q): 1.1602815028507774
      cos(7 q): 0.1160195672296615
      sign(qdot): 0.02900654357623464
    ci95:
      sin(7 q):
      - 1.0849041444592735
      - 1.2654260466897795
      cos(7 q):
      - 0.0539517673460957
      - 0.1802069056094921
      sign(qdot):
      - 0.0036947072462095967
      - 0.05968989739571194
    heldout_rmse_nm:
    - 0.9560931315127397
    - 0.24520090210995862
    drop_ci95:
    - 0.6474722439391674
    - 0.7723273795102933
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.136028027664985
        left_hip_roll_joint: 0.9560931315127397
        left_hip_yaw_joint: 0.12716928389018428
        left_knee_joint: 1.3815571449148294
        left_ankle_pitch_joint: 0.12130865733740165
        left_ankle_roll_joint: 0.12805908021873194
        right_hip_pitch_joint: 0.20946498238549238
        right_hip_roll_joint: 0.205599003415147
        right_hip_yaw_joint: 0.1392860025730835
        right_knee_joint: 0.22648233475681429
        right_ankle_pitch_joint: 0.11935265134376832
        right_ankle_roll_joint: 0.11855957664036688
    identified:
      actuator:
        left_hip_pitch_joint: 1.136028027664985
        left_hip_roll_joint: 0.9560931315127397
        left_hip_yaw_joint: 0.12716928389018428
        left_knee_joint: 0.21913037634312843
        left_ankle_pitch_joint: 0.12130865733740165
        left_ankle_roll_joint: 0.12805908021873194
        right_hip_pitch_joint: 0.20946498238549238
        right_hip_roll_joint: 0.205599003415147
        right_hip_yaw_joint: 0.1392860025730835
        right_knee_joint: 0.22648233475681429
        right_ankle_pitch_joint: 0.11935265134376832
        right_ankle_roll_joint: 0.11855957664036688
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 4.145591238500945
        lag1_autocorr: 0.9120486345380034
        corr_q: 0.046209740360737786
        corr_qdot: 0.8425275198602966
        corr_tau: 0.40055344563930156
      left_hip_roll_joint:
        rmse_over_noise_floor: 3.7901568411507776
        lag1_autocorr: 0.5188123042963316
        corr_q: 0.6606173861585442
        corr_qdot: 0.04808326037520501
        corr_tau: 0.3977069111052669
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.01266734066679
        lag1_autocorr: -0.011001906480619765
        corr_q: 0.014453148777031148
        corr_qdot: 0.03654393859217447
        corr_tau: 0.0930964069959138
      left_knee_joint:
        rmse_over_noise_floor: 0.9664510244250271
        lag1_autocorr: -0.028162459661504814
        corr_q: 0.044582323931989444
        corr_qdot: 0.08721453705233538
        corr_tau: 0.02387963417284748
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9891457836817861
        lag1_autocorr: -0.03598769146045336
        corr_q: 0.04823448481457297
        corr_qdot: 0.03443142470232874
        corr_tau: 0.0888404832300266
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9733615033298879
        lag1_autocorr: -0.06249352046789475
        corr_q: 0.040727606486691624
        corr_qdot: 0.00970160366601846
        corr_tau: 0.04248833475571699
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.973900378690117
        lag1_autocorr: -0.052747194382468984
        corr_q: 0.08850407420521324
        corr_qdot: 0.04905230158825939
        corr_tau: 0.04604530255569146
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9807490893948263
        lag1_autocorr: -0.019432871657101645
        corr_q: 0.06125814243059311
        corr_qdot: 0.05191231318895404
        corr_tau: 0.06491664195634138
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9692652720349119
        lag1_autocorr: -0.06867515409464087
        corr_q: 0.01159175837717223
        corr_qdot: 0.06585945640849321
        corr_tau: 0.04990970497592075
      right_knee_joint:
        rmse_over_noise_floor: 1.0124777383170354
        lag1_autocorr: -0.006120904767503664
        corr_q: 0.050957648137099625
        corr_qdot: 0.036529693189843435
        corr_tau: 0.058627166113467
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9875397063945273
        lag1_autocorr: -0.017181016978881806
        corr_q: 0.03282911026614893
        corr_qdot: 0.0028214546550713393
        corr_tau: 0.008491548757357033
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9476957411952304
        lag1_autocorr: -0.07309732069912295
        corr_q: 0.03864240047489071
        corr_qdot: 0.07703583801872035
        corr_tau: 0.050697823786120956
  replay_rmse:
    position_mrad:
      nominal: 8.262715556666251
      identified: 8.029501719343832
      injected: 7.691868414740224
    velocity_rad_s:
      nominal: 0.35356816409478975
      identified: 0.3503383933602068
      injected: 0.34597304637478654
