---
lammps_version: 4 Feb 2025
tags: sdpd-ve
date_generated: skeleton
epsilon: 5e-13
skip_tests: rmass respa
prerequisites: ! |
  atom sdpd/ve
  pair sdpd/ve
  fix sdpd/ve
pre_commands: ! |
  variable sdpd_ve_data index ${input_dir}/data.sdpd_ve_3d_64
post_commands: ! |
  fix test all sdpd/ve noise tensor seed 2718
input_file: in.sdpd_ve
pair_style: sdpd/ve temperature 0.01 kernel wendland noise yes seed 4928
pair_coeff: ! |
  * * 0.9 viscosity 0.1 eos ideal 1.0 polymer hookean 20 2.0
natoms: 64
...
