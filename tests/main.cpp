// Catch2's main compiles std::regex, whose automaton draws a false -Wmaybe-uninitialized from GCC 12 under
// -fsanitize=address (GCC bug 105616, as in engine/src/scenario/json_schema.cpp): ignored for Catch2 only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
