// The pure parts of `brdfsim design` (sim/flow/design.hpp): the candidate grid, the cost fit,
// the cost order and the manifest line. No tool and no sweep runs here.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/flow/design.hpp"

namespace brdf::sim::design {
namespace {

// The knob grid searched: table index bits 3..10 and fraction bits 16..24 span every manifest
// configuration of both families with room on each side (a finer or coarser table than these
// was measured to lose on one axis: docs/tradeoff.md's knob tables).
constexpr int kLogLo = 3, kLogHi = 10, kExpLo = 3, kExpHi = 8, kFracLo = 16, kFracHi = 24;

std::string spec(const std::string& family, int w, int l, int e, int f) {
  return family + ":w=" + std::to_string(w) + ",l=" + std::to_string(l) +
         ",e=" + std::to_string(e) + ",f=" + std::to_string(f);
}

// Solves the normal equations (X^T X) c = X^T y by Gaussian elimination with partial pivoting;
// empty when singular.
std::vector<double> least_squares(const std::vector<std::vector<double>>& x,
                                  const std::vector<double>& y) {
  const std::size_t k = x.front().size();
  std::vector<std::vector<double>> m(k, std::vector<double>(k + 1, 0.0));
  for (std::size_t r = 0; r < x.size(); ++r) {
    for (std::size_t i = 0; i < k; ++i) {
      for (std::size_t j = 0; j < k; ++j) m[i][j] += x[r][i] * x[r][j];
      m[i][k] += x[r][i] * y[r];
    }
  }
  for (std::size_t c = 0; c < k; ++c) {
    std::size_t p = c;
    for (std::size_t r = c + 1; r < k; ++r) {
      if (std::fabs(m[r][c]) > std::fabs(m[p][c])) p = r;
    }
    if (std::fabs(m[p][c]) < 1e-9 * (1.0 + std::fabs(m[c][c]))) return {};
    std::swap(m[p], m[c]);
    for (std::size_t r = 0; r < k; ++r) {
      if (r == c) continue;
      const double f = m[r][c] / m[c][c];
      for (std::size_t j = c; j <= k; ++j) m[r][j] -= f * m[c][j];
    }
  }
  std::vector<double> coef(k);
  for (std::size_t i = 0; i < k; ++i) coef[i] = m[i][k] / m[i][i];
  return coef;
}

}  // namespace

bool knob_family(const arch::Config& a) {
  return a.family_id == arch::Family::kE2l || a.family_id == arch::Family::kFaithful;
}

std::vector<const arch::Config*> candidates(int cos_width) {
  std::vector<const arch::Config*> out;
  for (const arch::Config& a : arch::all()) {
    if (a.name != a.family) continue;  // one pass per family, at its first line (its name)
    if (!knob_family(a)) {
      if (a.cos_width == cos_width) out.push_back(&a);
      continue;
    }
    for (int l = kLogLo; l <= kLogHi; ++l) {
      for (int e = kExpLo; e <= kExpHi; ++e) {
        for (int f = kFracLo; f <= kFracHi; ++f) {
          if (const arch::Config* c = arch::find(spec(a.family, cos_width, l, e, f)))
            out.push_back(c);
        }
      }
    }
  }
  return out;
}

std::vector<double> cost_features(const arch::Config& a) {
  return {1.0, static_cast<double>(a.table_bits), static_cast<double>(a.e2l.frac)};
}

CostFit::CostFit(const std::vector<CostPoint>& points) {
  std::map<std::string, std::vector<const CostPoint*>> by_family;
  for (const CostPoint& p : points) by_family[p.arch->family].push_back(&p);
  for (const auto& [family, ps] : by_family) {
    count_[family] = ps.size();
    for (std::size_t k = std::min<std::size_t>(3, ps.size()); k > 0; --k) {
      std::vector<std::vector<double>> x;
      std::vector<double> y;
      for (const CostPoint* p : ps) {
        std::vector<double> f = cost_features(*p->arch);
        f.resize(k);
        x.push_back(f);
        y.push_back(p->cost);
      }
      std::vector<double> c = least_squares(x, y);
      if (c.empty()) continue;  // the points do not tell these features apart: fewer of them
      coef_[family] = c;
      break;
    }
  }
}

std::optional<double> CostFit::predict(const arch::Config& a) const {
  const auto it = coef_.find(a.family);
  if (it == coef_.end()) return std::nullopt;
  const std::vector<double> f = cost_features(a);
  double v = 0;
  for (std::size_t i = 0; i < it->second.size(); ++i) v += it->second[i] * f[i];
  return v;
}

std::size_t CostFit::points(const std::string& family) const {
  const auto it = count_.find(family);
  return it == count_.end() ? 0 : it->second;
}

std::vector<long> cost_key(const Candidate& c, bool device) {
  if (!device) return {c.cells.value_or(-1)};
  return {c.lcs.value_or(-1), c.dsps.value_or(0), c.rams.value_or(0)};
}

std::vector<const arch::Config*> calibration_specs(std::vector<const arch::Config*> survivors) {
  std::sort(survivors.begin(), survivors.end(), [](const arch::Config* x, const arch::Config* y) {
    return std::make_pair(x->table_bits, x->e2l.frac) < std::make_pair(y->table_bits, y->e2l.frac);
  });
  std::vector<const arch::Config*> out;
  const std::size_t n = survivors.size();
  for (std::size_t q : {n / 4, n / 2, 3 * n / 4}) {
    if (q < n && std::find(out.begin(), out.end(), survivors[q]) == out.end())
      out.push_back(survivors[q]);
  }
  return out;
}

std::string manifest_line(const arch::Config& a) {
  const arch::E2lConfig& k = a.e2l;
  const bool knobs =
      k.frac != 0;  // l, e, f: exp2log2, faithful, correct (0 for the others, as in the manifest)
  std::string name = a.name;
  if (knobs && name.find(':') != std::string::npos) {
    name = a.family + "-w" + std::to_string(k.cos_width) + "-l" + std::to_string(k.log_bits) +
           "-e" + std::to_string(k.exp_bits) + "-f" + std::to_string(k.frac);
  }
  return "BRDF_CONFIG(\"" + name + "\", " + arch::traits(a.family_id).sv_name + ", " +
         std::to_string(a.cos_width) + ", " + std::to_string(knobs ? k.log_bits : 0) + ", " +
         std::to_string(knobs ? k.exp_bits : 0) + ", " + std::to_string(knobs ? k.frac : 0) + ")";
}

}  // namespace brdf::sim::design
