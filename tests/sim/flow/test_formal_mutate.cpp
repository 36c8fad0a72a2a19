// The parsers of the two trust flows: yosys-smtbmc's verdicts (`brdfsim formal`) and Yosys'
// mutation list (`brdfsim mutate`), on logs in the tools' own format.
#include <catch2/catch.hpp>

#include "sim/flow/formal.hpp"
#include "sim/flow/mutate.hpp"

using namespace brdf::sim;

TEST_CASE("a passing BMC log is a pass; a failed assert is named and fails", "[flow][formal]") {
  const formal::Check ok = formal::parse_log("bmc",
                                             "##   0:00:02  Checking assertions in step 23..\n"
                                             "##   0:00:02  Status: PASSED\n",
                                             0);
  CHECK(ok.passed);
  CHECK(ok.failed.empty());
  const formal::Check bad = formal::parse_log(
      "bmc",
      "##   0:00:01  BMC failed!\n##   0:00:01  Assert failed in brdf_unit: p1_stable\n"
      "##   0:00:01  Assert failed in brdf_unit: inv_bubble\n##   0:00:01  Writing trace to VCD "
      "file: x.vcd\n"
      "##   0:00:01  Status: FAILED\n",
      1);
  CHECK_FALSE(bad.passed);
  CHECK(bad.failed == std::vector<std::string>{"inv_bubble", "p1_stable"});
  CHECK(bad.trace == "x.vcd");
  // A log that says PASSED from a run that exited non-zero (killed, crashed) is not a pass.
  CHECK_FALSE(formal::parse_log("bmc", "##   0:00:02  Status: PASSED\n", 1).passed);
}

TEST_CASE("covers: every one reached passes, an unreached one fails by name", "[flow][formal]") {
  const formal::Check c = formal::parse_log(
      "cover",
      "##   0:00:00  Reached cover statement at c4_full_pipe in step 3.\n"
      "##   0:00:00  Unreached cover statement at c1_stall.\n##   0:00:00  Status: FAILED\n",
      1);
  CHECK_FALSE(c.passed);
  CHECK(c.reached == std::vector<std::string>{"c4_full_pipe@3"});
  CHECK(c.failed == std::vector<std::string>{"c1_stall"});
}

TEST_CASE("the mutation list is read back with each line's options", "[flow][mutate]") {
  const auto list = mutate::parse_list(
      "mutate -mode inv -module brdf_unit -cell $procmux$4446 -port Y -portbit 0 -wire flags_in "
      "-wirebit 1 "
      "-src /r/brdf_unit.sv:77.31-77.39 -src /r/brdf_unit.sv:92.5-95.8\n"
      "mutate -mode const0 -module brdf_unit -cell $y$2 -port Y -portbit 1 -src "
      "/w/rtl/../rtl/common/brdf_round.sv:26.32-26.35\n"
      "mutate -mode cnot1 -module brdf_unit -cell $x$1 -port Y -portbit 7 -ctrlbit 18\n");
  REQUIRE(list.size() == 3);
  CHECK(list[0].id == 1);
  CHECK(list[0].mode == "inv");
  CHECK(list[0].src == "/r/brdf_unit.sv:77.31-77.39");  // no rtl/ in it: kept whole
  CHECK(list[0].module == "brdf_unit");
  CHECK(list[0].options.rfind("-mode inv -module brdf_unit", 0) == 0);
  CHECK(list[1].src == "rtl/common/brdf_round.sv:26.32-26.35");
  CHECK(list[1].module == "brdf_round");
  CHECK(list[2].id == 3);
  CHECK(list[2].src.empty());
  CHECK(list[2].module == "brdf_unit");
  CHECK_THROWS_WITH(mutate::parse_list("select -list\n"), Catch::Contains("not a mutate line"));
}
