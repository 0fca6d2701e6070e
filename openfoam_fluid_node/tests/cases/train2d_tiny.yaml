# The tiny 2D train case of the OpenFOAM tests (docs/openfoam.md, "Tests"): the paper's head car
# (25.675 m, the dynamics of cases/paper) at 30 m/s, its nose 1 m before the entrance portal of a
# 10 m tunnel of blockage 0.5, 20 implicit IQN-ILS steps of 2 ms. About 9 300 cells (0.25 m):
# coarse on purpose, it checks the coupling on a moving overset mesh, not the flow.
extends: ../../../cases/paper/coupled_implicit.yaml
run:
  t_end_s: 0.04
  dt_s: 0.002
train:
  speed_m_s: 30.0
  nose_start_x_m: -1.0
  cars:
    - {name: head, length_m: 25.675}
tunnel:
  length_m: 10.0
  area_m2: 22.4             # blockage 11.2 / 22.4 = 0.5: a low 2D section (7 m), few cells
launch:
  fluid: openfoam_fluid_node
fluid:
  model: openfoam
  probes:
    tunnel:
      - {name: portal_2m, x_m: 2.0}
    train: []
  openfoam:
    dimension: 2
    cell_size_m: 0.25
    car_height_m: 3.5
    ground_clearance_m: 1.0
    open_air_length_m: 29.0
    open_air_height_m: 8.0
    turbulence: laminar
    processes: 1
    write_interval_s: 0.02
    ramp_time_s: 0.02
coupling:
  tolerance: 1.0e-4
  # QR2 filter 1e-3 (the paper case's 1e-10 is for the smooth tunnel1d loads): the overset
  # loads carry noise at 1e-5..1e-4 relative, and with 1e-10 the columns reused from step 0 (the
  # start of the inflow ramp) made the first update of step 1 jump 2000x the residual; on two
  # processes the solver then failed (docs/openfoam.md, "Coupling").
  iqn_ils: {max_columns: 30, reuse_steps: 4, filter_epsilon: 1.0e-3}
  # Every step re-advanced with the linear predictor, as measured (docs/openfoam.md); the paper
  # case's accept_on_loads is for the tunnel1d loads, which hardly depend on the motion.
  accept_on_loads: false
  predictor: linear
