commit: c9a2d79df5bba041432ecf7f183e4b12afe1d19c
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
  sha256: 4ca1bb2e78fc5c1ec47220c9f0ea579e5ba6aa17e0379de7cddb03c122fffb72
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
      b_rad: 0.004980257154357235
    ci95:
      b_rad:
      - 0.0040016330084408115
      - 0.006194494710064438
    heldout_rmse_before: 0.764266089516576
    heldout_rmse_after: 0.5863828840522248
    drop_ci95:
    - 0.04768734993338
    - 0.28900304895198187
    bic_before: -183.14596005407708
    bic_after: -354.73440729590914
    accepted: true
    diagnostic: 0.037920841576045694
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.1518741386114324
    ci95:
      g:
      - 0.1486569208048155
      - 0.153313790503111
    heldout_rmse_before: 1.0911323518338598
    heldout_rmse_after: 0.22281243896060235
    drop_ci95:
    - 0.6690362871993
    - 1.0774066435320158
    bic_before: 340.0073150926993
    bic_after: -755.5052007234431
    accepted: true
    diagnostic: 0.6487261476096828
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4851740088192356
      Fv_nm_s_rad: -0.0014300452933269172
    ci95:
      Fc_nm:
      - 1.425269271302098
      - 1.547620423826259
      Fv_nm_s_rad:
      - -0.03896588287870671
      - 0.031678183204281146
    heldout_rmse_before: 1.1436377277950107
    heldout_rmse_after: 0.7242996428176914
    drop_ci95:
    - 0.14868530623917345
    - 0.6599592390854171
    bic_before: 127.01815755891386
    bic_after: -250.6775362998711
    accepted: true
    diagnostic: 0.21782708021657327
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 68
    notable: []
  proposed_effects:
  - joint: left_hip_roll_joint
    formula: 0.643 sin(15 q - 0.86) + 0.103 sin(30 q - 0.05) - 0.286 (q - q0)
    terms:
      sin(15 q): 0.42135973404978344
      cos(15 q): -0.4854145386958558
      sin(30 q): 0.10312350147873833
      cos(30 q): -0.0056229954951164726
      q - q0: -0.2864675841664979
    ci95:
      sin(15 q):
      - 0.39879635241250244
      - 0.4441826835877912
      cos(15 q):
      - -0.5091796703415996
      - -0.46431907565460956
      sin(30 q):
      - 0.07737788651718625
      - 0.12648203154694757
      cos(30 q):
      - -0.04993743858468638
      - 0.036076173945028614
      q - q0:
      - -0.37064219012806665
      - -0.13466584511786006
    heldout_rmse_nm:
    - 0.5863828840522248
    - 0.23098373363203986
    drop_ci95:
    - 0.26788662162347515
    - 0.4160935766090879
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1436377277950107
        left_hip_roll_joint: 0.764266089516576
        left_hip_yaw_joint: 0.12419786989304667
        left_knee_joint: 1.0911323518338598
        left_ankle_pitch_joint: 0.12309399496848596
        left_ankle_roll_joint: 0.12852552003427664
        right_hip_pitch_joint: 0.2241380521665571
        right_hip_roll_joint: 0.20000701588147654
        right_hip_yaw_joint: 0.14031096825865486
        right_knee_joint: 0.23694914575352172
        right_ankle_pitch_joint: 0.121221734882168
        right_ankle_roll_joint: 0.11901803405214828
    identified:
      actuator:
        left_hip_pitch_joint: 0.7242996428176914
        left_hip_roll_joint: 0.5863828840522248
        left_hip_yaw_joint: 0.12419786989304667
        left_knee_joint: 0.22281243896060235
        left_ankle_pitch_joint: 0.12309399496848596
        left_ankle_roll_joint: 0.12852552003427664
        right_hip_pitch_joint: 0.2241380521665571
        right_hip_roll_joint: 0.20000701588147654
        right_hip_yaw_joint: 0.14031096825865486
        right_knee_joint: 0.23694914575352172
        right_ankle_pitch_joint: 0.121221734882168
        right_ankle_roll_joint: 0.11901803405214828
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.2730614120404598
        lag1_autocorr: 0.3393796854824551
        corr_q: 0.001931434163814048
        corr_qdot: 0.044438348606869016
        corr_tau: 0.0017071074989551403
      left_hip_roll_joint:
        rmse_over_noise_floor: 2.5211447609995568
        lag1_autocorr: 0.8157517347393068
        corr_q: 0.3671909255174787
        corr_qdot: 0.029399141495773575
        corr_tau: 0.16399249680449324
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0074135551295889
        lag1_autocorr: -0.0193443714221917
        corr_q: 0.003522248438131349
        corr_qdot: 0.018411464150953207
        corr_tau: 0.017979010330453567
      left_knee_joint:
        rmse_over_noise_floor: 0.9516654490547675
        lag1_autocorr: -0.05645622398650248
        corr_q: 0.029022161687834225
        corr_qdot: 0.16037028067022904
        corr_tau: 0.02506423167025651
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.989214197449261
        lag1_autocorr: -0.03595581976229275
        corr_q: 0.018449869158857747
        corr_qdot: 0.016994385447588287
        corr_tau: 0.033217193122532414
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9654571666919315
        lag1_autocorr: -0.07408267339781659
        corr_q: 0.10710971207090603
        corr_qdot: 0.044589152485224035
        corr_tau: 0.00974525049832275
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9813260125762088
        lag1_autocorr: -0.04291397475368667
        corr_q: 0.048408161730438826
        corr_qdot: 0.060763179226936664
        corr_tau: 0.002405216997026902
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9525318754418179
        lag1_autocorr: -0.057131728667274
        corr_q: 0.0733865488365421
        corr_qdot: 0.01787171331788536
        corr_tau: 0.004974188989220333
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9585761969447757
        lag1_autocorr: -0.08829705391365968
        corr_q: 0.030999431845185027
        corr_qdot: 0.05872616584005938
        corr_tau: 0.05174948986919266
      right_knee_joint:
        rmse_over_noise_floor: 1.0146700029903268
        lag1_autocorr: -0.008647438291747057
        corr_q: 0.04583524340567657
        corr_qdot: 0.027253058747000385
        corr_tau: 0.031432749008188446
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9823977818719603
        lag1_autocorr: -0.027230655732933626
        corr_q: 0.009778000519413743
        corr_qdot: 0.018752101954089613
        corr_tau: 0.02074764830791733
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9499976786609068
        lag1_autocorr: -0.07045616469594033
        corr_q: 0.07111653869702639
        corr_qdot: 0.016825085907888084
        corr_tau: 0.12758318189536377
  replay_rmse:
    position_mrad:
      nominal: 7.624717187050847
      identified: 6.967936438957362
      injected: 6.83920051389165
    velocity_rad_s:
      nominal: 0.28042117793251736
      identified: 0.23069246875435254
      injected: 0.2335778442199315
