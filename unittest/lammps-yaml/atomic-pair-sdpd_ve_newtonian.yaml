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
  variable sdpd_ve_data index ${input_dir}/data.sdpd_ve_3d
post_commands: ! ""
input_file: in.sdpd_ve
pair_style: sdpd/ve temperature 0.1 kernel quintic
pair_coeff: ! |
  * * 0.8 viscosity 0.5 bulk 0.2 eos tait 1.0 2.0 7.0
extract: ! |
  viscosity 2
  bulk 2
  conductivity 2
  temperature 0
natoms: 27
...
