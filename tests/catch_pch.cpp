// Holds the precompiled catch.hpp that every test executable reuses (tests/CMakeLists.txt).
#include <catch2/catch.hpp>
