commit: 1010ffad38e0dfce99b3fb5aa58a1cd515e77451
nominal: paper actuator table
logs:
- log: data/measured/bench_synthetic_left_leg.mcap
  sha256: d7c0482fe55691bb12f59a09feb0a15ccca7f4f37073e0adbca5a59170ff527a
  synthetic: true
  control_rate_hz: 500.0
  gains: the log's
  truncated: false
  dropped_samples: 0
  accepted_effects:
  - effect: delay
    joint: null
    params:
      d_samples: 3.0
    ci95:
      d_samples:
      - 3.0
      - 3.0
    heldout_rmse_before: 4.698392403148531
    heldout_rmse_after: 0.9200357650008474
    drop_ci95:
    - 3.6546187419778167
    - 3.8910161696228522
    bic_before: 76221.0252632356
    bic_after: -28057.745409298357
    accepted: true
    diagnostic: 0.8954856597589169
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.4974311047477797
      Fv_nm_s_rad: 0.0014496640958955949
    ci95:
      Fc_nm:
      - 1.4918191012760418
      - 1.503685522359239
      Fv_nm_s_rad:
      - -0.0009491351011384306
      - 0.003482091138457853
    heldout_rmse_before: 1.49867210232838
    heldout_rmse_after: 0.23758249808843895
    drop_ci95:
    - 1.2409991348625478
    - 1.2800735162753143
    bic_before: 5611.281845186807
    bic_after: -18233.391370895508
    accepted: true
    diagnostic: 0.5469754820280273
    why_rejected: ''
    rejected_by: ''
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.14939203290162326
    ci95:
      g:
      - 0.14887150319568748
      - 0.14986011890284232
    heldout_rmse_before: 1.662186206053841
    heldout_rmse_after: 0.18685549526174325
    drop_ci95:
    - 1.4222140487106363
    - 1.5325449450413995
    bic_before: -1847.9075613191337
    bic_after: -22502.33514228151
    accepted: true
    diagnostic: 0.18471010619009975
    why_rejected: ''
    rejected_by: ''
  - effect: armature
    joint: left_ankle_pitch_joint
    params:
      dI_kg_m2: 0.0035634446062019123
    ci95:
      dI_kg_m2:
      - 0.0035342198142617504
      - 0.003582384911914972
    heldout_rmse_before: 0.5239828009292318
    heldout_rmse_after: 0.042599847182902884
    drop_ci95:
    - 0.46271531692642126
    - 0.4980835078600356
    bic_before: -23039.50023912336
    bic_after: -51359.13502266082
    accepted: true
    diagnostic: 0.009276100095244488
    why_rejected: ''
    rejected_by: ''
  rounds: 3
  cap_hit: false
  rejected:
    by_test:
      practical drop: 40
    notable: []
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 6.578139701719218
        left_hip_roll_joint: 6.811031642072123
        left_hip_yaw_joint: 2.7533145517659516
        left_knee_joint: 5.248627152350982
        left_ankle_pitch_joint: 1.9613848055449652
        left_ankle_roll_joint: 1.9522844870448264
      dynamics:
        left_hip_pitch_joint: 1.0771494034208107
        left_hip_roll_joint: 0.8959270307392034
        left_hip_yaw_joint: 0.3852856080234341
        left_knee_joint: 0.3293808225116086
        left_ankle_pitch_joint: 0.5239828009292318
        left_ankle_roll_joint: 0.035427132570292806
    identified:
      actuator:
        left_hip_pitch_joint: 0.23758249808843895
        left_hip_roll_joint: 0.18017182933529333
        left_hip_yaw_joint: 0.1137816949386855
        left_knee_joint: 0.18685549526174325
        left_ankle_pitch_joint: 0.11042813906048603
        left_ankle_roll_joint: 0.1109561323480159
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
        rmse_over_noise_floor: 1.014458525176437
        lag1_autocorr: 0.03158207618096928
        corr_q: 0.017760661783923038
        corr_qdot: 0.0009058027211203993
        corr_tau: 0.002044509699591082
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0055631532141738
        lag1_autocorr: 0.0032118278078065135
        corr_q: 0.0022682762078667165
        corr_qdot: 0.006143190645578987
        corr_tau: 0.015362875464243954
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0100704784793444
        lag1_autocorr: 0.015583784494686432
        corr_q: 0.0063307992918379425
        corr_qdot: 0.017272796462470805
        corr_tau: 0.0032524015643368136
      left_knee_joint:
        rmse_over_noise_floor: 0.9901158907540913
        lag1_autocorr: -0.013331571664730708
        corr_q: 0.00895396974286173
        corr_qdot: 0.0028903802681379044
        corr_tau: 0.007572761286047616
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 1.002444756429032
        lag1_autocorr: 0.0023341950308977746
        corr_q: 0.0032872301737538784
        corr_qdot: 0.007347630277253158
        corr_tau: 8.062474358688402e-05
      left_ankle_roll_joint:
        rmse_over_noise_floor: 1.0076169189999278
        lag1_autocorr: 0.007726730152517128
        corr_q: 0.004442299944125573
        corr_qdot: 0.0008659709685715583
        corr_tau: 0.005950546874099744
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
      nominal: 23.687099779994362
      identified: 0.2031443641235344
      injected: 0.20169430150422948
    velocity_rad_s:
      nominal: 0.6087391719899806
      identified: 0.020013157068759495
      injected: 0.020001432617559683
