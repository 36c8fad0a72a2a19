#include "model/gen/rom_pkg.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "model/acos_frontend.hpp"
#include "model/arch.hpp"
#include "model/arch_fit.hpp"
#include "model/e2l.hpp"
#include "model/correct.hpp"
#include "model/faithful.hpp"
#include "model/gen/sv_text.hpp"

namespace brdf::gen {
namespace {

// One table: 2^addr_width words of fields packed LSB first; addresses without a row read as 0.
struct Table {
  std::string id;    ///< SystemVerilog name, "TabAcos"
  std::string what;  ///< one line for the package's index
  int addr_width = 0;
  std::vector<int> widths;                      ///< field widths, LSB first
  std::vector<std::vector<std::int64_t>> rows;  ///< rows[address][field]
  int e2l_kind = 0;                             ///< 'l', 'e', 'g' or 0: a knob table's key
  int e2l_bits = 0, e2l_frac = 0;
  int word_width() const {
    int w = 0;
    for (int f : widths) w += f;
    return w;
  }
};

// The field values of `v` masked to their widths, as one packed word's bits (LSB first) at `at`.
void pack(std::vector<bool>& bits, std::size_t at, const std::vector<int>& widths,
          const std::vector<std::int64_t>& v) {
  for (std::size_t f = 0; f < widths.size(); ++f) {
    for (int b = 0; b < widths[f]; ++b)
      bits[at++] = ((static_cast<std::uint64_t>(v[f]) >> b) & 1u) != 0;
  }
}

// Verilator refuses number literals wider than 64K bits: a table is stored as chunks of
// kChunkBits bits at most, each holding whole words (chunk_words(id) of them).
constexpr int kChunkBits = 32768;
int chunk_words(const Table& t) { return std::max(1, kChunkBits / t.word_width()); }

// The W'h literal of rows [first, first + count) of `t`, MSB first.
std::string literal(const Table& t, std::size_t first, std::size_t count) {
  const std::size_t width = count * static_cast<std::size_t>(t.word_width());
  std::vector<bool> bits(width + 3, false);
  for (std::size_t a = 0; a < count; ++a)
    pack(bits, a * t.word_width(), t.widths, t.rows[first + a]);
  std::string hex;
  static const char* digits = "0123456789abcdef";
  for (std::size_t d = (width + 3) / 4; d-- > 0;) {
    int v = 0;
    for (int b = 3; b >= 0; --b) v = v * 2 + (bits[d * 4 + b] ? 1 : 0);
    hex += digits[v];
  }
  return std::to_string(width) + "'h" + hex;
}

Table acos_tab() {
  Table t{"TabAcos",
          "arccos segments of brdf_acos: {diff Q0.20, base Q1.20} at (octave, segment)",
          bits_unsigned(kAcosEntries - 1),
          {acos_base_width(), acos_diff_width()},
          {}};
  for (const AcosEntry& e : acos_table()) t.rows.push_back({e.base, e.diff});
  return t;
}

// The per-n A, B, C tables of cheb-rom and minimax: {C, B, A} Q.16 signed, address n.
Table coef_tab(const std::string& id, const std::string& what, const arch::ChebCoef& (*coef)(int)) {
  Table t{id, what, kNWidth, {arch::kChebAWidth, arch::kChebBWidth, arch::kChebCWidth}, {}};
  t.rows.push_back({0, 0, 0});  // n = 0 never reaches the ROM (the shell clamps n)
  for (int n = kNMin; n <= kNMax; ++n) {
    const arch::ChebCoef& c = coef(n);
    t.rows.push_back({c.a, c.b, c.c});
  }
  return t;
}

Table seg_tab() {
  Table t{"TabSegmented",
          "segmented: {K, psie, psi1, B, A} per n",
          kNWidth,
          {arch::kSegAWidth, arch::kSegBWidth, arch::kSegPsi1Width, arch::kSegPsieWidth,
           arch::kSegKWidth},
          {}};
  t.rows.push_back({0, 0, 0, 0, 0});
  for (int n = kNMin; n <= kNMax; ++n) {
    const arch::SegParam& p = arch::seg_param(n);
    t.rows.push_back({p.a, p.b, p.psi1, p.psie, p.k});
  }
  return t;
}

// A base + difference table T[0..2^bits] as {T[i + 1] - T[i], T[i]} rows: exp2log2's log2
// ('l') and exp2 ('e', shared with faithful) tables, faithful's g table ('g').
Table bd_tab(int kind, int bits, int frac, const std::vector<std::int64_t>& v, int base_w,
             int diff_w) {
  const std::string b = std::to_string(bits), q = std::to_string(frac);
  Table t{"", "", bits, {base_w, diff_w}, {}, kind, bits, frac};
  if (kind == 'l') {
    t.id = "TabE2lLogL" + b + "F" + q;
    t.what = "exp2log2: log2(1 + i/2^" + b + ") at Q." + q + ", {diff, base}";
  } else if (kind == 'e') {
    t.id = "TabE2lExpE" + b + "F" + q;
    t.what = "exp2log2 and faithful: 2^(i/2^" + b + ") at Q." + q + ", {diff, base}";
  } else {
    t.id = "TabFaiGL" + b + "F" + q;
    t.what = "faithful: g(i/2^" + std::to_string(bits + 1) + "), g(x) = -log2(1 - x)/x, at Q." + q +
             ", {diff, base}";
  }
  for (std::size_t i = 0; i + 1 < v.size(); ++i) t.rows.push_back({v[i], v[i + 1] - v[i]});
  return t;
}

// A quadratic table (model/quad.hpp) as {c2, c1, c0} rows: correct's g ('G') and exp2 ('X').
Table quad_tab(int kind, const arch::QuadTable& q) {
  const std::string b = std::to_string(q.bits), f = std::to_string(q.frac);
  Table t{"", "", q.bits, {q.c0_w, q.c1_w, q.c2_w}, {}, kind, q.bits, q.frac};
  if (kind == 'G') {
    t.id = "TabCorGL" + b + "F" + f;
    t.what = "correct: g(x) = -log2(1 - x)/x on 2^" + b + " segments of [0, 1/2), Q." + f +
             ", {c2, c1, c0}";
  } else {
    t.id = "TabCorExpE" + b + "F" + f;
    t.what = "correct: 2^u on 2^" + b + " segments of [0, 1), Q1." + f + ", {c2, c1, c0}";
  }
  for (std::size_t i = 0; i < q.c0.size(); ++i) t.rows.push_back({q.c0[i], q.c1[i], q.c2[i]});
  return t;
}

// "TabCorExcw16_l8_e8_f36": the exception table of a correct configuration.
std::string exc_id(const arch::E2lConfig& k) {
  std::string id = "TabCorExc";
  for (char ch : arch::cor_tag(k)) id += ch == '-' ? '_' : ch;
  return id;
}

// correct's exception table: {up, n, t} rows, sorted by (n, t); one per configuration.
Table exc_tab(const arch::CorDerived& d) {
  Table t{exc_id(d.cfg),
          "correct " + arch::cor_tag(d.cfg) + ": inputs within eps of a midpoint, {up, n, t}",
          bits_unsigned(std::max<std::int64_t>(1, static_cast<std::int64_t>(d.table.size()) - 1)),
          {d.cos_frac + 1, kNWidth, 1},
          {}};
  for (const arch::CorException& e : d.table) t.rows.push_back({e.t, e.n, e.up ? 1 : 0});
  return t;
}

bool behind_acos(arch::Family f) {
  return f == arch::Family::kPaper || f == arch::Family::kCheb || f == arch::Family::kMinimax ||
         f == arch::Family::kSegmented;
}

// The tables of `configs`, each once, and the ids of the fixed tables none of them reads (declared
// all the same: Verilator resolves a package name even in a generate branch not taken).
std::pair<std::vector<Table>, std::vector<std::string>> tables(
    const std::vector<const arch::Config*>& configs) {
  auto uses = [&](bool (*pred)(arch::Family)) {
    for (const arch::Config* a : configs) {
      if (pred(a->family_id)) return true;
    }
    return false;
  };
  std::vector<Table> v;
  std::vector<std::string> absent;
  auto fixed = [&](bool used, const std::string& id, auto make) {
    if (used) {
      v.push_back(make());
    } else {
      absent.push_back(id);
    }
  };
  fixed(uses(&behind_acos), "TabAcos", [] { return acos_tab(); });
  fixed(uses([](arch::Family f) { return f == arch::Family::kCheb; }), "TabCheb",
        [] { return coef_tab("TabCheb", "cheb-rom: eq. 3.5 {C, B, A} per n", &arch::cheb_coef); });
  fixed(uses([](arch::Family f) { return f == arch::Family::kMinimax; }), "TabMinimax",
        [] { return coef_tab("TabMinimax", "minimax: {C, B, A} per n", &arch::mmx_coef); });
  fixed(uses([](arch::Family f) { return f == arch::Family::kSegmented; }), "TabSegmented",
        [] { return seg_tab(); });
  std::map<std::tuple<int, int, int>, bool> seen;  // (kind, bits, frac)
  auto once = [&](int kind, int bits, int frac, auto make) {
    if (seen[{kind, bits, frac}]) return;
    seen[{kind, bits, frac}] = true;
    v.push_back(make());
  };
  auto add = [&](int kind, int bits, int frac, const std::vector<std::int64_t>& t, int base_w,
                 int diff_w) {
    once(kind, bits, frac, [&] { return bd_tab(kind, bits, frac, t, base_w, diff_w); });
  };
  for (const arch::Config* a : configs) {
    const arch::Exp2Table* exp = nullptr;
    if (a->family_id == arch::Family::kE2l) {
      const arch::E2lDerived& d = arch::e2l_derived(a->e2l);
      add('l', a->e2l.log_bits, a->e2l.frac, d.log, d.lbase_w, d.ldiff_w);
      exp = &d.exp;
    } else if (a->family_id == arch::Family::kCorrect) {
      const arch::CorDerived& d = arch::cor_derived(a->e2l);
      once('G', d.g.bits, d.g.frac, [&] { return quad_tab('G', d.g); });
      once('X', d.exp.bits, d.exp.frac, [&] { return quad_tab('X', d.exp); });
      v.push_back(exc_tab(d));  // one per configuration: configurations are listed once
    } else if (a->family_id == arch::Family::kFaithful) {
      const arch::FaiDerived& d = arch::fai_derived(a->e2l);
      add('g', a->e2l.log_bits, a->e2l.frac, d.g, d.gbase_w, d.gdiff_w);
      exp = &d.exp;
    }
    if (exp) add('e', exp->bits, exp->frac, exp->v, exp->base_w, exp->diff_w);
  }
  return {v, absent};
}

// A constant function of the table id: `name(table_id)` = value(table).
template <typename F>
void id_function(std::ostringstream& o, const char* name, const std::vector<Table>& ts, F value) {
  o << "  function automatic int " << name << "(input int table_id);\n    case (table_id)\n";
  for (const Table& t : ts) o << "      " << t.id << ": " << name << " = " << value(t) << ";\n";
  o << "      default: " << name << " = 0;\n    endcase\n  endfunction\n";
}

// The id of the base + difference table of `kind` for (bits, frac), -1 when there is none.
void e2l_lookup(std::ostringstream& o, const char* name, const char* bits, int kind,
                const std::vector<Table>& ts) {
  o << "  function automatic int " << name << "(input int " << bits << ", input int frac);\n"
    << "    " << name << " = -1;\n";
  for (const Table& t : ts) {
    if (t.e2l_kind != kind) continue;
    o << "    if (" << bits << " == " << t.e2l_bits << " && frac == " << t.e2l_frac << ") " << name
      << " = " << t.id << ";\n";
  }
  o << "  endfunction\n";
}

// The exception table of a correct configuration by its four knobs, -1 when there is none.
void cor_exc_lookup(std::ostringstream& o, const std::vector<const arch::Config*>& configs,
                    const std::vector<Table>& ts) {
  o << "  function automatic int cor_exc_table(input int cos_width, input int log_bits, input int "
       "exp_bits,\n"
       "                                       input int frac);\n    cor_exc_table = -1;\n";
  for (const arch::Config* a : configs) {
    if (a->family_id != arch::Family::kCorrect) continue;
    const arch::E2lConfig& k = a->e2l;
    const std::string id = exc_id(k);
    if (std::none_of(ts.begin(), ts.end(), [&](const Table& t) { return t.id == id; })) continue;
    o << "    if (cos_width == " << k.cos_width << " && log_bits == " << k.log_bits
      << " && exp_bits == " << k.exp_bits << " && frac == " << k.frac << ") cor_exc_table = " << id
      << ";\n";
  }
  o << "  endfunction\n";
}

}  // namespace

std::string rom_package() {
  std::vector<const arch::Config*> every;
  for (const arch::Config& a : arch::all()) every.push_back(&a);
  return rom_package(every);
}

std::string rom_package(const std::vector<const arch::Config*>& configs) {
  const auto [ts, absent] = tables(configs);
  std::string names;
  for (const arch::Config* a : configs) names += (names.empty() ? "" : ", ") + a->name;
  std::ostringstream o;
  o << banner("model/gen/rom_pkg.cpp, from the tables of the golden models")
    << (configs.size() == arch::all().size()
            ? "//\n// brdf_rom_pkg: every table of every architecture"
            : "//\n// brdf_rom_pkg of " + names + ": its tables")
    << ", each stored once, read through the one\n"
       "// ROM primitive brdf_rom #(.Table(id)). A table is 2^addr_width(id) words of\n"
       "// word_width(id) bits, fields packed LSB first as listed; addresses past the last row "
       "read\n"
       "// as 0. The rows are stored in chunks (Verilator reads no literal over 64K bits): word a "
       "is\n"
       "// word a % chunk_words(id) of chunk(chunk_base(id) + a / chunk_words(id)), LSB first.\n"
    << "package brdf_rom_pkg;\n";
  for (std::size_t i = 0; i < ts.size(); ++i) {
    o << "  localparam int " << ts[i].id << " = " << i << ";  // " << ts[i].what << "\n";
  }
  for (const std::string& id : absent)
    o << "  localparam int " << id << " = -1;  // not in this package\n";
  o << "  localparam int ChunkBits = " << kChunkBits << ";\n\n";
  id_function(o, "addr_width", ts, [](const Table& t) { return t.addr_width; });
  id_function(o, "word_width", ts, [](const Table& t) { return t.word_width(); });
  // Base + difference tables (arccos, exp2log2): field 0 is the base, field 1 the difference.
  id_function(o, "base_width", ts, [](const Table& t) { return t.widths[0]; });
  id_function(o, "diff_width", ts,
              [](const Table& t) { return t.widths.size() > 1 ? t.widths[1] : 0; });
  // Quadratic tables: field 2 is c2 (base_width and diff_width give c0 and c1).
  id_function(o, "c2_width", ts,
              [](const Table& t) { return t.widths.size() > 2 ? t.widths[2] : 0; });
  id_function(o, "row_count", ts, [](const Table& t) { return t.rows.size(); });
  id_function(o, "chunk_words", ts, [](const Table& t) { return chunk_words(t); });
  std::vector<int> base;
  int chunks = 0;
  for (const Table& t : ts) {
    base.push_back(chunks);
    chunks += static_cast<int>((t.rows.size() + chunk_words(t) - 1) / chunk_words(t));
  }
  std::size_t k = 0;
  id_function(o, "chunk_base", ts, [&](const Table&) { return base[k++]; });
  e2l_lookup(o, "e2l_log_table", "log_bits", 'l', ts);
  e2l_lookup(o, "e2l_exp_table", "exp_bits", 'e', ts);
  e2l_lookup(o, "fai_g_table", "log_bits", 'g', ts);
  e2l_lookup(o, "cor_g_table", "log_bits", 'G', ts);
  e2l_lookup(o, "cor_exp_table", "exp_bits", 'X', ts);
  cor_exc_lookup(o, configs, ts);
  o << "\n  function automatic logic [ChunkBits-1:0] chunk(input int chunk_id);\n    case "
       "(chunk_id)\n";
  int c = 0;
  for (const Table& t : ts) {
    const std::size_t per = chunk_words(t);
    for (std::size_t first = 0; first < t.rows.size(); first += per, ++c) {
      o << "      " << c << ": chunk = ChunkBits'("
        << literal(t, first, std::min(per, t.rows.size() - first)) << ");  // " << t.id << "\n";
    }
  }
  o << "      default: chunk = ChunkBits'(0);\n    endcase\n  endfunction\nendpackage\n";
  return o.str();
}

}  // namespace brdf::gen
