read_liberty @LIB@
read_verilog @NETLIST@
link_design brdf_unit
create_clock -name clk -period @PERIOD_NS@ [get_ports clk_i]
set data_in [delete_from_list [all_inputs] [get_ports clk_i]]
set_input_delay 0 -clock clk $data_in
set_output_delay 0 -clock clk [all_outputs]
set_driving_cell -lib_cell BUFX2 $data_in
set_load 0.01 [all_outputs]
@REPORT@
