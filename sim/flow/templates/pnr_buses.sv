  localparam int InBits  = @IN_BITS@;  // in_valid, out_ready, cos, n
  localparam int OutBits = @OUT_BITS@;  // in_ready, out_valid, spec, flags

  logic [InBits-1:0]  in_d, in_q;
  logic [OutBits-1:0] out_d, out_q;
  logic [OutBits-1:0] unit_out;
  logic               u_in_ready, u_out_valid;
  logic [@SPEC_MSB@:0]        u_spec;
  logic [@FLAGS_MSB@:0]         u_flags;

  assign unit_out = {u_in_ready, u_out_valid, u_spec, u_flags};
