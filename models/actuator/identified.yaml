commit: 0ff6bedca27ff694e4f60823d5ab2f289d79e846
nominal: paper actuator table
logs:
- log: data/measured/bench_synthetic_left_leg.mcap
  sha256: e4b1b9c426eb886762f1332d8f06099d9b4c9bf8de3643462ec7535554e5e5ff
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
    heldout_rmse_before: 4.698392404280636
    heldout_rmse_after: 0.9200358515147142
    drop_ci95:
    - 2.4712942835241973
    - 2.6393801540258504
    bic_before: 96167.46630523034
    bic_after: -93529.3844076795
    accepted: true
    diagnostic: 0.8954856425157863
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4974311316256717
      Fv_nm_s_rad: 0.0014497727316871184
    ci95:
      Fc_nm:
      - 1.4921027460766683
      - 1.5030712716490282
      Fv_nm_s_rad:
      - -0.0008281195782621786
      - 0.003829369453384069
    heldout_rmse_before: 1.4986723226069871
    heldout_rmse_after: 0.237582500491737
    drop_ci95:
    - 0.12176119569676354
    - 0.12798605034696284
    bic_before: -93529.3844076795
    bic_after: -160018.6769418738
    accepted: true
    diagnostic: 0.5469755415700361
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.14939205316066875
    ci95:
      g:
      - 0.1489601265984995
      - 0.14992872681671152
    heldout_rmse_before: 1.6621862932557971
    heldout_rmse_after: 0.18685549474331872
    drop_ci95:
    - 0.1893506211681208
    - 0.2104855393601853
    bic_before: -160018.6769418738
    bic_after: -204005.4356634398
    accepted: true
    diagnostic: 0.4077265681129114
  - effect: armature
    joint: left_ankle_pitch_joint
    params:
      dI_kg_m2: 0.0035634446062019123
    ci95:
      dI_kg_m2:
      - 0.003543211782278895
      - 0.0035828635307187076
    heldout_rmse_before: 0.5239828009292318
    heldout_rmse_after: 0.042599847182902884
    drop_ci95:
    - 0.023157072227327546
    - 0.026346638028223398
    bic_before: -204005.4356634398
    bic_after: -206949.51099285064
    accepted: true
    diagnostic: 0.034571754948048206
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 6.5781397309411
        left_hip_roll_joint: 6.811031721775479
        left_hip_yaw_joint: 2.7533141430033203
        left_knee_joint: 5.248627297365605
        left_ankle_pitch_joint: 1.9613847231224224
        left_ankle_roll_joint: 1.9522843962862133
      dynamics:
        left_hip_pitch_joint: 1.0771494034208107
        left_hip_roll_joint: 0.8959270307392034
        left_hip_yaw_joint: 0.3852856080234341
        left_knee_joint: 0.3293808225116086
        left_ankle_pitch_joint: 0.5239828009292318
        left_ankle_roll_joint: 0.035427132570292806
    identified:
      actuator:
        left_hip_pitch_joint: 0.237582500491737
        left_hip_roll_joint: 0.1801718326119856
        left_hip_yaw_joint: 0.11378171260565037
        left_knee_joint: 0.18685549474331872
        left_ankle_pitch_joint: 0.11042814060309947
        left_ankle_roll_joint: 0.11095612994093328
      dynamics:
        left_hip_pitch_joint: 1.0771494034208107
        left_hip_roll_joint: 0.8959270307392034
        left_hip_yaw_joint: 0.3852856080234341
        left_knee_joint: 0.3293808225116086
        left_ankle_pitch_joint: 0.042599847182902884
        left_ankle_roll_joint: 0.035427132570292806
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0144585254203118
        lag1_autocorr: 0.03158207703652195
        corr_q: 0.017760572004179957
        corr_qdot: 0.00090577943479311
        corr_tau: 0.00204435176532528
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0055631583633582
        lag1_autocorr: 0.003211837172267344
        corr_q: 0.0022682590206864156
        corr_qdot: 0.006141874527479846
        corr_tau: 0.01536392433076889
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0100705432459078
        lag1_autocorr: 0.015583913610239841
        corr_q: 0.006329776827721574
        corr_qdot: 0.01727637683196804
        corr_tau: 0.0032549231962480407
      left_knee_joint:
        rmse_over_noise_floor: 0.9901158748600081
        lag1_autocorr: -0.013331604140874474
        corr_q: 0.00895354587190301
        corr_qdot: 0.002887804618021007
        corr_tau: 0.007572704604210347
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 1.0024447672346264
        lag1_autocorr: 0.002334216216886098
        corr_q: 0.0032873551341624256
        corr_qdot: 0.00734944091630796
        corr_tau: 8.020254179935428e-05
      left_ankle_roll_joint:
        rmse_over_noise_floor: 1.0076169200936986
        lag1_autocorr: 0.007726732182620891
        corr_q: 0.0044422308386255025
        corr_qdot: 0.0008676019143821473
        corr_tau: 0.005951029065201255
    dynamics:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.0074446708646287
        lag1_autocorr: 0.21665806051982875
        corr_qacc: 0.035324870963147105
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0811666388411414
        lag1_autocorr: 0.2568616421349815
        corr_qacc: 0.018589200448108408
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.6108652472600202
        lag1_autocorr: 0.28760328932694423
        corr_qacc: 0.005670591476957939
      left_knee_joint:
        rmse_over_noise_floor: 1.5610824588263397
        lag1_autocorr: 0.2364823851543935
        corr_qacc: 0.01657208082024867
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.8365262199093885
        lag1_autocorr: 0.6921826375420332
        corr_qacc: 0.12164044812674854
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.7645185825911045
        lag1_autocorr: 0.8531164146007447
        corr_qacc: 0.05973471439782877
  replay_rmse:
    position_mrad:
      nominal: 23.687099815325766
      identified: 0.20314433185739425
      injected: 0.20169427500377507
    velocity_rad_s:
      nominal: 0.6087391632382633
      identified: 0.020013157046282884
      injected: 0.020001432682046467
