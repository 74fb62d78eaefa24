commit: a4e4e724c24790f9dfd5511d164d5afaa1145068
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
        rmse_over_noise_floor: 1.1945295424959403
        lag1_autocorr: 0.0320734368831479
        corr_q: 0.01726160172220877
        corr_qdot: 0.0009817986955936344
        corr_tau: 0.0019645112616939442
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.235292658059165
        lag1_autocorr: 0.00376056322931429
        corr_q: 0.004333959754760198
        corr_qdot: 0.006285841046564514
        corr_tau: 0.014967025009644504
      left_hip_yaw_joint:
        rmse_over_noise_floor: 0.7114997940646786
        lag1_autocorr: 0.01519744273267556
        corr_q: 0.005303261435930709
        corr_qdot: 0.01712816717804963
        corr_tau: 0.0037125641037943037
      left_knee_joint:
        rmse_over_noise_floor: 0.750488395457253
        lag1_autocorr: -0.012915804758069326
        corr_q: 0.009857947832384292
        corr_qdot: 0.003049514723495414
        corr_tau: 0.008032332234908181
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.7842786251066334
        lag1_autocorr: 0.0014106474422346618
        corr_q: 0.0037139054528776486
        corr_qdot: 0.007304626029252014
        corr_tau: 0.0003588729796895188
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.8938361444656301
        lag1_autocorr: 0.007480824597786008
        corr_q: 0.004572007970119842
        corr_qdot: 0.0012416166062579007
        corr_tau: 0.005238400145664713
    dynamics:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0070886230305256
        lag1_autocorr: 0.21672606953722776
        corr_qacc: 0.034861531322190484
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.079238029272646
        lag1_autocorr: 0.25673485306957516
        corr_qacc: 0.018910904515892626
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.6051473897385626
        lag1_autocorr: 0.2876589871728892
        corr_qacc: 0.005508888445321782
      left_knee_joint:
        rmse_over_noise_floor: 1.5770917781785376
        lag1_autocorr: 0.23646098702742638
        corr_qacc: 0.016691120415609665
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.8115267192991796
        lag1_autocorr: 0.6922814255985115
        corr_qacc: 0.12070320608113337
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.7533148955952842
        lag1_autocorr: 0.8531793971359382
        corr_qacc: 0.05989054455332968
