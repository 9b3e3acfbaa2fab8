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
  variable sdpd_ve_dim index 2
  variable sdpd_ve_data index ${input_dir}/data.sdpd_ve_2d
post_commands: ! |
  fix test all sdpd/ve rotation cayley noise eigen seed 99
input_file: in.sdpd_ve
pair_style: sdpd/ve temperature 0.01 noise yes seed 31 distribution gaussian
pair_coeff: ! |
  * * 0.9 viscosity 0.1 eos ideal 1.0 polymer fenep 20 2.0 10.0
natoms: 36
...
