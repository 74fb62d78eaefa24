commit: 03bb6c7987c966f7b97a1bf1e7e2a8c759001c5b
nominal: paper actuator table
logs:
- log: data/measured/bench_synthetic_left_leg.mcap
  sha256: 1ada14a61382a9196dd8541d36f718e83da9dc2cd68a7a91cf9ec628bc43a40b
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
    heldout_rmse_before: 4.698392404080903
    heldout_rmse_after: 0.9200358520055082
    drop_ci95:
    - 2.471294282230539
    - 2.639380153378799
    bic_before: 96043.37044905227
    bic_after: -92864.4309430321
    accepted: true
    diagnostic: 0.8944992672429563
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.497103794051986
      Fv_nm_s_rad: 0.001638673040018333
    ci95:
      Fc_nm:
      - 1.4924392639062143
      - 1.50255371604486
      Fv_nm_s_rad:
      - -0.0005886042445591169
      - 0.004013340781266016
    heldout_rmse_before: 1.498672323060213
    heldout_rmse_after: 0.23755432430759993
    drop_ci95:
    - 0.12176210537169044
    - 0.12798664512228752
    bic_before: -92864.4309430321
    bic_after: -158636.13560443997
    accepted: true
    diagnostic: 0.543088906174922
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.14937417920651813
    ci95:
      g:
      - 0.14893882656986723
      - 0.14993878568716532
    heldout_rmse_before: 1.6621862944840897
    heldout_rmse_after: 0.18685864388319642
    drop_ci95:
    - 0.1893509226482966
    - 0.21048549407351727
    bic_before: -158636.13560443997
    bic_after: -204275.57774503675
    accepted: true
    diagnostic: 0.4192655452029844
  - effect: armature
    joint: left_ankle_pitch_joint
    params:
      dI_kg_m2: 0.003563977482766456
    ci95:
      dI_kg_m2:
      - 0.003543887237231941
      - 0.0035835622570628976
    heldout_rmse_before: 0.5239828009324653
    heldout_rmse_after: 0.04258537575528292
    drop_ci95:
    - 0.02315726377067554
    - 0.0263468313345614
    bic_before: -204275.57774503675
    bic_after: -207227.4896571179
    accepted: true
    diagnostic: 0.034661818107041054
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 6.578139730487506
        left_hip_roll_joint: 6.811031721866417
        left_hip_yaw_joint: 2.753314143003346
        left_knee_joint: 5.248627296771036
        left_ankle_pitch_joint: 1.9613847231224224
        left_ankle_roll_joint: 1.9522843962116843
      dynamics:
        left_hip_pitch_joint: 1.0771494051947004
        left_hip_roll_joint: 0.8959270313866093
        left_hip_yaw_joint: 0.38528560769122133
        left_knee_joint: 0.32938082434112453
        left_ankle_pitch_joint: 0.5239828009324653
        left_ankle_roll_joint: 0.035427132563440315
    identified:
      actuator:
        left_hip_pitch_joint: 0.23755432430759993
        left_hip_roll_joint: 0.18017183259800693
        left_hip_yaw_joint: 0.11378171260560645
        left_knee_joint: 0.18685864388319642
        left_ankle_pitch_joint: 0.11042814060309947
        left_ankle_roll_joint: 0.11095612985913535
      dynamics:
        left_hip_pitch_joint: 1.0771494051947004
        left_hip_roll_joint: 0.8959270313866093
        left_hip_yaw_joint: 0.38528560769122133
        left_knee_joint: 0.32938082434112453
        left_ankle_pitch_joint: 0.04258537575528292
        left_ankle_roll_joint: 0.035427132563440315
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0146161497655466
        lag1_autocorr: 0.0320734368831479
        corr_q: 0.01726160172220877
        corr_qdot: 0.0009817986955936344
        corr_tau: 0.0019645112616939442
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0061953888892827
        lag1_autocorr: 0.00376056322931429
        corr_q: 0.004333959754760198
        corr_qdot: 0.006285841046564514
        corr_tau: 0.014967025009644504
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.009776807849928
        lag1_autocorr: 0.01519744273267556
        corr_q: 0.005303261435930709
        corr_qdot: 0.01712816717804963
        corr_tau: 0.0037125641037943037
      left_knee_joint:
        rmse_over_noise_floor: 0.9900547182278411
        lag1_autocorr: -0.012915804758069326
        corr_q: 0.009857947832384292
        corr_qdot: 0.003049514723495414
        corr_tau: 0.008032332234908181
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 1.0020635938832747
        lag1_autocorr: 0.0014106474422346618
        corr_q: 0.0037139054528776486
        corr_qdot: 0.007304626029252014
        corr_tau: 0.0003588729796895188
      left_ankle_roll_joint:
        rmse_over_noise_floor: 1.007450480574724
        lag1_autocorr: 0.007480824597786008
        corr_q: 0.004572007970119842
        corr_qdot: 0.0012416166062579007
        corr_tau: 0.005238400145664713
    dynamics:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0070898224833476
        lag1_autocorr: 0.21672606953722776
        corr_qacc: 0.034861531322190484
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0792386774721359
        lag1_autocorr: 0.25673485306957516
        corr_qacc: 0.018910904515892626
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.6051512650811905
        lag1_autocorr: 0.2876589871728892
        corr_qacc: 0.005508888445321782
      left_knee_joint:
        rmse_over_noise_floor: 1.5770922212199514
        lag1_autocorr: 0.23646098702742638
        corr_qacc: 0.016691120415609665
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.8115265256698116
        lag1_autocorr: 0.6922814255985115
        corr_qacc: 0.12070320608113337
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.7533147883056667
        lag1_autocorr: 0.8531793971359382
        corr_qacc: 0.05989054455332968
  replay_rmse:
    position_mrad:
      nominal: 23.675643605923852
      identified: 0.2032619133736188
      injected: 0.20169477233422256
    velocity_rad_s:
      nominal: 0.6105264700355046
      identified: 0.02002356911266611
      injected: 0.020001419283169564