- log: data/measured/tracking_synthetic_walk.mcap
  sha256: d4a2a7f5e3884ce20d1f3b1bfbc7022f2a8f18d293f5551941e2a7ed23b7f4ee
  synthetic: true
  control_rate_hz: 50.0
  gains: the log's
  truncated: false
  dropped_samples: 0
  accepted_effects:
  - effect: torque_gain
    joint: left_knee_joint
    params:
      g: 0.15200821002291137
    ci95:
      g:
      - 0.1496464586224327
      - 0.1537989732398699
    heldout_rmse_before: 0.9220034715423548
    heldout_rmse_after: 0.22845371474340373
    drop_ci95:
    - 0.5097687169488697
    - 0.8825276544482572
    bic_before: 345.3077022127928
    bic_after: -753.5667716070519
    accepted: true
    diagnostic: 0.6715506191556122
    why_rejected: ''
    rejected_by: ''
  - effect: friction
    joint: left_hip_pitch_joint
    params:
      Fc_nm: 1.488804366014418
      Fv_nm_s_rad: -0.0024219994082001987
    ci95:
      Fc_nm:
      - 1.4436360201664922
      - 1.5556329544295504
      Fv_nm_s_rad:
      - -0.03774229007562592
      - 0.021244119120975305
    heldout_rmse_before: 1.1656823698148244
    heldout_rmse_after: 0.7096183409555182
    drop_ci95:
    - 0.2046783568441014
    - 0.6992087555415578
    bic_before: 129.63838223243454
    bic_after: -267.06884755516154
    accepted: true
    diagnostic: 0.22723183961294424
    why_rejected: ''
    rejected_by: ''
  rounds: 2
  cap_hit: false
  rejected:
    by_test:
      practical drop: 68
    notable: []
  heldout_rmse_nm:
    nominal:
      actuator:
        left_hip_pitch_joint: 1.1656823698148244
        left_hip_roll_joint: 0.22103512671791947
        left_hip_yaw_joint: 0.12475779897164922
        left_knee_joint: 0.9220034715423548
        left_ankle_pitch_joint: 0.12419479727704592
        left_ankle_roll_joint: 0.1282984599437229
        right_hip_pitch_joint: 0.22396137309205708
        right_hip_roll_joint: 0.1949509171968482
        right_hip_yaw_joint: 0.1408520201581008
        right_knee_joint: 0.2404656593564687
        right_ankle_pitch_joint: 0.12087804505994713
        right_ankle_roll_joint: 0.11890643375889187
    identified:
      actuator:
        left_hip_pitch_joint: 0.7096183409555182
        left_hip_roll_joint: 0.22103512671791947
        left_hip_yaw_joint: 0.12475779897164922
        left_knee_joint: 0.22845371474340373
        left_ankle_pitch_joint: 0.12419479727704592
        left_ankle_roll_joint: 0.1282984599437229
        right_hip_pitch_joint: 0.22396137309205708
        right_hip_roll_joint: 0.1949509171968482
        right_hip_yaw_joint: 0.1408520201581008
        right_knee_joint: 0.2404656593564687
        right_ankle_pitch_joint: 0.12087804505994713
        right_ankle_roll_joint: 0.11890643375889187
  unexplained:
    actuator:
      left_hip_pitch_joint:
        rmse_over_noise_floor: 1.33349585713762
        lag1_autocorr: 0.3649545009814918
        corr_q: 0.008871057236307314
        corr_qdot: 0.04587090566571092
        corr_tau: 0.030465792154314084
      left_hip_roll_joint:
        rmse_over_noise_floor: 1.0349370066813113
        lag1_autocorr: 0.04834002638570042
        corr_q: 0.004383985187075014
        corr_qdot: 0.054177634508963096
        corr_tau: 0.02119811515183132
      left_hip_yaw_joint:
        rmse_over_noise_floor: 1.0082766504028664
        lag1_autocorr: -0.01787495209757742
        corr_q: 0.005962569045386242
        corr_qdot: 0.017057772270684043
        corr_tau: 0.0242934816697187
      left_knee_joint:
        rmse_over_noise_floor: 0.9499448444568888
        lag1_autocorr: -0.05627639015669904
        corr_q: 0.021382606230837386
        corr_qdot: 0.1460186848383702
        corr_tau: 0.015063178077071844
      left_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9867873899803068
        lag1_autocorr: -0.03812755246354221
        corr_q: 0.012997843112136415
        corr_qdot: 0.0434212517670981
        corr_tau: 0.04104065645079759
      left_ankle_roll_joint:
        rmse_over_noise_floor: 0.9666012673417048
        lag1_autocorr: -0.07345278231223677
        corr_q: 0.11839180263269473
        corr_qdot: 0.005537130547029742
        corr_tau: 0.04314917096707682
      right_hip_pitch_joint:
        rmse_over_noise_floor: 0.9814137384350893
        lag1_autocorr: -0.04268679191419448
        corr_q: 0.05914198593159207
        corr_qdot: 0.07324170318022262
        corr_tau: 0.01862217118548306
      right_hip_roll_joint:
        rmse_over_noise_floor: 0.9563480788931539
        lag1_autocorr: -0.05228096171527393
        corr_q: 0.07424529409204839
        corr_qdot: 0.03608068749206375
        corr_tau: 0.03259527630228267
      right_hip_yaw_joint:
        rmse_over_noise_floor: 0.959040165501004
        lag1_autocorr: -0.08775813245268073
        corr_q: 0.03775620693913161
        corr_qdot: 0.07398891787451276
        corr_tau: 0.06998141810021043
      right_knee_joint:
        rmse_over_noise_floor: 1.0214990675262505
        lag1_autocorr: -0.0005557235128877692
        corr_q: 0.05720376507765572
        corr_qdot: 0.020283541603698982
        corr_tau: 0.026065238247062122
      right_ankle_pitch_joint:
        rmse_over_noise_floor: 0.9826199201088716
        lag1_autocorr: -0.028109863868043854
        corr_q: 0.020666878675344277
        corr_qdot: 0.027513727850821294
        corr_tau: 0.013237993895476212
      right_ankle_roll_joint:
        rmse_over_noise_floor: 0.9508727720340951
        lag1_autocorr: -0.07078697848917877
        corr_q: 0.06893010204860327
        corr_qdot: 0.014932688998383419
        corr_tau: 0.11291192189400241
  replay_rmse:
    position_mrad:
      nominal: 7.574045199741685
      identified: 7.012428493907075
      injected: 7.010473492858002
    velocity_rad_s:
      nominal: 0.2517482145977677
      identified: 0.2809395638728485
      injected: 0.28116256058730155
