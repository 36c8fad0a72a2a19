# brdf_pow_unit RTL in compile order, relative to rtl/ (read by sim/arch/CMakeLists.txt, lint,
# Yosys and brdfsim tradeoff).
brdf_pkg.sv
brdf_round.sv
arch/brdf_arch_shell.sv
arch/brdf_pow_core.sv
arch/brdf_pow_unit.sv
