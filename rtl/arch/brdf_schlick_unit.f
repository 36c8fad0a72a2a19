# brdf_schlick_unit RTL in compile order, relative to rtl/ (read by sim/arch/CMakeLists.txt,
# lint, Yosys and brdfsim tradeoff).
brdf_pkg.sv
arch/brdf_arch_shell.sv
arch/brdf_schlick_core.sv
arch/brdf_schlick_unit.sv