- log: data/measured/tracking_synthetic_walk.mcap
  sha256: e7ee5fbae4a9fc9a03579d59a88446a7138cfddc090e9cf15bb2dfbd1d79ee7f
  synthetic: true
  truncated: false
  control_rate_hz: 50.0
  accepted_effects:
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15207484104572755
    ci95:
      g:
      - 0.14939276064051796
      - 0.15421111651912647
    heldout_rmse_before: 0.8952083721747718
    heldout_rmse_after: 0.22836564207223628
    drop_ci95:
    - 0.03543763112365443
    - 0.07492031939108314
    bic_before: -8065.1263165291375
    bic_after: -14519.45943335003
    accepted: true
    diagnostic: 0.6698462700922445
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4603620877923187
      Fv_nm_s_rad: 0.010153472690902273
    ci95:
      Fc_nm:
      - 1.382535581471886
      - 1.5267264676519507
      Fv_nm_s_rad:
      - -0.025168071708884014
      - 0.046569477057276855
    heldout_rmse_before: 1.161850655664416
    heldout_rmse_after: 0.7146742124505961
    drop_ci95:
    - 0.03200105129991071
    - 0.12013880218334726
    bic_before: -14519.45943335003
    bic_after: -21042.830340494493
    accepted: true
    diagnostic: 0.6742162486306741
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.161850655664416
        left_hip_roll_joint: 0.2192985278536767
        left_hip_yaw_joint: 0.12521542601990765
        left_knee_joint: 0.8952083721747718
        left_ankle_pitch_joint: 0.1233779260434391
        left_ankle_roll_joint: 0.1276179928854968
        right_hip_pitch_joint: 0.2238587731280374
        right_hip_roll_joint: 0.19973411759138582
        right_hip_yaw_joint: 0.1411568862174191
        right_knee_joint: 0.23345796041535893
        right_ankle_pitch_joint: 0.12013466664889283
        right_ankle_roll_joint: 0.11851667700778656
    identified:
      actuator:
        left_hip_pitch_joint: 0.7146742124505961
        left_hip_roll_joint: 0.2192985278536767
        left_hip_yaw_joint: 0.12521542601990765
        left_knee_joint: 0.22836564207223628
        left_ankle_pitch_joint: 0.1233779260434391
        left_ankle_roll_joint: 0.1276179928854968
        right_hip_pitch_joint: 0.2238587731280374
        right_hip_roll_joint: 0.19973411759138582
        right_hip_yaw_joint: 0.1411568862174191
        right_knee_joint: 0.23345796041535893
        right_ankle_pitch_joint: 0.12013466664889283
        right_ankle_roll_joint: 0.11851667700778656
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.335014142936444
        lag1_autocorr: 0.36135743278183957
        corr_q: 0.01706886415869565
        corr_qdot: 0.03528888721452346
        corr_tau: 0.04963385932673021
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0370850573592278
        lag1_autocorr: 0.05082912277866992
        corr_q: 0.00897058112629971
        corr_qdot: 0.0431330677736823
        corr_tau: 0.013921976518826961
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0120191424980909
        lag1_autocorr: -0.011932186547088415
        corr_q: 0.002174866267092363
        corr_qdot: 0.03328451367637532
        corr_tau: 0.001683184305517489
      left_knee_joint:
        rmse_over_noise_floor: 0.9551569112993703
        lag1_autocorr: -0.04815218695892849
        corr_q: 0.02255128551598971
        corr_qdot: 0.15233536185315336
        corr_tau: 0.01206992880179504
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9878305796842928
        lag1_autocorr: -0.03859886996595118
        corr_q: 0.0028138128627704477
        corr_qdot: 0.029754376701345914
        corr_tau: 0.009003199261075439
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9675318300392438
        lag1_autocorr: -0.07228926797083274
        corr_q: 0.12885539023354514
        corr_qdot: 0.04263489519042872
        corr_tau: 0.0018862859766847011
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9782934388939217
        lag1_autocorr: -0.04636270007243139
        corr_q: 0.05835866055894733
        corr_qdot: 0.0713407741212606
        corr_tau: 0.002085884807246249
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9513255482604214
        lag1_autocorr: -0.061437301832119505
        corr_q: 0.07746525216307124
        corr_qdot: 0.03953652419520526
        corr_tau: 0.03557287688570869
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.962819345480711
        lag1_autocorr: -0.08074897577954135
        corr_q: 0.03600324777904872
        corr_qdot: 0.08905073618005091
        corr_tau: 0.0777447648882496
      right_knee_joint:
        rmse_over_noise_floor: 1.0286279764150155
        lag1_autocorr: 0.009713973536569782
        corr_q: 0.0569906657031393
        corr_qdot: 0.02033914736909855
        corr_tau: 0.030617303918874118
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9831326719108189
        lag1_autocorr: -0.026820729022718696
        corr_q: 0.022358637556453686
        corr_qdot: 0.04229087738217098
        corr_tau: 0.015672594973136757
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9442623974172584
        lag1_autocorr: -0.08060066656397703
        corr_q: 0.043602548932284706
        corr_qdot: 0.026963948333287364
        corr_tau: 0.08344909521787457
  replay_rmse:
    position_mrad:
      nominal: 7.64211924848745
      identified: 6.987716432776322
      injected: 7.051506868602862
    velocity_rad_s:
      nominal: 0.2602504666032466
      identified: 0.2433832890243065
      injected: 0.24476213472083977
