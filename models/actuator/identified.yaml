commit: 5677d57203ec8c496dd036168cd2020901d2e80d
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
  sha256: 498baed0adea9c9862168af0babe7ba138b5715b49c210f95babc336d2f84ed2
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
      b_rad: 0.005179678430286274
    ci95:
      b_rad:
      - 0.004337688618310784
      - 0.006199227789230805
    heldout_rmse_before: 0.799858054532828
    heldout_rmse_after: 0.48701663363813313
    drop_ci95:
    - 0.2062623842288527
    - 0.4011792898904446
    bic_before: -176.9595128044031
    bic_after: -363.1821953762322
    accepted: true
    diagnostic: 0.03577302852225894
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15135572353818225
    ci95:
      g:
      - 0.14928899384581945
      - 0.15286939629880936
    heldout_rmse_before: 1.2348694161842964
    heldout_rmse_after: 0.23353783296259967
    drop_ci95:
    - 0.69036950228457
    - 1.3495519745656557
    bic_before: 373.17979809390954
    bic_after: -761.5364883565887
    accepted: true
    diagnostic: 0.6481255108435173
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.5035774490826932
      Fv_nm_s_rad: -0.008645764144987468
    ci95:
      Fc_nm:
      - 1.4213694607030973
      - 1.5566015695582416
      Fv_nm_s_rad:
      - -0.04195155591273975
      - 0.03567879261831456
    heldout_rmse_before: 1.138310907893394
    heldout_rmse_after: 0.7677573084002486
    drop_ci95:
    - 0.08813352157666593
    - 0.6586059371909573
    bic_before: 171.84486630321672
    bic_after: -414.81660080907994
    accepted: true
    diagnostic: 0.26122877103022635
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 68
    notable: []
  proposed_effects:
  - joint: left_hip_pitch_joint
    formula: 0.367 sign(qdot) - 0.224 qdot + 0.0583 sin(8 q - 1.74)
    terms:
      sign(qdot): 0.36731769386890756
      qdot: -0.2239986924074251
      sin(8 q): -0.009654477583547632
      cos(8 q): -0.057514314977297934
    ci95:
      sign(qdot):
      - 0.27818338465677855
      - 0.44351770127350754
      qdot:
      - -0.28843958253939217
      - -0.16930774276514185
      sin(8 q):
      - -0.05086269960819083
      - 0.04256911886077292
      cos(8 q):
      - -0.10852157157027652
      - -0.00470877392993825
    heldout_rmse_nm:
    - 0.7677573084002486
    - 0.573249098839834
    drop_ci95:
    - 0.14084640541379925
    - 0.2341102275653055
  - joint: left_hip_roll_joint
    formula: 0.574 sin(16 q - 0.78) + 0.267 sin(28 q - 0.50) + 0.298 sin(24 q + 2.94)
    terms:
      sin(16 q): 0.40709579227960063
      cos(16 q): -0.404883720131422
      sin(28 q): 0.2339900571622872
      cos(28 q): -0.12803130655720926
      sin(24 q): -0.2917121573340925
      cos(24 q): 0.05867778600285521
    ci95:
      sin(16 q):
      - 0.3518145220226962
      - 0.47168963421276167
      cos(16 q):
      - -0.48362854244235876
      - -0.31720883691687535
      sin(28 q):
      - 0.13914500686377826
      - 0.3414712632656762
      cos(28 q):
      - -0.25792087082250753
      - -0.00016011471958862056
      sin(24 q):
      - -0.45293076740548033
      - -0.1189068840876357
      cos(24 q):
      - -0.05015467198365023
      - 0.19311607123944968
    heldout_rmse_nm:
    - 0.48701663363813313
    - 0.2205467101547822
    drop_ci95:
    - 0.19748760142903707
    - 0.3261793371422432
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.138310907893394
        left_hip_roll_joint: 0.799858054532828
        left_hip_yaw_joint: 0.12645914433412134
        left_knee_joint: 1.2348694161842964
        left_ankle_pitch_joint: 0.12505877699490137
        left_ankle_roll_joint: 0.12980469218954832
        right_hip_pitch_joint: 0.2208632298733277
        right_hip_roll_joint: 0.19942322118901606
        right_hip_yaw_joint: 0.1415218374220522
        right_knee_joint: 0.24745624580789882
        right_ankle_pitch_joint: 0.12276544819023985
        right_ankle_roll_joint: 0.11853462295963224
    identified:
      actuator:
        left_hip_pitch_joint: 0.7677573084002486
        left_hip_roll_joint: 0.48701663363813313
        left_hip_yaw_joint: 0.12645914433412134
        left_knee_joint: 0.23353783296259967
        left_ankle_pitch_joint: 0.12505877699490137
        left_ankle_roll_joint: 0.12980469218954832
        right_hip_pitch_joint: 0.2208632298733277
        right_hip_roll_joint: 0.19942322118901606
        right_hip_yaw_joint: 0.1415218374220522
        right_knee_joint: 0.24745624580789882
        right_ankle_pitch_joint: 0.12276544819023985
        right_ankle_roll_joint: 0.11853462295963224
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.227720895467541
        lag1_autocorr: 0.3062979652836677
        corr_q: 0.08361946727559438
        corr_qdot: 0.02945779284189514
        corr_tau: 0.026452338693981902
      left_hip_roll_joint:
        rmse_over_noise_floor: 2.277057311863896
        lag1_autocorr: 0.7779261466418717
        corr_q: 0.37446113337078557
        corr_qdot: 0.0469716133670659
        corr_tau: 0.16331737290413242
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0051731267634967
        lag1_autocorr: -0.02141942462356931
        corr_q: 0.02926984292980022
        corr_qdot: 0.04085799941370387
        corr_tau: 0.012729523230265914
      left_knee_joint:
        rmse_over_noise_floor: 0.9503470941425473
        lag1_autocorr: -0.05862785379125585
        corr_q: 0.04867492400124444
        corr_qdot: 0.13553184138139243
        corr_tau: 0.00919617566939353
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.985863725038455
        lag1_autocorr: -0.042152680286010005
        corr_q: 0.0033177756589449223
        corr_qdot: 0.005539744534879666
        corr_tau: 0.03783277394815019
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9704709371397681
        lag1_autocorr: -0.0684474854626846
        corr_q: 0.10636409681151676
        corr_qdot: 0.11243308968145187
        corr_tau: 0.008900708599459739
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9617415979680841
        lag1_autocorr: -0.07189742941952706
        corr_q: 0.03234497851934222
        corr_qdot: 0.06237166455881179
        corr_tau: 0.004165864180215295
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9591568661590081
        lag1_autocorr: -0.04364357768829786
        corr_q: 0.06973109618572783
        corr_qdot: 0.004181283238454393
        corr_tau: 0.00790668895020662
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9657447146885917
        lag1_autocorr: -0.07527924432528917
        corr_q: 0.022070854655133854
        corr_qdot: 0.089333203116582
        corr_tau: 0.04773110676144895
      right_knee_joint:
        rmse_over_noise_floor: 1.0229108291889821
        lag1_autocorr: 0.0035723181159714092
        corr_q: 0.0751296715934347
        corr_qdot: 0.0558803766848184
        corr_tau: 0.010845106917541661
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9812648642429628
        lag1_autocorr: -0.028670004329207275
        corr_q: 0.005226731025449416
        corr_qdot: 0.05399165976491473
        corr_tau: 0.05339624337790616
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9459201690025951
        lag1_autocorr: -0.07780863992315354
        corr_q: 0.07363076240077286
        corr_qdot: 0.12919268671115802
        corr_tau: 0.15517509740336755
  replay_rmse:
    position_mrad:
      nominal: 7.5895782537785115
      identified: 6.841421987914494
      injected: 6.544200144821175
    velocity_rad_s:
      nominal: 0.2757426084418323
      identified: 0.25305346406445245
      injected: 0.2331182124825792
