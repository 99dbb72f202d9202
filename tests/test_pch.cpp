// The precompiled header's own translation unit (tests/CMakeLists.txt): the test programs reuse what it makes.
