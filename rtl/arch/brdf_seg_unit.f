# brdf_seg_unit RTL in compile order, relative to rtl/ (read by sim/arch/CMakeLists.txt, lint,
# Yosys and brdfsim tradeoff).
brdf_pkg.sv
brdf_round.sv
brdf_acos_rom.sv
brdf_acos.sv
arch/brdf_arch_shell.sv
arch/brdf_seg_rom.sv
arch/brdf_seg_select.sv
arch/brdf_cheb_core.sv
arch/brdf_seg_unit.sv
