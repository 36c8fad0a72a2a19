// --arch values: a manifest name, or "FAMILY:KEY=VALUE,..." resolved to one configuration of the
// registry (model/arch.hpp, resolve()). The knob keys are the letters of the configuration names
// (exp2log2-w16-l8-e6-f18): w, l, e, f; their legal ranges are their family's
// (FamilyTraits::range).
#include <stdexcept>

#include "arch.hpp"

namespace brdf::arch {
namespace {

struct Knob {
  char key;
  const char* what;
  int E2lConfig::*field;
};
// In the order they are checked: a range may depend on the knobs before it.
const Knob kKnobs[] = {{'w', "input width in bits", &E2lConfig::cos_width},
                       {'f', "fraction bits of the log and exp intermediates", &E2lConfig::frac},
                       {'l', "index bits of the log2 (faithful: g) table", &E2lConfig::log_bits},
                       {'e', "index bits of the exp2 table", &E2lConfig::exp_bits}};

// The first manifest line of each family: its default knobs and its name on the command line.
const Config* family_default(const std::string& family) {
  for (const Config& a : all()) {
    if (a.family == family) return &a;
  }
  return nullptr;
}

// "paper, pow-exact, ...": the families (with table knobs, or without them).
std::string family_names(bool knobs) {
  std::string s;
  for (const Config& a : all()) {
    if (family_default(a.family) == &a && a.traits->table_knobs == knobs)
      s += (s.empty() ? "" : ", ") + a.family;
  }
  return s;
}

const Config* find_manifest(const std::string& name) {
  for (const Config& a : all()) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

int parse_value(const std::string& spec, const std::string& item, const std::string& text) {
  if (text.empty() || text.size() > 6 ||
      text.find_first_not_of("0123456789") != std::string::npos) {
    throw std::invalid_argument("'" + spec + "': knob " + item + " needs a whole number");
  }
  return std::stoi(text);
}

// The knobs `text` ("w=17,l=9") sets on top of the family default `base`, each checked against
// its range.
E2lConfig parse_knobs(const std::string& spec, const Config& base, const std::string& text) {
  const std::string& family = base.family;
  const FamilyTraits& t = *base.traits;
  E2lConfig k = base.e2l;
  bool set[4] = {false, false, false, false};
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    at = comma + 1;
    const std::size_t eq = item.find('=');
    int i = 0;
    while (i < 4 && !(eq == 1 && item[0] == kKnobs[i].key)) ++i;
    if (i == 4 || (!t.table_knobs && kKnobs[i].key != 'w')) {
      throw std::invalid_argument("'" + spec + "': " + family + " has no knob '" +
                                  item.substr(0, eq) +
                                  "' (its knobs: " + (t.table_knobs ? "w, l, e, f" : "w") + ")");
    }
    if (set[i])
      throw std::invalid_argument("'" + spec + "': knob " + item.substr(0, 1) + " given twice");
    set[i] = true;
    k.*kKnobs[i].field = parse_value(spec, item.substr(0, 1), item.substr(2));
  }
  for (const Knob& kb : kKnobs) {
    if (!t.table_knobs && kb.key != 'w') continue;
    const KnobRange r = t.range(kb.key, k);
    const int v = k.*kb.field;
    if (v < r.lo || v > r.hi) {
      throw std::invalid_argument("'" + spec + "': knob " + std::string(1, kb.key) + " (" +
                                  kb.what + ") of " + family + " must be " + std::to_string(r.lo) +
                                  ".." + std::to_string(r.hi) + ", not " + std::to_string(v));
    }
  }
  return k;
}

std::string canonical(const std::string& family, const FamilyTraits& t, const E2lConfig& k) {
  if (!t.table_knobs) return family + ":w=" + std::to_string(k.cos_width);
  return family + ":w=" + std::to_string(k.cos_width) + ",l=" + std::to_string(k.log_bits) +
         ",e=" + std::to_string(k.exp_bits) + ",f=" + std::to_string(k.frac);
}

bool same_knobs(const E2lConfig& a, const E2lConfig& b) {
  return a.cos_width == b.cos_width && a.log_bits == b.log_bits && a.exp_bits == b.exp_bits &&
         a.frac == b.frac;
}

}  // namespace

std::invalid_argument unknown_architecture(const std::string& spec) {
  return std::invalid_argument("unknown architecture '" + spec + "' (known: " + names() +
                               "; or FAMILY:KEY=VALUE,... with a family of " + family_names(true) +
                               ", " + family_names(false) + ")");
}

const Config& resolve(const std::string& spec) {
  if (const Config* a = find_manifest(spec)) return *a;
  const std::size_t colon = spec.find(':');
  const Config* base = family_default(spec.substr(0, colon));
  if (base == nullptr || colon == std::string::npos) throw unknown_architecture(spec);
  const E2lConfig k = parse_knobs(spec, *base, spec.substr(colon + 1));
  for (const Config& a : all()) {
    if (a.family_id == base->family_id && same_knobs(a.e2l, k)) return a;
  }
  try {
    return intern_config(canonical(base->family, *base->traits, k), base->family_id, k);
  } catch (const std::invalid_argument& e) {  // a limit of the derived datapath
    throw std::invalid_argument("'" + spec + "': " + e.what());
  }
}

const Config* find(const std::string& spec) {
  try {
    return &resolve(spec);
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

std::string spec_help() {
  std::string s =
      "--arch takes a configuration of the manifest by name, or a family with its knobs as\n"
      "FAMILY:KEY=VALUE,... (a knob left out takes the family default), built when first used:\n";
  for (const Config& a : all()) {
    if (family_default(a.family) != &a || !a.traits->table_knobs) continue;
    s += "  " + a.family + ":  default " + canonical(a.family, *a.traits, a.e2l) + "\n";
    for (const Knob& kb : kKnobs) {
      const KnobRange r = a.traits->range(kb.key, {24, 0, 0, 30});
      const std::string hi = kb.key == 'l' ? "w-" + std::to_string(24 - r.hi)
                             : kb.key == 'e' && a.family_id != Family::kCorrect
                                 ? "f-1"
                                 : std::to_string(r.hi);
      s += "    " + std::string(1, kb.key) + "  " + kb.what + ": " + std::to_string(r.lo) + ".." +
           hi + "\n";
    }
  }
  return s +
         "  e.g. exp2log2:w=17,l=9,e=6,f=19  faithful:w=24,l=7,e=7,f=22\n"
         "  the other families (" +
         family_names(false) + ") take only w=16.\n";
}

}  // namespace brdf::arch
