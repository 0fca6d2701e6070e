# The paper's coupled case (§4.1 "coupling of the aerodynamics and vehicle dynamics"): 3 cars at
# 360 km/h through the 480 m tunnel on TB/T 3352 irregularities, loads and motions exchanged every
# sub-iteration (serial / Gauss–Seidel, IQN-ILS). run_case.sh cases/paper/coupled_implicit.yaml
extends: base.yaml
coupling:
  mode: implicit
  scheme: serial
  acceleration: iqn_ils
  relaxation: 0.5
  iqn_ils: {max_columns: 30, reuse_steps: 4, filter_epsilon: 1.0e-10}
  tolerance: 1.0e-6
  max_iterations: 20
  # Fast path (issue #16, docs/performance.md §3): accept a step on the fluid's check of the
  # dynamics' answer (the tunnel1d loads hardly depend on the motion, so one dynamics advance per
  # step), with the quadratic predictor, whose smaller error keeps the accepted step within the
  # coupling tolerance of the reference path (accept_on_loads: false, predictor: linear; test
  # PaperCaseAcceptOnLoads). Explicit or parallel coupling: set accept_on_loads: false.
  accept_on_loads: true
  predictor: quadratic
launch:
  fluid: fluid_node
  dynamics: dynamics_node
