// Catch2's main() for every test binary (built once).
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
