# brdf_e2l_unit RTL in compile order, relative to rtl/ (read by sim/arch/CMakeLists.txt, lint,
# Yosys and brdfsim tradeoff).
brdf_pkg.sv
brdf_round.sv
arch/brdf_arch_shell.sv
arch/brdf_e2l_log_rom.sv
arch/brdf_e2l_exp_rom.sv
arch/brdf_e2l_core.sv
arch/brdf_e2l_unit.sv
