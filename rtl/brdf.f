# brdf_unit RTL in compile order, package first; file names relative to rtl/.
# Read by CMakeLists.txt (lines matching ^[^#].*\.sv$) and by the lint/Icarus/Yosys commands.
brdf_pkg.sv
brdf_round.sv
brdf_acos_rom.sv
brdf_bcoef_rom.sv
brdf_acos.sv
brdf_core.sv
brdf_unit.sv
