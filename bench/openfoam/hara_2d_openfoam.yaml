# bench/openfoam/hara_2d.yaml (one car at 40 m/s into a 100 m tunnel of 2D blockage 0.5, loads one
# way) on the OpenFOAM node: laminar overset x-z section, 0.25 m background cells and 0.125 m car
# cells, 56 136 cells, 4000 steps of 0.25 ms: about 17 min with --np 2 on the 2-core machine
# (about 28 min on one core). With 0.25 m car cells (and 0.5 ms) the wave in the tunnel came as
# pulses of 3-8 kPa, a resolution artefact of the car's component mesh (docs/openfoam.md).
extends: hara_2d.yaml
run:
  # 0.25 ms: acoustic Courant number c dt / dx = 0.68 in the 0.125 m car cells. At 1.36 (1 ms
  # with 0.25 m cells) the PIMPLE loop (1 outer corrector) let pressure oscillations of +-3 kPa
  # grow in the tunnel before the nose entered and the solver stopped with a floating-point
  # exception at 0.56 s (docs/openfoam.md).
  dt_s: 0.00025
launch:
  fluid: openfoam_fluid_node
fluid:
  model: openfoam
  openfoam:
    dimension: 2
    cell_size_m: 0.25
    car_cell_size_m: 0.125
    car_height_m: 3.5
    ground_clearance_m: 1.0
    open_air_length_m: 48.0   # holds the train's mesh at t = 0 (from x = -46.7 m) with 2 cells spare
    open_air_height_m: 28.0   # 4 tunnel heights under the fixed-pressure top (default 2)
    turbulence: laminar
    processes: 1
    write_interval_s: 0.85
    # 0 -> 40 m/s in 0.3 s: the 0.1 s default (400 m/s^2 at 40 m/s) sends a pressure pulse of
    # its own into the tunnel ahead of the train
    ramp_time_s: 0.3
