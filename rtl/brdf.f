# Every RTL source of brdf_unit, all architectures, in compile order (packages first); paths
# relative to rtl/. The one list: CMake (sim/verilate.cmake), the lint, Icarus and Yosys tests,
# `brdfsim tradeoff` and `brdfsim gen --check` (a .sv under rtl/ that is not listed here is an
# orphan) read it. brdf_unit's parameters pick the architecture (default: the paper's unit).
common/brdf_pkg.sv
common/brdf_rom_pkg.sv
common/brdf_round.sv
common/brdf_rom.sv
common/brdf_lzc.sv
common/brdf_normalise.sv
common/brdf_interp.sv
common/brdf_exp2.sv
paper/brdf_acos.sv
paper/brdf_paper_coef.sv
paper/brdf_horner_core.sv
arch/seg/brdf_seg_select.sv
arch/e2l/brdf_e2l_core.sv
arch/faithful/brdf_fai_pipe.sv
arch/faithful/brdf_faithful_core.sv
arch/correct/brdf_correct_core.sv
arch/pow/brdf_pow_core.sv
arch/lyon/brdf_lyon_core.sv
arch/schlick/brdf_schlick_core.sv
common/brdf_unit.sv
