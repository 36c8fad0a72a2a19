// brdf_consumer: the installed golden model from outside the tree. Reads "cos_code n_code" lines
// from stdin and writes "cos_code n_code spec_code flags" lines, as `brdfsim eval` does, from
// brdf::eval() (the paper's unit) or, with an architecture's name, from the registry.
// `brdf_consumer --list` prints every architecture's name and input width.
#include <brdf/arch.hpp>
#include <brdf/golden.hpp>
#include <cstdint>
#include <iostream>
#include <string>

int main(int argc, char** argv) {
  const std::string arg = argc > 1 ? argv[1] : "";
  if (arg == "--help" || argc > 2) {
    std::cout << "usage: brdf_consumer [--list | ARCH] < 'cos_code n_code' lines\n";
    return argc > 2 ? 2 : 0;
  }
  if (arg == "--list") {
    for (const auto& a : brdf::arch::all()) std::cout << a.name << " " << a.cos_width << "\n";
    return 0;
  }
  const brdf::arch::Config* a = arg.empty() ? nullptr : brdf::arch::find(arg);
  if (!arg.empty() && a == nullptr) {
    std::cerr << "brdf_consumer: unknown architecture '" << arg << "'\n";
    return 2;
  }
  std::int32_t cos = 0;
  std::uint32_t n = 0;
  while (std::cin >> cos >> n) {
    const brdf::UnitResult r = a ? a->eval(cos, n) : brdf::eval(cos, n);
    std::cout << cos << " " << n << " " << r.spec << " " << r.flags << "\n";
  }
  return 0;
}