- log: data/measured/tracking_synthetic_walk.mcap
  sha256: fc3d869cee4452889f02422ca91408411a35a1cbcb2defc260109a5d00964141
  synthetic: true
  truncated: false
  control_rate_hz: 50.0
  accepted_effects:
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15083739239944757
    ci95:
      g:
      - 0.1493343598799444
      - 0.15192320273958548
    heldout_rmse_before: 1.3859317683341776
    heldout_rmse_after: 0.22151774786393816
    drop_ci95:
    - 0.08020089122375616
    - 0.15397143283949496
    bic_before: -9950.77488631707
    bic_after: -14649.039336890164
    accepted: true
    diagnostic: 0.5538444928759834
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.3698067940936762
      Fv_nm_s_rad: 0.06269938883044819
    ci95:
      Fc_nm:
      - 1.3089896023015164
      - 1.7826875193209535
      Fv_nm_s_rad:
      - -0.2415475918202013
      - 0.10179713879633466
    heldout_rmse_before: 1.2132523741389742
    heldout_rmse_after: 0.6716986458357329
    drop_ci95:
    - 0.05342526537887615
    - 0.13544244434386316
    bic_before: -14649.039336890164
    bic_after: -20986.985420858757
    accepted: true
    diagnostic: 0.6636917326398719
  - effect: encoder_bias
    joint: left_hip_pitch_joint
    params:
      b_rad: 0.0003896608852141663
    ci95:
      b_rad:
      - -0.00011462903496300401
      - 0.0009353072771321979
    heldout_rmse_before: 0.6716986458357329
    heldout_rmse_after: 0.6596148694023998
    drop_ci95:
    - 0.0006039155518850891
    - 0.0031923573011652107
    bic_before: -20986.985420858757
    bic_after: -20992.07955867674
    accepted: true
    diagnostic: 0.0023575138582350164
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.2132523741389742
        left_hip_roll_joint: 0.24221036397000198
        left_hip_yaw_joint: 0.12877255590354852
        left_knee_joint: 1.3859317683341776
        left_ankle_pitch_joint: 0.123027767026058
        left_ankle_roll_joint: 0.12389029454947686
        right_hip_pitch_joint: 0.2285835142545099
        right_hip_roll_joint: 0.2171709604096707
        right_hip_yaw_joint: 0.14290023740726612
        right_knee_joint: 0.22559246312959327
        right_ankle_pitch_joint: 0.11980343126174198
        right_ankle_roll_joint: 0.10806081517371108
    identified:
      actuator:
        left_hip_pitch_joint: 0.6495502430963174
        left_hip_roll_joint: 0.24221036397000198
        left_hip_yaw_joint: 0.12877255590354852
        left_knee_joint: 0.22151774786393816
        left_ankle_pitch_joint: 0.123027767026058
        left_ankle_roll_joint: 0.12389029454947686
        right_hip_pitch_joint: 0.2285835142545099
        right_hip_roll_joint: 0.2171709604096707
        right_hip_yaw_joint: 0.14290023740726612
        right_knee_joint: 0.22559246312959327
        right_ankle_pitch_joint: 0.11980343126174198
        right_ankle_roll_joint: 0.10806081517371108
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.3045792938745049
        lag1_autocorr: 0.3134227814616312
        corr_q: 0.21887332147449587
        corr_qdot: 0.017287419312506814
        corr_tau: 0.04604094807136713
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0359249323275586
        lag1_autocorr: 0.053913719584372334
        corr_q: 0.022078384044193395
        corr_qdot: 0.03949742762039502
        corr_tau: 0.019612545049738004
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0140769005347587
        lag1_autocorr: -0.009651421089573684
        corr_q: 0.04819776779251249
        corr_qdot: 0.020316974981433845
        corr_tau: 0.04942633752169661
      left_knee_joint:
        rmse_over_noise_floor: 0.9379908282850998
        lag1_autocorr: -0.0775484778259955
        corr_q: 0.010643111614781943
        corr_qdot: 0.03444377268230671
        corr_tau: 0.008386011659791862
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.984117027529856
        lag1_autocorr: -0.04499964766525602
        corr_q: 0.05221276784545765
        corr_qdot: 0.06053569918731611
        corr_tau: 0.0009561344118365996
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9838999216203864
        lag1_autocorr: -0.047857394513411596
        corr_q: 0.0718988940055351
        corr_qdot: 0.09845704174164746
        corr_tau: 0.07551224824570521
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9816695320794429
        lag1_autocorr: -0.03615595000268627
        corr_q: 0.05053103900042336
        corr_qdot: 0.08521804193726562
        corr_tau: 0.07356510122183939
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9743598516919523
        lag1_autocorr: -0.03116997520372603
        corr_q: 0.029743112538359977
        corr_qdot: 0.052781121679032504
        corr_tau: 0.018271504304594708
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.9721698313718764
        lag1_autocorr: -0.05928284816144342
        corr_q: 0.005882446494809362
        corr_qdot: 0.04362763916890688
        corr_tau: 0.04522364360621772
      right_knee_joint:
        rmse_over_noise_floor: 1.0160591145604034
        lag1_autocorr: -0.00017651251257838277
        corr_q: 0.10385768584938451
        corr_qdot: 0.024259368430499025
        corr_tau: 0.007030953758822854
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9976733720389902
        lag1_autocorr: -0.007093896614782342
        corr_q: 0.016424018154930064
        corr_qdot: 0.06220202193920258
        corr_tau: 0.01711509039181262
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9454832394914989
        lag1_autocorr: -0.07742059978831302
        corr_q: 0.018913531011598265
        corr_qdot: 0.06863443026289368
        corr_tau: 0.09834806529188088
  replay_rmse:
    position_mrad:
      nominal: 4.798007282025639
      identified: 4.009374295203835
      injected: 3.999122424690684
    velocity_rad_s:
      nominal: 0.26090022585258665
      identified: 0.27122923240121183
      injected: 0.26831816096770844
