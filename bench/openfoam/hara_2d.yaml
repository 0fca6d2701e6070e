# Validation of the OpenFOAM node's compression wave (issue #11, docs/openfoam.md "Validation"):
# one car (the paper's head car, 25.675 m) at 40 m/s enters a 100 m tunnel of blockage 0.5 (2D:
# car 3.5 m high in a 7 m high tunnel, 3.2 m wide); loads one way (nominal rigid motion), so the
# flow is the fluid node's alone. The wall probes 20 and 40 m inside the tunnel see the wave front
# 0.06 and 0.12 s after the nose enters, then the plateau that Hara's formula gives, until the
# tail's expansion wave (0.64 s later) or the exit reflection (0.47 / 0.35 s later) arrives.
# This file is the fluid_node (tunnel1d) run; hara_2d_openfoam.yaml the same case on the OpenFOAM
# node. bench/openfoam/hara_validation.sh runs both and compares their plateaus with Hara's formula.
extends: ../../cases/paper/coupled_one_way.yaml
run:
  t_end_s: 1.0              # fluid_node's windows end 0.25 s after its fronts (0.67 / 0.73 s): at 0.92 / 0.98 s
  dt_s: 0.001
train:
  speed_m_s: 40.0
  nose_start_x_m: -20.0     # the OpenFOAM node's 0.3 s start ramp ends with the nose 8 m out
  cars:
    - {name: head, length_m: 25.675}
tunnel:
  length_m: 100.0
  area_m2: 22.4             # train.area_m2 11.2 / 22.4 = blockage 0.5
fluid:
  portal_entry: none        # Hara's formula and the 2D section have no 3D entry (Howe) stage
  loads:
    cars:                   # fluid_node's load model for the one car (the paper's head car)
      - {name: head, drag_open: 0.086, lift_open: -0.06, lift_tunnel: -0.06,
         lift_slope_per_rad: 0.8, side_slope_per_rad: 2.5, side_per_offset_per_m: 1.0,
         pressure_centre_x_m: 4.0, pressure_centre_z_m: 0.3}
  probes:
    tunnel:
      - {name: wall_20m, x_m: 20.0}
      - {name: wall_40m, x_m: 40.0}
    train: []
