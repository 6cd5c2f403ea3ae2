// The tests' precompiled header is built with stegnav_test_main; test_main.cpp
// skips it (CATCH_CONFIG_MAIN must precede catch.hpp), so this empty file is
// the target's one source that uses it, as CMake's REUSE_FROM needs.
