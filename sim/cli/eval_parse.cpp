#include "sim/cli/eval_parse.hpp"

#include <sstream>
#include <stdexcept>

#include "model/formats.hpp"
#include "sim/cli/ranges.hpp"

namespace brdf::cli {

std::vector<sim::Vector> parse_eval_input(const std::string& text) {
  std::vector<sim::Vector> out;
  std::istringstream in(text);
  std::string line;
  for (std::size_t no = 1; std::getline(in, line); ++no) {
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string t; ls >> t;) tok.push_back(t);
    if (tok.empty()) continue;
    const std::string where = "line " + std::to_string(no) + ": ";
    if (tok.size() != 2) {
      throw std::invalid_argument(where + "expected 'cos_code n_code', got " +
                                  std::to_string(tok.size()) + " fields");
    }
    long long c = 0, n = 0;
    if (!parse_int(tok[0], kCosMinCode, kCosMaxCode, c)) {
      throw std::invalid_argument(where + "bad cos code '" + tok[0] + "' (expected an integer " +
                                  std::to_string(kCosMinCode) + ".." + std::to_string(kCosMaxCode) +
                                  ")");
    }
    if (!parse_int(tok[1], 0, kNCodes - 1, n)) {
      throw std::invalid_argument(where + "bad n code '" + tok[1] + "' (expected an integer 0.." +
                                  std::to_string(kNCodes - 1) + ")");
    }
    out.push_back({static_cast<std::int32_t>(c), static_cast<std::uint32_t>(n)});
  }
  return out;
}

std::string format_fragments(const std::vector<sim::Vector>& in) {
  std::ostringstream out;
  for (const auto& f : in) out << f.cos_code << ' ' << f.n_code << '\n';
  return out.str();
}

std::string format_results(const std::vector<sim::Vector>& in, const std::vector<UnitResult>& res) {
  std::ostringstream out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    out << in[i].cos_code << ' ' << in[i].n_code << ' ' << res[i].spec << ' ' << res[i].flags
        << '\n';
  }
  return out.str();
}

}  // namespace brdf::cli
