// The anchor of a test precompiled header (tests/CMakeLists.txt): an object library needs a source.
