---
lammps_version: 4 Feb 2025
tags: sdpd-ve
date_generated: skeleton
epsilon: 5e-13
skip_tests: single
prerequisites: ! |
  atom sdpd/ve
  pair sdpd/ve
pre_commands: ! |
  variable sdpd_ve_data index ${input_dir}/data.sdpd_ve_3d_64
post_commands: ! ""
input_file: in.sdpd_ve
pair_style: sdpd/ve temperature 0.01 kernel wendland noise yes seed 4928
pair_coeff: ! |
  * * 0.9 viscosity 0.3 eos ideal 1.0 polymer hookean 20 1.0
extract: ! |
  viscosity 2
  bulk 2
  conductivity 2
  temperature 0
natoms: 64
...
