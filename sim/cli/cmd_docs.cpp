// brdfsim docs: the measured pages written from their templates and the commands' JSON
// (sim/report/docs_pages.hpp), or with --check compared with it.
#include <iostream>

#include "sim/cli/command.hpp"
#include "sim/report/docs_pages.hpp"

namespace brdf::cli {

Runner add_docs(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "docs",
      "Writes every page of OUT that states measurements (OUT/PAGE.md) from its template "
      "(OUT/templates/PAGE.md, every .md there but README.md) and the JSON reports in --data, each "
      "table stamped with the commit and machine its data "
      "was measured on. With --check, writes nothing and exits 1 when a page disagrees with its "
      "data, naming the page, the table and the first differing line. Exits 2 for a missing "
      "folder, template or JSON file. scripts/refresh-docs-data reruns the commands that write "
      "--data.");
  auto o = std::make_shared<sim::docs::Options>();
  auto check = std::make_shared<bool>(false);
  sub->add_option("--data", o->data, "The JSON reports the pages read")->capture_default_str();
  sub->add_option("--out", o->out, "The folder of the pages")->capture_default_str();
  sub->add_option("--templates", o->templates, "The pages' templates (default: OUT/templates)");
  sub->add_flag("--check", *check, "Compare the pages with their data instead of writing them");
  return [o, check] {
    if (!*check) {
      for (const std::string& path : sim::docs::write_all(*o))
        std::cout << "wrote " << path << "\n";
      return 0;
    }
    const std::vector<std::string> problems = sim::docs::check_all(*o);
    for (const std::string& p : problems) std::cerr << "docs --check: " << p << "\n";
    if (!problems.empty()) {
      std::cerr << "docs --check: run `brdfsim docs` to rewrite the pages from their data\n";
      return 1;
    }
    std::cout << "docs --check: every page agrees with " << o->data << "\n";
    return 0;
  };
}

}  // namespace brdf::cli
