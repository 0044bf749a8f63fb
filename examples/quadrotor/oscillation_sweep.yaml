# Thesis 3.4.1: "the 8-drone curves oscillate" at large Q and r. Whether they do depends on the
# Lloyd gain k: the same 8 quadrotors at five gains, three seeds each (15 runs, about 1 s).
#   voroswarm sweep examples/quadrotor/oscillation_sweep.yaml --out oscillation
scenario: ablation_8.yaml
seeds: 3
grid:
  controller.gain: [0.5, 1, 2, 3, 4]
plot:
  lines: controller.gain
  panels: []
  metrics: [H, cvt_error]
