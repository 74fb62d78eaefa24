stages:
  synth_library:
    cmd: python -m pipeline.synth_library
    deps:
      - pipeline/synth_library.py
      - omx_lib/motion/synthetic.py
      - omx_lib/motion/bvh.py
    params:
      - library
    outs:
      - data/raw/synthetic

  retarget:
    foreach: ${motions}
    do:
      cmd: python -m pipeline.retarget ${key} --source ${item.source} --format ${item.format} --fps ${item.fps} --set ${item.set}
      deps:
        - ${item.source}
        - pipeline/retarget.py
        - omx_lib/motion/bvh.py
        - omx_lib/motion/canonical.py
        - omx_lib/motion/g1_formats.py
        - omx_lib/motion/loading.py
        - omx_lib/motion/quat.py
        - omx_lib/motion/retarget.py
        - omx_lib/robot
      params:
        - retarget
      outs:
        - data/retargeted/${key}.npz
        - data/retargeted/${key}.json:
            cache: false

  score:
    foreach: ${motions}
    do:
      cmd: python -m pipeline.score ${key} --set ${item.set}
      deps:
        - data/retargeted/${key}.npz
        - pipeline/score.py
        - omx_lib/motion/difficulty.py
      metrics:
        - data/scores/${key}.json:
            cache: false

  difficulty_report:
    cmd: python -m pipeline.difficulty_report
    deps:
      - data/scores
      - pipeline/difficulty_report.py
      - omx_lib/report/difficulty.py
    params:
      - motions
    outs:
      - reports/difficulty.md:
          cache: false
    plots:
      - reports/figures/difficulty_radar.png:
          cache: false
