# The paper's case (base.yaml: 3 cars at 100 m/s through the 480 m, 70 m² tunnel, coupled
# implicitly with dynamics_node) with the OpenFOAM fluid node on a 2D x–z section
# (docs/openfoam.md): the section keeps the 3D blockage 11.2/70 = 0.16, so the 3.7 m car body
# sits in a 23.1 m high 2D tunnel, one cell thick in y and 3.03 m (= 11.2 m² / 3.7 m) wide.
#
# Cost: 494 403 cells (background 0.25 m, cars 0.1 m). Measured on one core of the 2-core
# development machine (loaded): 10.6–24 s CPU per time step (21–49 µs per cell-step); a train
# case on the quiet machine: 9 µs per cell-step (docs/openfoam.md "Benchmark"). Projected from
# that: 7562 steps × about 4 sub-iterations ≈ 37 core-hours at this 1 ms step, ≈ 140 at the
# 0.2 ms its 0.1 m car cells need for an acoustic Courant number below 0.7 (1 ms gives 3.4; the
# validation found 1.36 unstable). Run it on a cluster node (fluid.openfoam.processes,
# hierarchical split in z; the recipe in docs/openfoam.md).
extends: coupled_implicit.yaml
coupling:
  tolerance: 1.0e-4         # above the overset loads' roughness (1e-5 relative, docs/openfoam.md)
  # QR2 filter 1e-3 instead of the tunnel1d cases' 1e-10: with noisy loads near-dependent
  # IQN-ILS columns otherwise pass the filter and blow up an update (docs/openfoam.md, "Coupling").
  iqn_ils: {max_columns: 30, reuse_steps: 4, filter_epsilon: 1.0e-3}
  # Not the tunnel1d cases' fast path: the overset loads depend on the motion, and this case's
  # figures (docs/openfoam.md) were measured with every step re-advanced and the linear predictor.
  accept_on_loads: false
  predictor: linear
launch:
  fluid: openfoam_fluid_node
fluid:
  model: openfoam
  probes:
    train: []               # probes on the moving cars are not placed yet (docs/openfoam.md)
  openfoam:
    dimension: 2
    cell_size_m: 0.25
    car_cell_size_m: 0.1
    car_height_m: 3.7       # CRH3-class body height; with train.area_m2 the width is 3.03 m
    ground_clearance_m: 1.0 # 4 background cells (the generator's limit); real trains ~0.3 m
    car_gap_m: 1.5          # open gap between the meshed bodies (2 overset margins + 2 cells)
    open_air_length_m: 200.0  # the train starts 100 m before the portal and ends 100 m past the exit
    turbulence: laminar     # kOmegaSST runs on the one-car tiny case, but on this 3-car case v1912's hole cutting then marks the whole background as holes (docs/openfoam.md)
    processes: 16
    write_interval_s: 0.1
    ramp_time_s: 0.1
