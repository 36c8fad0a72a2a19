#include "sim/systemc/fragment_file.hpp"

#include <sstream>

namespace brdf::sc {

std::string format_fragments(const std::vector<sim::Vector>& in) {
  std::ostringstream out;
  for (const auto& f : in) out << f.cos_code << ' ' << f.n_code << '\n';
  return out.str();
}

std::string format_results(const std::vector<sim::Vector>& in,
                           const std::vector<UnitResult>& res) {
  std::ostringstream out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    out << in[i].cos_code << ' ' << in[i].n_code << ' ' << res[i].spec << ' ' << res[i].flags
        << '\n';
  }
  return out.str();
}

}  // namespace brdf::sc
