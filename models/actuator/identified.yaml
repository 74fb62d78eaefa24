commit: a7a2f149a66e4aa58a1c4c36cd9b1bda9f3bb8e0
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
  sha256: cfcaa9d50aa040fc2d440c8d2bbe270d3c03d504cde98062c0452973e39875a4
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
      b_rad: 0.007112037222083976
    ci95:
      b_rad:
      - 0.006405234557565271
      - 0.007636190913392537
    heldout_rmse_before: 0.9520918221665593
    heldout_rmse_after: 0.3393549579183125
    drop_ci95:
    - 0.5828797160033057
    - 0.6392407245526585
    bic_before: -121.74728660456874
    bic_after: -532.518153910472
    accepted: true
    diagnostic: 0.08082175961991012
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15064592029832585
    ci95:
      g:
      - 0.14943807679569662
      - 0.15217386856581935
    heldout_rmse_before: 1.3968204531835497
    heldout_rmse_after: 0.22639672578552447
    drop_ci95:
    - 0.8083959396678474
    - 1.5708182550499508
    bic_before: 306.30029098651966
    bic_after: -792.5450142377497
    accepted: true
    diagnostic: 0.6178184040298835
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.5185518878536204
      Fv_nm_s_rad: -0.015556154158744001
    ci95:
      Fc_nm:
      - 1.4609493822793174
      - 1.5531886717765893
      Fv_nm_s_rad:
      - -0.028829832806035245
      - 0.006383834229511544
    heldout_rmse_before: 1.1285690861625095
    heldout_rmse_after: 0.8092778129721631
    drop_ci95:
    - 0.05049781369527983
    - 0.6115944741365049
    bic_before: 144.34882923930803
    bic_after: -300.49346732833783
    accepted: true
    diagnostic: 0.27153381555967426
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 66
      drop interval: 2
    notable:
    - effect: backlash
      joint: left_hip_roll_joint
      params:
        b_rad: 0.002
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
    - effect: backlash
      joint: left_hip_roll_joint
      params:
        b_rad: 0.002
      test: drop interval
      why: the held-out drop's 95 % interval reaches 0
  proposed_effects:
  - joint: left_hip_roll_joint
    formula: 0.364 sin(24 q - 1.87)
    terms:
      sin(24 q): -0.10752951513439694
      cos(24 q): -0.3473601731121416
    ci95:
      sin(24 q):
      - -0.12125664809416849
      - -0.090262421570996
      cos(24 q):
      - -0.37976424171251133
      - -0.31375378347172167
    heldout_rmse_nm:
    - 0.3393549579183125
    - 0.22210584621557325
    drop_ci95:
    - 0.07842032510929785
    - 0.15295673971933565
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1285690861625095
        left_hip_roll_joint: 0.9520918221665593
        left_hip_yaw_joint: 0.12689278803305515
        left_knee_joint: 1.3968204531835497
        left_ankle_pitch_joint: 0.12228627518692566
        left_ankle_roll_joint: 0.12867622654232524
        right_hip_pitch_joint: 0.20803846819530078
        right_hip_roll_joint: 0.20606327984612577
        right_hip_yaw_joint: 0.1402237933993808
        right_knee_joint: 0.22696673626907363
        right_ankle_pitch_joint: 0.12022895627519585
        right_ankle_roll_joint: 0.1185465610591378
    identified:
      actuator:
        left_hip_pitch_joint: 0.8092778129721631
        left_hip_roll_joint: 0.3393549579183125
        left_hip_yaw_joint: 0.12689278803305515
        left_knee_joint: 0.22639672578552447
        left_ankle_pitch_joint: 0.12228627518692566
        left_ankle_roll_joint: 0.12867622654232524
        right_hip_pitch_joint: 0.20803846819530078
        right_hip_roll_joint: 0.20606327984612577
        right_hip_yaw_joint: 0.1402237933993808
        right_knee_joint: 0.22696673626907363
        right_ankle_pitch_joint: 0.12022895627519585
        right_ankle_roll_joint: 0.1185465610591378
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.38412297008538
        lag1_autocorr: 0.43570694687727207
        corr_q: 0.07340435845293468
        corr_qdot: 0.04476048443346375
        corr_tau: 0.03706596802596619
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.5426994469843316
        lag1_autocorr: 0.5450399426720044
        corr_q: 0.6524202765121683
        corr_qdot: 0.052010984602452015
        corr_tau: 0.37956735478700565
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0088949007159507
        lag1_autocorr: -0.015368794938467935
        corr_q: 0.01691643845592329
        corr_qdot: 0.01495488426990079
        corr_tau: 0.10636751006875596
      left_knee_joint:
        rmse_over_noise_floor: 0.95652986947699
        lag1_autocorr: -0.040630268411456415
        corr_q: 0.043207434261207246
        corr_qdot: 0.08516250014596245
        corr_tau: 0.028713213172112617
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9861110473841583
        lag1_autocorr: -0.04050697467509037
        corr_q: 0.055266806730351
        corr_qdot: 0.04114296567602279
        corr_tau: 0.08432949855438694
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9736070811315087
        lag1_autocorr: -0.06438758844549378
        corr_q: 0.08085171733780348
        corr_qdot: 0.03772992958170793
        corr_tau: 0.05549303574948252
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9780018444546772
        lag1_autocorr: -0.044131746037017736
        corr_q: 0.06619570897464838
        corr_qdot: 0.04551146264843441
        corr_tau: 0.016099736225062253
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.980873407091318
        lag1_autocorr: -0.015761372831018205
        corr_q: 0.05777862529638347
        corr_qdot: 0.05088496118193453
        corr_tau: 0.0672993146533976
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9674500279384295
        lag1_autocorr: -0.0737144497387802
        corr_q: 0.012803227023796875
        corr_qdot: 0.03766638302195804
        corr_tau: 0.08703936086769598
      right_knee_joint:
        rmse_over_noise_floor: 1.019072343865541
        lag1_autocorr: 0.0005651826827806133
        corr_q: 0.04316114535698494
        corr_qdot: 0.032820072429211075
        corr_tau: 0.04805165618360816
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9867403686446564
        lag1_autocorr: -0.020328503185557487
        corr_q: 0.029054593802535097
        corr_qdot: 0.019141847639251565
        corr_tau: 0.011820251925644178
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9477462699492105
        lag1_autocorr: -0.07319844090467277
        corr_q: 0.012425516433649713
        corr_qdot: 0.07356219000534503
        corr_tau: 0.014222335776861824
  replay_rmse:
    position_mrad:
      nominal: 8.291524486358991
      identified: 7.352313683412158
      injected: 7.585875852724343
    velocity_rad_s:
      nominal: 0.3299649887832113
      identified: 0.3299557609035826
      injected: 0.3193897956660544
