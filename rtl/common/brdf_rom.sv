// brdf_rom: the one ROM primitive. Table `Table` of the generated brdf_rom_pkg, read
// combinationally.
//
// Every table of every architecture (the arccos segments, the per-n coefficient tables, the
// exp2log2 log2 and exp2 tables) is data in brdf_rom_pkg, stored once however many
// configurations read it; this module turns one of them into a memory filled at elaboration
// (Yosys infers a ROM; Verilator and Icarus fill it at time 0). The word count is
// 2^AddrWidth: addresses past the table's rows read as 0.
// Latency: combinational, no state. Formats: the table's fields, packed LSB first as
// brdf_rom_pkg documents them.
// Not guaranteed: anything for a Table id brdf_rom_pkg does not define (elaboration fails on
// the zero widths).
module brdf_rom #(
  parameter int Table = 0  /// table id, one of brdf_rom_pkg::Tab*
) (
  input  logic [brdf_rom_pkg::addr_width(Table)-1:0] addr_i,  /// word index
  output logic [brdf_rom_pkg::word_width(Table)-1:0] data_o   /// the word at addr_i
);
  localparam int AddrWidth = brdf_rom_pkg::addr_width(Table);
  localparam int Width     = brdf_rom_pkg::word_width(Table);
  localparam int Words     = 2 ** AddrWidth;
  localparam int Rows      = brdf_rom_pkg::row_count(Table);
  localparam int PerChunk  = brdf_rom_pkg::chunk_words(Table);  // words per stored chunk
  localparam int Base      = brdf_rom_pkg::chunk_base(Table);   // the table's first chunk
  localparam int Chunks    = (Words + PerChunk - 1) / PerChunk;

  logic [Width-1:0] mem [Words];

  // Each chunk is a constant of elaboration; the loops only copy its words. (Verilator 5.006
  // miscomputes a wide function called inside a loop it does not unroll, so the table
  // function is called here, per chunk, not per word.)
  for (genvar c = 0; c < Chunks; c++) begin : gen_chunk
    localparam logic [brdf_rom_pkg::ChunkBits-1:0] Data = brdf_rom_pkg::chunk(Base + c);
    initial begin
      for (int w = 0; w < PerChunk; w++) begin
        if (c * PerChunk + w < Words) begin
          mem[c*PerChunk+w] = (c * PerChunk + w < Rows) ? Data[w*Width +: Width] : '0;
        end
      end
    end
  end

  assign data_o = mem[addr_i];
endmodule
